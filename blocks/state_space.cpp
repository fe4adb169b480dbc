// StateSpace: dx/dt = A x + B u, y = C x + D u.
#include "state_space_model.hpp"
#include "std_blocks.hpp"

namespace superblock::stdblocks {
namespace {

class StateSpace final : public Block {
 public:
  StateSpace(StateSpaceModel m, const Location& where) : m_(std::move(m)), where_(where) {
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
  int continuousStates() const override { return static_cast<int>(m_.A.rows()); }
  void initialize(const InitContext&) override { x() = m_.x0; }

  void output(const StepContext&) override {
    Eigen::Map<Eigen::VectorXd> y = out(0);
    if (m_.A.rows() > 0) y.noalias() = m_.C * x();
    else y.setZero();
    if (feedthrough_) y.noalias() += m_.D * in(0);
  }

  void derivatives(const StepContext&) override {
    Eigen::Map<Eigen::VectorXd> d = dx();
    d.noalias() = m_.A * x();
    d.noalias() += m_.B * in(0);
  }

 private:
  StateSpaceModel m_;
  Location where_;
  InferRounds rounds_;
  bool feedthrough_ = false;
};

}  // namespace

std::unique_ptr<Block> makeContinuousStateSpace(StateSpaceModel m, const Location& where) {
  return std::make_unique<StateSpace>(std::move(m), where);
}

void registerStateSpace(Registry& registry) {
  BlockTypeInfo info;
  info.type = "StateSpace";
  info.category = "continuous";
  info.doc = "A continuous linear system dx/dt = A x + B u, y = C x + D u, x(0) = x0. A is n x n, "
             "B n x m, C p x n, D p x m (or 0); u has width m, y width p. Direct feedthrough only "
             "when D has a nonzero element.";
  info.params = {
      param("A", ParamKind::Matrix, nullptr, "", "state matrix, n x n"),
      param("B", ParamKind::Matrix, nullptr, "", "input matrix, n x m"),
      param("C", ParamKind::Matrix, nullptr, "", "output matrix, p x n"),
      param("D", ParamKind::Matrix, 0.0, "", "feedthrough matrix, p x m; 0 = zeros"),
      param("x0", ParamKind::Vector, 0.0, "", "initial state, n values; 0 = zeros"),
  };
  info.inputs = {{"u", -1, "input (width m = columns of B)"}};
  info.outputs = {{"y", -1, "output (width p = rows of C)"}};
  info.sample_time = SampleTimeRule::Continuous;
  info.feedthrough = "y from u when D != 0";
  info.states = "continuous: n = rows of A";
  info.example = {{"id", "plant"},
                  {"type", "StateSpace"},
                  {"params", {{"A", nlohmann::json::parse("[[0, 1], [-16, -5.6]]")},
                              {"B", nlohmann::json::parse("[[0], [16]]")},
                              {"C", nlohmann::json::parse("[[1, 0]]")}}}};
  info.create = [](const Params& p) { return makeContinuousStateSpace(readStateSpace(p), p.blockLocation()); };
  registry.add(std::move(info));
}

}  // namespace superblock::stdblocks
