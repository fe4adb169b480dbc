#include "sweep_isolate.hpp"

#include <cerrno>
#include <charconv>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <thread>

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <QCoreApplication>

#include "superblock/host/registry.hpp"

extern char** environ;

namespace superblock::cli::isolate {

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kChildFd = 3;

// Reply framing (same binary on both ends): a kind byte, then fields. Strings are a 64-bit
// length and the bytes, so a row travels byte for byte whatever it holds.
constexpr char kRow = 'R', kLayout = 'L', kError = 'E';

void putU64(std::string& b, std::uint64_t v) { b.append(reinterpret_cast<const char*>(&v), 8); }
void putString(std::string& b, const std::string& s) {
  putU64(b, s.size());
  b += s;
}

// Reads fields of a reply; ok() false once a read ran past the end.
class Reader {
 public:
  explicit Reader(const std::string& b) : b_(b) {}
  std::uint64_t u64() {
    std::uint64_t v = 0;
    if (b_.size() - pos_ < 8) return bad_ = true, 0;
    std::memcpy(&v, b_.data() + pos_, 8);
    pos_ += 8;
    return v;
  }
  std::string string() {
    const std::uint64_t n = u64();
    if (bad_ || b_.size() - pos_ < n) return bad_ = true, std::string();
    std::string s = b_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  bool done() const { return !bad_ && pos_ == b_.size(); }

 private:
  const std::string& b_;
  std::size_t pos_ = 1;  // after the kind byte
  bool bad_ = false;
};

std::string errorReply(const Error& e) {
  std::string b(1, kError);
  putU64(b, static_cast<std::uint64_t>(e.code()));
  putString(b, e.where().file);
  putString(b, e.where().pointer);
  putString(b, e.where().block_path);
  std::uint64_t time = 0;
  std::memcpy(&time, &e.where().time, 8);
  putU64(b, time);
  putString(b, e.message());
  putU64(b, static_cast<std::uint64_t>(static_cast<std::int64_t>(e.port())));
  return b;
}

std::optional<Error> readError(const std::string& b) {
  Reader r(b);
  const std::uint64_t code = r.u64();
  Location where;
  where.file = r.string();
  where.pointer = r.string();
  where.block_path = r.string();
  const std::uint64_t time = r.u64();
  std::memcpy(&where.time, &time, 8);
  const std::string message = r.string();
  const auto port = static_cast<std::int64_t>(r.u64());
  if (!r.done() || code > static_cast<std::uint64_t>(ErrorCode::Internal)) return std::nullopt;
  Error e(static_cast<ErrorCode>(code), where, message);
  e.setPort(static_cast<int>(port));
  return e;
}

bool writeAll(int fd, const std::string& b) {
  for (std::size_t sent = 0; sent < b.size();) {
    const ssize_t n = ::send(fd, b.data() + sent, b.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    sent += static_cast<std::size_t>(n);
  }
  return true;
}

// "SIGSEGV (Segmentation fault)".
std::string signalName(int sig) {
  const char* abbrev = sigabbrev_np(sig);
  const char* descr = sigdescr_np(sig);
  std::string s = abbrev ? std::string("SIG") + abbrev : "signal " + std::to_string(sig);
  if (descr) s += std::string(" (") + descr + ")";
  return s;
}

}  // namespace

std::string secondsText(double seconds) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, seconds);
  return std::string(buf, r.ptr);
}

// ---- parent ----

struct Runner::Result {
  enum class End { Reply, Signal, Exit, Timeout, StartFailed, TooLarge } end = End::Exit;
  std::string reply;  // complete when end == Reply
  int code = 0;       // exit code (Exit) or signal (Signal)
  std::string why;    // StartFailed
};

Runner::Runner(const sweep::SweepSpec& spec, Options options) : spec_(spec), options_(std::move(options)) {
  exe_ = QCoreApplication::applicationFilePath().toStdString();
  if (exe_.empty()) exe_ = "superblock";
}

Runner::Result Runner::runChild(const std::string& request) const {
  Result result;
  int sv[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
    result.end = Result::End::StartFailed, result.why = std::string("socketpair: ") + std::strerror(errno);
    return result;
  }
  // dup2(3, 3) would leave close-on-exec set: keep the child's end off fd 3.
  if (sv[1] == kChildFd) {
    const int moved = ::fcntl(sv[1], F_DUPFD_CLOEXEC, kChildFd + 1);
    ::close(sv[1]);
    sv[1] = moved;
  }
  std::vector<std::string> args = {exe_, "sweep", spec_.file.string(), "--isolate-child", std::to_string(::getpid())};
  args.insert(args.end(), options_.child_args.begin(), options_.child_args.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t files;
  posix_spawnattr_t attr;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&files, sv[1], kChildFd);
  posix_spawn_file_actions_addclosefrom_np(&files, kChildFd + 1);
  posix_spawnattr_init(&attr);
  sigset_t none, all;
  sigemptyset(&none);
  sigfillset(&all);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &all);
  posix_spawnattr_setpgroup(&attr, 0);  // its own group: a time-out ends what it started too
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  pid_t pid = 0;
  const Clock::time_point started = Clock::now();
  // This process's own executable, even if its file was replaced since (a rebuild mid-sweep).
  int spawned = ::posix_spawn(&pid, "/proc/self/exe", &files, &attr, argv.data(), environ);
  if (spawned == ENOENT) spawned = ::posix_spawn(&pid, exe_.c_str(), &files, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attr);
  ::close(sv[1]);
  const int fd = sv[0];
  if (spawned != 0) {
    ::close(fd);
    result.end = Result::End::StartFailed, result.why = std::string("posix_spawn: ") + std::strerror(spawned);
    return result;
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);

  std::optional<Clock::time_point> deadline;
  if (options_.timeout)
    deadline = started + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(*options_.timeout));
  // Whether the child has ended (left a zombie: its group id stays ours to signal).
  siginfo_t info{};
  auto ended = [&] {
    info = {};
    return ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid;
  };
  std::size_t sent = 0;
  bool eof = false, exited = false, too_large = false, timed_out = false;
  char buf[65536];
  while (!(eof && exited)) {
    if (deadline && Clock::now() >= *deadline) {
      timed_out = true;
      break;
    }
    int wait_ms = 100;
    if (deadline)
      wait_ms = static_cast<int>(std::clamp<std::int64_t>(
          std::chrono::duration_cast<std::chrono::milliseconds>(*deadline - Clock::now()).count() + 1, 0, 100));
    if (eof) wait_ms = std::min(wait_ms, 2);  // its socket is closed: it is exiting
    pollfd p{fd, static_cast<short>((eof ? 0 : POLLIN) | (sent < request.size() ? POLLOUT : 0)), 0};
    ::poll(&p, eof ? 0 : 1, wait_ms);
    if (!eof && sent < request.size() && (p.revents & (POLLOUT | POLLERR | POLLHUP))) {
      const ssize_t n = ::send(fd, request.data() + sent, request.size() - sent, MSG_NOSIGNAL);
      if (n > 0) sent += static_cast<std::size_t>(n);
      else if (n < 0 && errno != EAGAIN && errno != EINTR) sent = request.size();  // it is gone
      if (sent == request.size()) ::shutdown(fd, SHUT_WR);
    }
    if (!eof && (p.revents & (POLLIN | POLLHUP | POLLERR))) {
      for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n > 0) {
          result.reply.append(buf, static_cast<std::size_t>(n));
          if (result.reply.size() > kMaxReply) {
            too_large = true;
            break;
          }
          continue;
        }
        if (n == 0 || (errno != EAGAIN && errno != EINTR)) eof = true;
        break;
      }
      if (too_large) break;
    }
    // Ended while a process it started still holds its socket: take what is there.
    if (!exited && ended()) {
      exited = true;
      if (!eof) {
        for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0 && result.reply.size() <= kMaxReply;)
          result.reply.append(buf, static_cast<std::size_t>(n));
        too_large = result.reply.size() > kMaxReply;
        eof = true;
      }
    }
  }
  ::close(fd);
  if (!exited) {
    ::kill(-pid, SIGTERM);
    for (const Clock::time_point grace = Clock::now() + kGrace; Clock::now() < grace && !ended();)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(-pid, SIGKILL);  // what is left of its group (the child is at least a zombie, or dies now)
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (timed_out) result.end = Result::End::Timeout;
  else if (too_large) result.end = Result::End::TooLarge;
  else if (WIFSIGNALED(status)) result.end = Result::End::Signal, result.code = WTERMSIG(status);
  else if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !result.reply.empty()) result.end = Result::End::Reply;
  else result.end = Result::End::Exit, result.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string Runner::describe(const Result& r) const {
  switch (r.end) {
    case Result::End::Timeout: return "timed out after " + secondsText(*options_.timeout) + " s (--case-timeout; its process was killed)";
    case Result::End::Signal: return "its process was killed by signal " + signalName(r.code) + " (sweep --isolate)";
    case Result::End::TooLarge:
      return "its process sent a reply larger than " + std::to_string(kMaxReply >> 20) + " MiB (sweep --isolate)";
    case Result::End::StartFailed: return "its process could not be started: " + r.why;
    case Result::End::Exit:
    case Result::End::Reply: break;
  }
  return "its process exited with code " + std::to_string(r.code) + " without a result (sweep --isolate)";
}

sweep::Layout Runner::probe() const {
  const nlohmann::json request = {{"mode", "probe"}, {"sweep_hash", spec_.hash}};
  const Result r = runChild(request.dump());
  const Location where{spec_.file.string(), "", "", -1.0};
  if (r.end == Result::End::Reply && r.reply[0] == kError)
    if (std::optional<Error> e = readError(r.reply)) throw *e;
  if (r.end == Result::End::Reply && r.reply[0] == kLayout) {
    Reader in(r.reply);
    const nlohmann::json j = nlohmann::json::parse(in.string(), nullptr, false);
    if (in.done() && !j.is_discarded()) return sweep::Layout::fromJson(j);
  }
  throw Error(ErrorCode::BlockFailure, where,
              "the probe (the diagram with the sweep's \"set\" variables, run for one base step): " + describe(r));
}

sweep::CaseOutcome Runner::runCase(const sweep::Layout& layout, std::size_t k) const {
  const nlohmann::json request = {
      {"mode", "case"}, {"case", k}, {"sweep_hash", spec_.hash}, {"layout", layout.toJson()}};
  const Result r = runChild(request.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  if (r.end == Result::End::Reply && r.reply[0] == kRow) {
    Reader in(r.reply);
    sweep::CaseOutcome o;
    o.index = k;
    o.failed = in.u64() != 0;
    o.row = in.string();
    if (in.done() && !o.row.empty()) return o;
  }
  std::string why = describe(r);
  if (r.end == Result::End::Reply && r.reply[0] == kError)
    if (std::optional<Error> e = readError(r.reply)) why = e->what();
  return sweep::failedCase(spec_, layout, k, why);
}

// ---- child ----

void serveChild(const sweep::SweepSpec& spec, const Registry& registry, const std::filesystem::path& out,
                SignalFormat format, const std::string& parent_pid) {
  // Ends with the parent (prctl's signal comes when the parent's spawning thread ends, and that
  // thread waits for this process); a parent already gone leaves nobody to answer.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (std::to_string(::getppid()) != parent_pid) ::_exit(3);
  std::signal(SIGTTOU, SIG_IGN);  // its own group writes to the terminal even under `stty tostop`
  ::fcntl(kChildFd, F_SETFD, FD_CLOEXEC);  // not into what a block starts
  auto reply = [](const std::string& b) {
    const bool ok = writeAll(kChildFd, b);
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    ::_exit(ok ? 0 : 4);  // no static destructors, no plugin unloading: the reply is the result
  };
  std::string text;
  char buf[65536];
  for (ssize_t n; (n = ::read(kChildFd, buf, sizeof buf)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 || text.size() > Runner::kMaxReply) ::_exit(5);
    text.append(buf, static_cast<std::size_t>(n));
  }
  try {
    const nlohmann::json request = nlohmann::json::parse(text);
    if (request.at("sweep_hash").get<std::string>() != spec.hash)
      throw Error(ErrorCode::Usage, {spec.file.string(), "", "", -1.0},
                  "the sweep file changed while the sweep ran (its SHA-256 is not the one the sweep started with)");
    if (request.at("mode") == "probe") {
      const sweep::Layout layout = sweep::Layout::probe(spec, registry);
      std::string b(1, kLayout);
      putString(b, layout.toJson().dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
      reply(b);
    }
    const sweep::Layout layout = sweep::Layout::fromJson(request.at("layout"));
    const sweep::CaseOutcome o = sweep::runCase(spec, layout, registry, request.at("case").get<std::size_t>(), out, format);
    std::string b(1, kRow);
    putU64(b, o.failed ? 1 : 0);
    putString(b, o.row);
    reply(b);
  } catch (const Error& e) {
    reply(errorReply(e));
  } catch (const std::exception& e) {
    reply(errorReply(Error(ErrorCode::Internal, {}, std::string("sweep --isolate child: ") + e.what())));
  }
  ::_exit(6);
}

}  // namespace superblock::cli::isolate
