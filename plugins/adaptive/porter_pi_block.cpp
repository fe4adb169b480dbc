// PorterPI: CTRL of Figure 4-9, u = K1 e + K2 Z with K1 = H^{-1} Sigma, K2 = rho K1 (2-46..2-48)
// from the step-response matrix on input H, and INTLIM.
#include <optional>
#include <string>

#include "adaptive/porter_pi.hpp"
#include "block_params.hpp"
#include "superblock/sdk.hpp"

namespace adaptive_blocks {
namespace {

using namespace superblock;

class PorterPIBlock final : public Block {
 public:
  static auto declare() {
    const auto m = [](const PorterPIBlock& b) { return b.m_; };
    const auto ran = [](const PorterPIBlock& b) { return b.pi_.has_value(); };
    return Declaration<PorterPIBlock>(
               "PorterPI", "control",
               "Porter's discrete PI model-following law (CTRL, Figure 4-9): u(k) = K1 e(k) + K2 Z(k), "
               "Z(k+1) = Z(k) + T e(k), K1 = H^-1 Sigma, K2 = rho K1 (eqs 2-46..2-48), with T the block's "
               "sample period. The gains are recomputed whenever the step-response matrix on input H "
               "changes; an H that is not finite or whose reciprocal condition number "
               "sigma_min/sigma_max (SVD) is below min_rcond is rejected and the last gains are held "
               "(section 4.4.5). INTLIM (section 4.3.2): while any command u_i >= pos_upper_i or "
               "u_i <= pos_lower_i, Z is not integrated. The limits only gate the integrator.")
        .param("sigma", &PorterPIBlock::sigma_, {0.3, 0.7}, "diagonal of the tuning matrix Sigma, one per output (Table 4-2)")
        .param("rho", &PorterPIBlock::rho_, 0.8, "ratio of integral to proportional control (Table 4-2)")
        .param("intlim", &PorterPIBlock::intlim_, true, "stop integrating while a surface is commanded to a position limit")
        .param("H0", &PorterPIBlock::h0_, tableA2B1(), std::string("gains until the first acceptable H: ") + kTableA2B1Doc)
        .param("min_rcond", &PorterPIBlock::min_rcond_, 1e-8, "smallest accepted reciprocal condition number of H")
        .input("e", "tracking error r - y")
        .width("m = entries of sigma", m)
        .input("H", "step-response matrix H(T) = B1, row-major")
        .width("m*m", [](const PorterPIBlock& b) { return b.m_ * b.m_; })
        .input("pos_upper", "upper position limit of each surface (INTLIM), same units as u")
        .width("m", m)
        .input("pos_lower", "lower position limit of each surface (INTLIM)")
        .width("m", m)
        .output("u", "surface commands")
        .width("m", m)
        .feedthrough("u", "e")
        .feedthrough("u", "H")
        // Z lives in the engine's discrete state so that linearization and snapshots see it.
        .discreteStates("the error integral Z (m)", m)
        .metric("gain_rejections", "H values rejected as singular, ill-conditioned or not finite",
                [](const PorterPIBlock& b) { return nlohmann::json(b.pi_->rejections()); })
        .when("the run initialized the block", ran)
        .metric("intlim_time", "seconds during which INTLIM held the integrator",
                [](const PorterPIBlock& b) { return nlohmann::json(static_cast<double>(b.pi_->heldSteps()) * b.cfg_.T); })
        .when("the run initialized the block", ran)
        .metric("intlim_steps", "samples during which INTLIM held the integrator",
                [](const PorterPIBlock& b) { return nlohmann::json(b.pi_->heldSteps()); })
        .when("the run initialized the block", ran)
        .metric("K1", "proportional gain matrix at the end of the run",
                [](const PorterPIBlock& b) { return matrixJson(b.pi_->K1()); })
        .when("the run initialized the block", ran)
        .metric("Z", "error integral at the end of the run", [](const PorterPIBlock& b) { return vectorJson(b.pi_->Z()); })
        .when("the run initialized the block", ran)
        .sampleTime(SampleTimeRule::Discrete)
        .example(R"({"id": "law", "sample_time": 0.01, "params": {"sigma": [0.3, 0.7], "rho": 0.8, "intlim": true}})");
  }

  void setup(const Params& p) {
    m_ = static_cast<int>(sigma_.size());
    H0_ = squareRowMajor(p, "H0", h0_, m_,
                         "an m x m matrix row-major, m = " + std::to_string(m_) + " entries of sigma");
    cfg_.sigma = sigma_;
    cfg_.rho = rho_;
    cfg_.intlim = intlim_;
    cfg_.min_rcond = min_rcond_;
    withParamErrors(p, [&] { adaptive::PorterPI check(cfg_, H0_); });  // validate before t=0
    params_ = p;  // initialize() validates again with the real sample period
  }

  void initialize(const InitContext& ctx) override {
    cfg_.T = ctx.sample_time.period;
    pi_.emplace(withParamErrors(params_, [&] { return adaptive::PorterPI(cfg_, H0_); }));
    H_.setZero(m_, m_);
    xd().setZero();
  }

  void output(const StepContext&) override {
    const double* h = inData(1);
    for (int r = 0; r < m_; ++r)
      for (int c = 0; c < m_; ++c) H_(r, c) = h[r * m_ + c];
    pi_->setStepResponse(H_);
    pi_->setIntegral(xd());
    pi_->output(in(0), out(0));
  }

  void update(const StepContext&) override {
    pi_->update(in(0), out(0), in(2), in(3));
    xd() = pi_->Z();
  }

 private:
  Eigen::VectorXd sigma_, h0_;
  double rho_ = 0, min_rcond_ = 0;  // parameters: their defaults are the declaration's
  bool intlim_ = false;
  Params params_;
  adaptive::PorterPIConfig cfg_;
  int m_ = 0;
  Eigen::MatrixXd H0_, H_;
  std::optional<adaptive::PorterPI> pi_;
};
SUPERBLOCK_BLOCK(PorterPIBlock);

}  // namespace
}  // namespace adaptive_blocks
