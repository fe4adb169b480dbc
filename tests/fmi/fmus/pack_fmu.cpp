// Packs a test FMU: pack_fmu <out.fmu> <folder> <entry>... writes the entries (paths relative to
// the folder) into a new zip with a fixed time stamp, so that the same files give the same
// archive bytes (the unpack cache's key is the archive's SHA-256).
#include <zip.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: pack_fmu <out.fmu> <folder> <entry>...\n";
    return 1;
  }
  const fs::path out = argv[1], dir = argv[2];
  const fs::path tmp = out.string() + ".tmp";
  fs::remove(tmp);
  int error = 0;
  zip_t* z = zip_open(tmp.c_str(), ZIP_CREATE | ZIP_EXCL, &error);
  if (!z) {
    std::cerr << "pack_fmu: cannot create " << tmp << "\n";
    return 1;
  }
  std::vector<std::string> contents;  // alive until zip_close
  contents.reserve(static_cast<std::size_t>(argc));
  for (int i = 3; i < argc; ++i) {
    std::ifstream in(dir / argv[i], std::ios::binary);
    if (!in) {
      std::cerr << "pack_fmu: cannot read " << (dir / argv[i]) << "\n";
      zip_discard(z);
      return 1;
    }
    contents.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    zip_source_t* s = zip_source_buffer(z, contents.back().data(), contents.back().size(), 0);
    const zip_int64_t at = s ? zip_file_add(z, argv[i], s, ZIP_FL_ENC_UTF_8) : -1;
    if (at < 0 || zip_file_set_mtime(z, static_cast<zip_uint64_t>(at), 946684800, 0) != 0) {  // 2000-01-01
      std::cerr << "pack_fmu: cannot add " << argv[i] << "\n";
      zip_discard(z);
      return 1;
    }
  }
  if (zip_close(z) != 0) {
    std::cerr << "pack_fmu: cannot write " << tmp << "\n";
    return 1;
  }
  fs::rename(tmp, out);
  return 0;
}
