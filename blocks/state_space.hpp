// StateSpace: dx/dt = A x + B u, y = C x + D u (declared in state_space.cpp). TransferFunction
// derives from it with a realised system.
#pragma once

#include "kernels/continuous.hpp"
#include "law_block.hpp"
#include "state_space_model.hpp"

namespace superblock::stdblocks {

class StateSpace : public LawBlock<StateSpace>, public LinearSystem, public NoUpdate {
 public:
  static Declaration<StateSpace> declare();
  void setup(const Params& p) {
    checkSystem(p);
    prepare();
  }
  void inferWidths(Widths& w) override { systemWidths(w, where()); }
  void initialize(const InitContext&) override { x() = m_.x0; }

  // The kernels cover first-order SISO systems (actuator lags, anti-aliasing filters) and n = 2..4
  // states with m, p <= 2 (the thesis airframe, the peer plant): the sizes whose interpreted sums
  // were Eigen's fixed-size ones. Other sizes keep Eigen's dynamic products and are called.
  bool inlined() const { return small_; }
  // y = C x + D u (C x when D is zero), dx = A x + B u, row by row.
  template <class L>
  void outputLaw(L& l) {
    if (feedthrough_)
      l.call(SUPERBLOCK_KERNEL(sbstd::productSum), matrix(l, Cr_), l.states(), l.constant(n_), matrix(l, Dr_),
             l.inputs(0), l.constant(m_in_), l.outputs(0), l.constant(p_out_));
    else
      l.call(SUPERBLOCK_KERNEL(sbstd::product), matrix(l, Cr_), l.states(), l.constant(n_), l.outputs(0),
             l.constant(p_out_));
  }
  template <class L>
  void derivativesLaw(L& l) {
    l.call(SUPERBLOCK_KERNEL(sbstd::productSum), matrix(l, Ar_), l.states(), l.constant(n_), matrix(l, Br_),
           l.inputs(0), l.constant(m_in_), l.derivatives(), l.constant(n_));
  }
  void output(const StepContext& ctx) override;
  void derivatives(const StepContext& ctx) override;

 protected:
  // After the model is set: sizes, the choice of kernels, row-major copies.
  void prepare();

 private:
  // Row-major: one row is one sum, in the same order in the kernels and the dynamic products.
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  template <class L>
  static auto matrix(L& l, const RowMajor& m) {
    return l.numbers(m.data(), static_cast<int>(m.size()));
  }

  RowMajor Ar_, Br_, Cr_, Dr_;
  long n_ = 0, m_in_ = 0, p_out_ = 0;  // states, inputs, outputs
  bool small_ = false;
};

}  // namespace superblock::stdblocks
