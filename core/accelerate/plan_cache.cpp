// The plan cache (plan_cache.hpp): the cache folder, the keys, forgetting unused plans, and
// loading a library with QLibrary and the ABI check.
#include "accelerate/plan_cache.hpp"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include <unistd.h>

#include <QCryptographicHash>
#include <QLibrary>

#include "accelerate/compiler.hpp"
#include "superblock/sdk/error.hpp"

namespace superblock {

namespace fs = std::filesystem;

AcceleratedPlan::AcceleratedPlan() = default;
AcceleratedPlan::~AcceleratedPlan() = default;  // QLibrary is complete here; the handle stays open

namespace {

// $SUPERBLOCK_CACHE_DIR/accelerator as given; else the user's cache folder, or the temporary
// folder when that cannot be written (a read-only home): the cache only saves compiler runs.
fs::path cacheDir() {
  if (const char* d = std::getenv("SUPERBLOCK_CACHE_DIR"); d && *d) return fs::path(d) / "accelerator";
  fs::path user;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) user = fs::path(d) / "superblock" / "accelerator";
  else if (const char* h = std::getenv("HOME"); h && *h) user = fs::path(h) / ".cache" / "superblock" / "accelerator";
  if (!user.empty()) {
    std::error_code ec;
    fs::create_directories(user, ec);
    if (fs::is_directory(user, ec) && ::access(user.c_str(), W_OK) == 0) return user;
  }
  return fs::temp_directory_path() / "superblock-accelerator";
}

// Plans not used for this long are deleted when a new one is compiled; loading a cached plan
// renews its time, so what runs and sweeps keep using stays.
constexpr std::chrono::hours kUnusedFor{24 * 30};

// Deletes plan-KEY.* (library, source, the temporary files of a build that died) whose library,
// or the file itself when there is none, was last used more than kUnusedFor ago. Best effort:
// another process may delete the same files, and what cannot be deleted is left.
void forgetUnused(const fs::path& dir) {
  const auto now = fs::file_time_type::clock::now();
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind("plan-", 0) != 0) continue;
    const fs::path lib = dir / (name.substr(0, name.find('.')) + ".so");
    std::error_code age_ec;
    fs::file_time_type used = fs::last_write_time(lib, age_ec);
    if (age_ec) used = fs::last_write_time(it->path(), age_ec);
    if (!age_ec && now - used > kUnusedFor) fs::remove(it->path(), age_ec);
  }
}

}  // namespace

void loadPlan(AcceleratedPlan& plan, const std::string& source) {
  const std::string cxx = planCompiler();
  QCryptographicHash sha(QCryptographicHash::Sha256);  // a collision would load another plan's code
  sha.addData(QByteArray::fromStdString(source + '\n' + cxx + '\n' + planFlags()));
  const std::string key = sha.result().toHex().toStdString();
  const fs::path dir = cacheDir();
  const fs::path lib = dir / ("plan-" + key + ".so");
  std::error_code ec;
  // One compiler run per library in this process: the threads of a sweep wait for it (other
  // processes, MPI ranks, may compile it too; the rename below replaces atomically).
  static std::mutex compiling;
  const std::lock_guard<std::mutex> lock(compiling);
  plan.cached = fs::exists(lib, ec);
  if (plan.cached) fs::last_write_time(lib, fs::file_time_type::clock::now(), ec);  // in use (forgetUnused)
  if (!plan.cached) {
    fs::create_directories(dir, ec);
    if (ec) throw Error(ErrorCode::Accelerator, {}, "cannot create the accelerator cache " + dir.string() + ": " + ec.message() + " (set SUPERBLOCK_CACHE_DIR)");
    // A name of this process and thread: concurrent builds of one plan each write their own,
    // and the rename below replaces atomically.
    std::ostringstream tag;
    tag << ::getpid() << '-' << std::hash<std::thread::id>{}(std::this_thread::get_id());
    const fs::path cpp = dir / ("plan-" + key + ".cpp");
    const fs::path tmp = dir / ("plan-" + key + "." + tag.str() + ".tmp.so");
    const fs::path tmp_cpp = dir / ("plan-" + key + "." + tag.str() + ".tmp.cpp");
    {
      std::ofstream out(tmp_cpp);
      out << source;
      if (!out) throw Error(ErrorCode::Accelerator, {}, "cannot write " + tmp_cpp.string());
    }
    try {
      compilePlan(cxx, tmp_cpp, tmp, cpp);
    } catch (const Error&) {
      fs::rename(tmp_cpp, cpp, ec);  // kept for the report
      throw;
    }
    fs::rename(tmp_cpp, cpp, ec);
    fs::rename(tmp, lib, ec);
    if (ec) throw Error(ErrorCode::Accelerator, {}, "cannot place " + lib.string() + ": " + ec.message());
    forgetUnused(dir);
  }
  plan.library = lib.string();
  plan.lib_ = std::make_unique<QLibrary>(QString::fromStdString(lib.string()));
  if (!plan.lib_->load())
    throw Error(ErrorCode::Accelerator, {}, "cannot load the accelerated plan " + lib.string() + ": " +
                                                plan.lib_->errorString().toStdString());
  auto abi = reinterpret_cast<int (*)()>(plan.lib_->resolve("sb_abi"));
  plan.major_ = reinterpret_cast<AcceleratedPlan::OutputsFn>(plan.lib_->resolve("sb_major"));
  plan.update_ = reinterpret_cast<AcceleratedPlan::UpdateFn>(plan.lib_->resolve("sb_update"));
  plan.stage_ = reinterpret_cast<AcceleratedPlan::StageFn>(plan.lib_->resolve("sb_stage"));
  plan.advance_ = reinterpret_cast<AcceleratedPlan::StepFn>(plan.lib_->resolve("sb_advance"));
  if (plan.steps_itself_ && !plan.advance_)
    throw Error(ErrorCode::Accelerator, {}, lib.string() + " has no sb_advance; delete it");
  if (!abi || abi() != AcceleratedPlan::kAbi || !plan.major_ || !plan.update_ || !plan.stage_)
    throw Error(ErrorCode::Accelerator, {}, lib.string() + " is not an accelerated plan of this engine (ABI " +
                                                std::to_string(AcceleratedPlan::kAbi) + "); delete it");
}

}  // namespace superblock
