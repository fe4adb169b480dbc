// DiscreteStateSpace: x(k+1) = A x(k) + B u(k), y(k) = C x(k) + D u(k) at its sample hits.
#include "state_space_model.hpp"
#include "std_blocks.hpp"

namespace superblock::stdblocks {
namespace {

class DiscreteStateSpace final : public Block {
 public:
  explicit DiscreteStateSpace(const Params& p) : m_(readStateSpace(p)), where_(p.blockLocation()) {
    feedthrough_ = m_.hasFeedthrough();
    addInput("u");
    addOutput("y");
  }

  void inferWidths(Widths& w) override {
    requireIn(w, 0, static_cast<int>(m_.B.cols()), where_, "u", "B is " + shape(m_.B) + " and D is " + shape(m_.D),
              rounds_.settled());
    requireOut(w, 0, static_cast<int>(m_.C.rows()), where_, "y", "C is " + shape(m_.C) + " and D is " + shape(m_.D));
  }
  bool feedthrough(int, int) const override { return feedthrough_; }
  int discreteStates() const override { return static_cast<int>(m_.A.rows()); }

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
  StateSpaceModel m_;
  Location where_;
  InferRounds rounds_;
  bool feedthrough_ = false;
  Eigen::VectorXd next_;
};

}  // namespace

void registerDiscreteStateSpace(Registry& registry) {
  BlockTypeInfo info;
  info.type = "DiscreteStateSpace";
  info.category = "discrete";
  info.doc = "A discrete linear system x(k+1) = A x(k) + B u(k), y(k) = C x(k) + D u(k), x(0) = "
             "x0, evaluated at its sample hits and held in between. Shapes as for StateSpace. "
             "Direct feedthrough only when D has a nonzero element.";
  info.params = {
      param("A", ParamKind::Matrix, nullptr, "", "state transition matrix, n x n"),
      param("B", ParamKind::Matrix, nullptr, "", "input matrix, n x m"),
      param("C", ParamKind::Matrix, nullptr, "", "output matrix, p x n"),
      param("D", ParamKind::Matrix, 0.0, "", "feedthrough matrix, p x m; 0 = zeros"),
      param("x0", ParamKind::Vector, 0.0, "", "initial state, n values; 0 = zeros"),
  };
  info.inputs = {{"u", -1, "input (width m = columns of B)"}};
  info.outputs = {{"y", -1, "output (width p = rows of C)"}};
  info.sample_time = SampleTimeRule::Discrete;
  info.feedthrough = "y from u when D != 0";
  info.states = "discrete: n = rows of A";
  info.example = {{"id", "acc"},
                  {"type", "DiscreteStateSpace"},
                  {"sample_time", 0.01},
                  {"params", {{"A", 1.0}, {"B", 0.01}, {"C", 1.0}}}};
  info.create = [](const Params& p) { return std::make_unique<DiscreteStateSpace>(p); };
  registry.add(std::move(info));
}

}  // namespace superblock::stdblocks
