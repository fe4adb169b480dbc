// DiscreteStateSpace: x(k+1) = A x(k) + B u(k), y(k) = C x(k) + D u(k) at its sample hits.
#include "state_space_model.hpp"
#include "superblock/sdk.hpp"

namespace superblock::stdblocks {
namespace {

class DiscreteStateSpace final : public Block, public LinearSystem {
 public:
  static auto declare() {
    return declareSystem(Declaration<DiscreteStateSpace>(
                             "DiscreteStateSpace", "discrete",
                             "A discrete linear system x(k+1) = A x(k) + B u(k), y(k) = C x(k) + D u(k), x(0) = "
                             "x0, evaluated at its sample hits and held in between. Shapes as for StateSpace. "
                             "Direct feedthrough only when D has a nonzero element."),
                         "state transition matrix, n x n")
        .discreteStates("n = rows of A", [](const DiscreteStateSpace& b) { return b.states(); })
        .sampleTime(SampleTimeRule::Discrete)
        .example(R"({"id": "acc", "sample_time": 0.01, "params": {"A": 1.0, "B": 0.01, "C": 1.0}})");
  }

  void setup(const Params& p) { checkSystem(p); }
  void inferWidths(Widths& w) override { systemWidths(w, where()); }

  void initialize(const InitContext&) override {
    xd() = m_.x0;
    next_ = Eigen::VectorXd::Zero(m_.A.rows());
    Eigen::Map<Eigen::VectorXd> y = out(0);
    y.noalias() = m_.C * xd();  // held until the first hit (a sample offset delays it)
  }

  void output(const StepContext&) override {
    Eigen::Map<Eigen::VectorXd> y = out(0);
    y.noalias() = m_.C * xd();
    if (feedthrough_) y.noalias() += m_.D * in(0);
  }

  void update(const StepContext&) override {
    next_.noalias() = m_.A * xd();  // into a buffer: x appears on both sides
    next_.noalias() += m_.B * in(0);
    xd() = next_;
  }

 private:
  Eigen::VectorXd next_;
};
SUPERBLOCK_BLOCK(DiscreteStateSpace);

}  // namespace
}  // namespace superblock::stdblocks
