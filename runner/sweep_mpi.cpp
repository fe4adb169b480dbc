// Ranks > 0 send each finished case (index, failed flag, row text) to rank 0, which writes
// results.csv in case order, and ask rank 0 for cases when their share runs low (two 64-bit
// numbers back: [begin, end)). Only the main thread of a rank calls MPI (MPI_THREAD_FUNNELED).
#include <mpi.h>

#include <chrono>
#include <cstring>
#include <iostream>
#include <thread>
#include <vector>

#include "sweep_mpi.hpp"

namespace superblock::cli::mpi {

namespace {
constexpr int kTagOutcome = 1;
constexpr int kTagDone = 2;
constexpr int kTagAsk = 3;
constexpr int kTagCases = 4;
}  // namespace

std::optional<Placement> placement() {
  if (!launched()) return Placement{};
  return placementFromEnvironment();
}

std::unique_ptr<Session> Session::start() {
  auto s = std::make_unique<Session>();
  if (!launched()) return s;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  s->active_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &s->rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &s->size_);
  return s;
}

Session::~Session() {
  if (active_) MPI_Finalize();
}

void Session::broadcast(std::uint64_t& value) const {
  if (active_) MPI_Bcast(&value, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
}

void Session::send(const sweep::CaseOutcome& outcome) const {
  std::vector<char> buf(9 + outcome.row.size());
  const std::uint64_t index = outcome.index;
  std::memcpy(buf.data(), &index, 8);
  buf[8] = outcome.failed ? 1 : 0;
  std::memcpy(buf.data() + 9, outcome.row.data(), outcome.row.size());
  MPI_Send(buf.data(), static_cast<int>(buf.size()), MPI_BYTE, 0, kTagOutcome, MPI_COMM_WORLD);
}

void Session::done() const { MPI_Send(nullptr, 0, MPI_BYTE, 0, kTagDone, MPI_COMM_WORLD); }

void Session::ask() const { MPI_Send(nullptr, 0, MPI_BYTE, 0, kTagAsk, MPI_COMM_WORLD); }

std::optional<sweep::CaseRange> Session::answer() const {
  int arrived = 0;
  MPI_Iprobe(0, kTagCases, MPI_COMM_WORLD, &arrived, MPI_STATUS_IGNORE);
  if (!arrived) return std::nullopt;
  std::uint64_t range[2] = {0, 0};
  MPI_Recv(range, 2, MPI_UINT64_T, 0, kTagCases, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return sweep::CaseRange{static_cast<std::size_t>(range[0]), static_cast<std::size_t>(range[1])};
}

void Session::receive(const std::function<void(sweep::CaseOutcome)>& sink,
                      const std::function<sweep::CaseRange()>& deal) const {
  int remaining = size_ - 1;
  std::vector<char> buf;
  while (remaining > 0) {
    // Poll and sleep rather than block in MPI_Probe: OpenMPI's blocking calls spin, and this
    // thread would take a core from rank 0's own workers (parallel efficiency 62% on 2 ranks). A
    // row waits at most 5 ms; a case takes about 10 ms.
    MPI_Status status;
    int pending = 0;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &pending, &status);
    if (!pending) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      continue;
    }
    int count = 0;
    MPI_Get_count(&status, MPI_BYTE, &count);
    buf.resize(static_cast<std::size_t>(count) + 1);
    MPI_Recv(buf.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    if (status.MPI_TAG == kTagDone) {
      --remaining;
      continue;
    }
    if (status.MPI_TAG == kTagAsk) {
      const sweep::CaseRange r = deal();
      const std::uint64_t range[2] = {r.begin, r.end};
      MPI_Send(range, 2, MPI_UINT64_T, status.MPI_SOURCE, kTagCases, MPI_COMM_WORLD);
      continue;
    }
    sweep::CaseOutcome o;
    std::uint64_t index = 0;
    std::memcpy(&index, buf.data(), 8);
    o.index = static_cast<std::size_t>(index);
    o.failed = buf[8] != 0;
    o.row.assign(buf.data() + 9, static_cast<std::size_t>(count) - 9);
    sink(std::move(o));
  }
}

void Session::abort(int code) const {
  std::cerr.flush();
  MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

}  // namespace superblock::cli::mpi
