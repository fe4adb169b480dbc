// writeSignalsMat(): loads libsuperblock_mat.so (core/mat, linked against libmatio) from the
// "superblock" folder next to this library the first time it is called, and calls it. A missing
// or broken module is Error(Io) naming the file and the loader's reason.
#include <dlfcn.h>

#include <filesystem>
#include <mutex>

#include <QLibrary>

#include "superblock/host/engine.hpp"
#include "superblock/sdk/error.hpp"
#include "superblock/host/signal_files.hpp"

namespace superblock {

namespace {

using WriteMat = void (*)(const std::filesystem::path&, const RunResult&);

std::filesystem::path matModulePath() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&writeSignalsMat), &info) == 0 || !info.dli_fname)
    return "libsuperblock_mat.so";
  return std::filesystem::path(info.dli_fname).parent_path() / "superblock" / "libsuperblock_mat.so";
}

}  // namespace

void writeSignalsMat(const std::filesystem::path& file, const RunResult& result) {
  static std::once_flag once;
  static WriteMat write = nullptr;
  static std::string failure;
  std::call_once(once, [] {
    const std::filesystem::path module = matModulePath();
    if (!std::filesystem::exists(module)) {
      failure = "MAT output needs the module " + module.string() + ", which is missing";
      return;
    }
    static QLibrary lib(QString::fromStdString(module.string()));
    write = reinterpret_cast<WriteMat>(lib.resolve("superblock_write_signals_mat"));
    if (!write) failure = "MAT output needs the module " + module.string() + ": " + lib.errorString().toStdString();
  });
  if (!write) throw Error(ErrorCode::Io, {file.string(), "", "", -1.0}, failure);
  write(file, result);
}

}  // namespace superblock
