// Built without MPI: a single rank, and a clear error when started by mpirun on several ranks.
#include <cstdlib>
#include <string>

#include "sweep_mpi.hpp"

namespace superblock::cli::mpi {

std::optional<Placement> placement() {
  if (!launched()) return Placement{};
  const auto at = placementFromEnvironment();
  if (at && at->size == 1) return at;
  return std::nullopt;  // start() reports a launch on several ranks
}

std::unique_ptr<Session> Session::start() {
  if (launched()) {
    const auto at = placementFromEnvironment();
    if (at && at->size > 1)
      throw Error(ErrorCode::Usage, {},
                  "this superblock was built without MPI, so it cannot share a sweep across the " +
                      std::to_string(at->size) + " ranks of mpirun; install libopenmpi-dev and rebuild, "
                      "or run superblock sweep without mpirun (it uses threads)");
  }
  return std::make_unique<Session>();
}

Session::~Session() = default;
void Session::broadcast(std::uint64_t&) const {}
void Session::send(const sweep::CaseOutcome&) const {}
void Session::done() const {}
void Session::ask() const {}
std::optional<sweep::CaseRange> Session::answer() const { return sweep::CaseRange{}; }
void Session::receive(const std::function<void(sweep::CaseOutcome)>&, const std::function<sweep::CaseRange()>&) const {}
void Session::abort(int code) const { std::exit(code); }

}  // namespace superblock::cli::mpi
