// TransferFunction: a proper SISO num(s)/den(s), realised in controllable canonical form.
#include "state_space_model.hpp"
#include "std_blocks.hpp"

namespace superblock::stdblocks {
namespace {

// num, den in descending powers of s. With den = [1, a1, ..., an] (normalised) and num padded to
// [b0, b1, ..., bn]: x1' = -a1 x1 - ... - an xn + u, x(i+1)' = x(i), y = sum (bi - b0 ai) xi + b0 u.
StateSpaceModel realise(const Params& p) {
  Eigen::VectorXd num = p.vector("num"), den = p.vector("den");
  if (den.size() == 0 || den(0) == 0.0)
    p.fail("den", "the leading coefficient of den must be nonzero (den = [" + join(den) + "])");
  if (num.size() == 0) p.fail("num", "num is empty; give at least one coefficient");
  Eigen::Index lead = 0;  // leading zeros of num do not raise its degree
  while (lead + 1 < num.size() && num(lead) == 0.0) ++lead;
  num = num.tail(num.size() - lead).eval();
  const Eigen::Index n = den.size() - 1;
  if (num.size() - 1 > n)
    p.fail("num", "improper transfer function: num has degree " + std::to_string(num.size() - 1) +
                      " but den has degree " + std::to_string(n) + "; deg(num) <= deg(den) is required");
  const double a0 = den(0);
  den /= a0;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n + 1);
  b.tail(num.size()) = num / a0;

  StateSpaceModel m;
  m.A = Eigen::MatrixXd::Zero(n, n);
  m.B = Eigen::MatrixXd::Zero(n, 1);
  m.C = Eigen::MatrixXd::Zero(1, n);
  m.D = Eigen::MatrixXd::Constant(1, 1, b(0));
  m.x0 = Eigen::VectorXd::Zero(n);
  if (n > 0) {
    m.A.row(0) = -den.tail(n).transpose();
    m.A.bottomLeftCorner(n - 1, n - 1).setIdentity();
    m.B(0, 0) = 1.0;
    m.C.row(0) = (b.tail(n) - b(0) * den.tail(n)).transpose();
  }
  return m;
}

}  // namespace

void registerTransferFunction(Registry& registry) {
  BlockTypeInfo info;
  info.type = "TransferFunction";
  info.category = "continuous";
  info.doc = "A continuous SISO transfer function num(s)/den(s), coefficients in descending powers "
             "of s. It must be proper (deg num <= deg den) with a nonzero leading den coefficient; "
             "it is realised in controllable canonical form with zero initial state (deg den = 0 "
             "is a pure gain without states).";
  info.params = {
      param("num", ParamKind::Vector, nullptr, "", "numerator coefficients, descending powers of s"),
      param("den", ParamKind::Vector, nullptr, "", "denominator coefficients, descending powers of s"),
  };
  info.inputs = {{"u", 1, "scalar input"}};
  info.outputs = {{"y", 1, "scalar output"}};
  info.sample_time = SampleTimeRule::Continuous;
  info.feedthrough = "y from u when deg num = deg den";
  info.states = "continuous: n = deg den";
  info.example = {{"id", "servo"},
                  {"type", "TransferFunction"},
                  {"params", {{"num", nlohmann::json::array({16.0})}, {"den", nlohmann::json::array({1.0, 5.6, 16.0})}}}};
  info.create = [](const Params& p) { return makeContinuousStateSpace(realise(p), p.blockLocation()); };
  registry.add(std::move(info));
}

}  // namespace superblock::stdblocks
