// The plan cache (plan_cache.hpp): the cache folder, the keys, forgetting unused plans, and
// loading a library with QLibrary and the ABI check. It executes only what this user compiled
// into a folder of this user's (cache/private_dir.hpp; docs/reliability.md, "Trust model").
#include "accelerate/plan_cache.hpp"

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>

#include <unistd.h>

#include <QCryptographicHash>
#include <QLibrary>

#include "accelerate/compiler.hpp"
#include "cache/private_dir.hpp"
#include "superblock/sdk/error.hpp"

namespace superblock {

namespace fs = std::filesystem;

AcceleratedPlan::AcceleratedPlan() = default;
AcceleratedPlan::~AcceleratedPlan() = default;  // QLibrary is complete here; the handle stays open

namespace {

constexpr cache::CacheKind kPlans{"accelerator", "the accelerator cache", "the plans of this process are cached",
                                  "for the accelerated plan", ErrorCode::Accelerator};

// The folder of the plans (cache::cacheDir).
fs::path cacheDir(std::string& warning) { return cache::cacheDir(kPlans, warning); }

// A new empty file dir/plan-KEY.XXXXXX<suffix>, created exclusively (mkstemps, mode 0600).
fs::path freshFile(const fs::path& dir, const std::string& key, const std::string& suffix) {
  std::string name = (dir / ("plan-" + key + ".XXXXXX" + suffix)).string();
  const int fd = ::mkstemps(name.data(), static_cast<int>(suffix.size()));
  if (fd < 0)
    throw Error(ErrorCode::Accelerator, {}, "cannot create a file in the accelerator cache " + dir.string() + ": " +
                                                std::strerror(errno));
  ::close(fd);
  return name;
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
  const fs::path dir = cacheDir(plan.cache_warning);
  const fs::path lib = dir / ("plan-" + key + ".so");
  std::error_code ec;
  // One compiler run per library in this process: the threads of a sweep wait for it (other
  // processes, MPI ranks, may compile it too; the rename below replaces atomically).
  static std::mutex compiling;
  const std::lock_guard<std::mutex> lock(compiling);
  // A library that someone else can have placed or changed is never loaded: it is compiled again
  // and replaced.
  plan.cached = cache::whyNotPrivateFile(lib).empty();
  if (plan.cached) fs::last_write_time(lib, fs::file_time_type::clock::now(), ec);  // in use (forgetUnused)
  if (!plan.cached) {
    // Fresh names: concurrent builds of one plan each write their own.
    const fs::path cpp = dir / ("plan-" + key + ".cpp");
    const fs::path tmp = freshFile(dir, key, ".tmp.so");
    const fs::path tmp_cpp = freshFile(dir, key, ".tmp.cpp");
    {
      std::ofstream out(tmp_cpp);
      out << source;
      if (!out) throw Error(ErrorCode::Accelerator, {}, "cannot write " + tmp_cpp.string());
    }
    try {
      compilePlan(cxx, tmp_cpp, tmp);
    } catch (const Error&) {
      // Nothing of a failed build stays in the cache (a failed source was once 1.2 MB).
      fs::remove(tmp_cpp, ec);
      fs::remove(tmp, ec);
      throw;
    }
    fs::permissions(tmp, fs::perms::owner_all, ec);  // private whatever the umask (the linker sets the mode)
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
