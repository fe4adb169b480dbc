// Writes the bad-FMU cases of the invalid-input corpus from the good test FMUs, at build time:
//   bad_fmus <fmi3 Lag.fmu> <fmi2 Lag.fmu> <out folder>
// into <out>/fmus/: corrupt_zip.fmu (the archive cut in half), zip_slip.fmu (an entry
// "../escaped.txt"), missing_binary.fmu (FMI 2, no binaries/linux64/Lag.so), malformed_xml.fmu
// (a mismatched end tag in modelDescription.xml), Lag.fmu (good, for a parameter that does not
// exist); and beside them the diagrams fmu_<case>.json that use them in an FMU block. The
// expectations are tests/data/invalid/fmu_*.expect (tests/reliability/test_invalid_corpus.cpp).
#include <zip.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;

namespace {

[[noreturn]] void die(const std::string& what) {
  std::cerr << "bad_fmus: " << what << "\n";
  std::exit(1);
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) die("cannot read " + p.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeFile(const fs::path& p, const std::string& bytes) {
  fs::remove(p);
  std::ofstream out(p, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) die("cannot write " + p.string());
}

using Entries = std::vector<std::pair<std::string, std::string>>;  // name, bytes

Entries readZip(const fs::path& p) {
  int error = 0;
  zip_t* z = zip_open(p.c_str(), ZIP_RDONLY, &error);
  if (!z) die("cannot open " + p.string());
  Entries out;
  for (zip_int64_t i = 0; i < zip_get_num_entries(z, 0); ++i) {
    zip_stat_t st;
    if (zip_stat_index(z, i, 0, &st) != 0) die("cannot stat an entry of " + p.string());
    std::string bytes(st.size, '\0');
    zip_file_t* f = zip_fopen_index(z, i, 0);
    if (!f || zip_fread(f, bytes.data(), st.size) != static_cast<zip_int64_t>(st.size)) die("cannot read " + p.string());
    zip_fclose(f);
    out.emplace_back(st.name, std::move(bytes));
  }
  zip_discard(z);
  return out;
}

// libzip stores the names as given ("../escaped.txt" included): what a hostile archive holds.
void writeZip(const fs::path& p, const Entries& entries) {
  fs::remove(p);
  int error = 0;
  zip_t* z = zip_open(p.c_str(), ZIP_CREATE | ZIP_EXCL, &error);
  if (!z) die("cannot create " + p.string());
  for (const auto& [name, bytes] : entries) {
    zip_source_t* s = zip_source_buffer(z, bytes.data(), bytes.size(), 0);
    const zip_int64_t at = s ? zip_file_add(z, name.c_str(), s, ZIP_FL_ENC_UTF_8) : -1;
    if (at < 0) die("cannot add " + name + " to " + p.string());
    zip_file_set_mtime(z, static_cast<zip_uint64_t>(at), 946684800, 0);  // 2000-01-01: the same bytes every build
  }
  if (zip_close(z) != 0) die("cannot write " + p.string());
}

std::string diagram(const std::string& fmu, const std::string& parameters) {
  return "{\n"
         " \"format\": \"superblock/1\",\n"
         " \"name\": \"corpus case\",\n"
         " \"simulation\": {\"t_final\": 1.0, \"step\": 0.01},\n"
         " \"blocks\": [\n"
         "  {\"id\": \"m\", \"type\": \"FMU\", \"params\": {\"path\": \"fmus/" + fmu + "\"" +
         (parameters.empty() ? "" : ", \"parameters\": " + parameters) + "}},\n"
         "  {\"id\": \"c\", \"type\": \"Constant\", \"params\": {\"value\": 1.0}}\n"
         " ],\n"
         " \"connections\": [[\"c.y\", \"m.u\"]],\n"
         " \"log\": [\"m.y\"]\n"
         "}\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) die("usage: bad_fmus <fmi3 Lag.fmu> <fmi2 Lag.fmu> <out folder>");
  const fs::path lag3 = argv[1], lag2 = argv[2], out = argv[3];
  fs::create_directories(out / "fmus");

  const std::string bytes3 = readFile(lag3);
  writeFile(out / "fmus" / "Lag.fmu", bytes3);
  writeFile(out / "fmus" / "corrupt_zip.fmu", bytes3.substr(0, bytes3.size() / 2));

  Entries slip = readZip(lag3);
  slip.emplace_back("../escaped.txt", "written outside the unpack folder\n");
  writeZip(out / "fmus" / "zip_slip.fmu", slip);

  Entries no_binary;
  for (auto& e : readZip(lag2))
    if (e.first.rfind("binaries/", 0) != 0) no_binary.push_back(std::move(e));
  writeZip(out / "fmus" / "missing_binary.fmu", no_binary);

  Entries malformed = readZip(lag3);
  bool replaced = false;
  for (auto& [name, text] : malformed) {
    if (name != "modelDescription.xml") continue;
    const std::string end = "</ModelVariables>";
    const auto at = text.find(end);
    if (at == std::string::npos) die("no " + end + " in " + lag3.string());
    text.replace(at, end.size(), "</ModelVariable>");
    replaced = true;
  }
  if (!replaced) die("no modelDescription.xml in " + lag3.string());
  writeZip(out / "fmus" / "malformed_xml.fmu", malformed);

  writeFile(out / "fmu_corrupt_zip.json", diagram("corrupt_zip.fmu", ""));
  writeFile(out / "fmu_zip_slip.json", diagram("zip_slip.fmu", ""));
  writeFile(out / "fmu_missing_binary.json", diagram("missing_binary.fmu", ""));
  writeFile(out / "fmu_malformed_xml.json", diagram("malformed_xml.fmu", ""));
  writeFile(out / "fmu_missing_variable.json", diagram("Lag.fmu", "{\"tua\": 2.0}"));
  return 0;
}
