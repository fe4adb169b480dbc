// The MPI transport of superblock sweep. Built when CMake finds MPI (sweep_mpi.cpp), else a stub
// (sweep_mpi_stub.cpp). MPI is initialised only when the environment says mpirun started the
// process (OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK), so the same binary runs on threads alone.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

#include "superblock/host/sweep.hpp"
#include "superblock/host/sweep_dealer.hpp"

namespace superblock::cli::mpi {

// Whether mpirun (or another PMI launcher) started this process.
bool launched();

struct Placement {
  int rank = 0, size = 1;
};
// This process's rank and the number of ranks, known before MPI_Init: {0, 1} when not launched,
// else read from the launcher's environment (OMPI_COMM_WORLD_RANK/SIZE, PMI_RANK/SIZE), so a
// rank can start its cases while MPI_Init waits on the launcher. Empty when the environment does
// not say, or when this build cannot run on that many ranks (Session::start() then tells why).
std::optional<Placement> placement();
// The launcher's environment alone (both builds use it).
std::optional<Placement> placementFromEnvironment();

class Session {
 public:
  // MPI_Init_thread(FUNNELED) when launched(), else a single-rank session without MPI. Throws
  // Error(Usage) when launched on several ranks by a build without MPI.
  static std::unique_ptr<Session> start();
  ~Session();
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool active() const { return active_; }

  // Rank 0's value to every rank.
  void broadcast(std::uint64_t& value) const;
  // Ranks > 0: one case outcome, then done() once, to rank 0.
  void send(const sweep::CaseOutcome& outcome) const;
  void done() const;
  // Ranks > 0: asks rank 0 for more cases (sweep_dealer.hpp); at most one question at a time.
  void ask() const;
  // Ranks > 0: rank 0's answer to ask() once it has come (an empty range: every case is dealt).
  std::optional<sweep::CaseRange> answer() const;
  // Rank 0: every outcome of the other ranks to `sink`, and deal()'s cases to each rank that
  // asks, until each of them said done().
  void receive(const std::function<void(sweep::CaseOutcome)>& sink,
               const std::function<sweep::CaseRange()>& deal) const;
  // Ends every rank (after a fatal error on one of them).
  [[noreturn]] void abort(int code) const;

 private:
  int rank_ = 0, size_ = 1;
  bool active_ = false;
};

}  // namespace superblock::cli::mpi
