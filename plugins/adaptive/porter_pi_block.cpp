// PorterPI: CTRL of Figure 4-9, u = K1 e + K2 Z with K1 = H^{-1} Sigma, K2 = rho K1 (2-46..2-48)
// from the step-response matrix on input H, and INTLIM.
#include <memory>
#include <optional>

#include "adaptive/porter_pi.hpp"
#include "adaptive_plugin.hpp"
#include "superblock/host/block_type.hpp"
#include "superblock/host/registry.hpp"

namespace adaptive_blocks {
namespace {

using superblock::Block;
using superblock::ParamKind;
using superblock::Params;

class PorterPIBlock final : public Block {
 public:
  explicit PorterPIBlock(const Params& p) : params_(p) {
    cfg_.sigma = p.vector("sigma");
    cfg_.rho = p.scalar("rho");
    cfg_.intlim = p.boolean("intlim");
    cfg_.min_rcond = p.scalar("min_rcond");
    m_ = static_cast<int>(cfg_.sigma.size());
    const Eigen::VectorXd h0 = p.vector("H0");
    if (h0.size() != m_ * m_)
      p.fail("H0", "has " + std::to_string(h0.size()) + " values; expected " + std::to_string(m_ * m_) +
                       " (an m x m matrix row-major, m = " + std::to_string(m_) + " entries of sigma)");
    H0_ = Eigen::Map<const Eigen::Matrix<double, -1, -1, Eigen::RowMajor>>(h0.data(), m_, m_);
    withParamErrors(p, [&] { adaptive::PorterPI check(cfg_, H0_); });  // validate before t=0
    addInput("e", m_, "tracking error r - y");
    addInput("H", m_ * m_, "step-response matrix H(T), row-major");
    addInput("pos_upper", m_, "upper position limit of each surface (INTLIM)");
    addInput("pos_lower", m_, "lower position limit of each surface (INTLIM)");
    addOutput("u", m_, "surface commands");
  }

  bool feedthrough(int input, int) const override { return input <= 1; }  // e and H, not the limits
  // Z lives in the engine's discrete state so that linearization and snapshots see it.
  int discreteStates() const override { return m_; }

  void initialize(const superblock::InitContext& ctx) override {
    cfg_.T = ctx.sample_time.period;
    pi_.emplace(withParamErrors(params_, [&] { return adaptive::PorterPI(cfg_, H0_); }));
    H_.setZero(m_, m_);
    xd().setZero();
  }

  void output(const superblock::StepContext&) override {
    const double* h = inData(1);
    for (int r = 0; r < m_; ++r)
      for (int c = 0; c < m_; ++c) H_(r, c) = h[r * m_ + c];
    pi_->setStepResponse(H_);
    pi_->setIntegral(xd());
    pi_->output(in(0), out(0));
  }

  void update(const superblock::StepContext&) override {
    pi_->update(in(0), out(0), in(2), in(3));
    xd() = pi_->Z();
  }

  nlohmann::json metrics() const override {
    if (!pi_) return nullptr;
    return {{"gain_rejections", pi_->rejections()},
            {"intlim_time", static_cast<double>(pi_->heldSteps()) * cfg_.T},
            {"intlim_steps", pi_->heldSteps()},
            {"K1", matrixJson(pi_->K1())},
            {"Z", vectorJson(pi_->Z())}};
  }

 private:
  Params params_;
  adaptive::PorterPIConfig cfg_;
  int m_ = 0;
  Eigen::MatrixXd H0_, H_;
  std::optional<adaptive::PorterPI> pi_;
};

}  // namespace

void registerPorterPI(superblock::Registry& registry) {
  superblock::BlockTypeInfo info;
  info.type = "PorterPI";
  info.category = "control";
  info.doc =
      "Porter's discrete PI model-following law (CTRL, Figure 4-9): u(k) = K1 e(k) + K2 Z(k), "
      "Z(k+1) = Z(k) + T e(k), K1 = H^-1 Sigma, K2 = rho K1 (eqs 2-46..2-48), with T the block's "
      "sample period. The gains are recomputed whenever the step-response matrix on input H "
      "changes; an H that is not finite or whose reciprocal condition number "
      "sigma_min/sigma_max (SVD) is below min_rcond is rejected and the last gains are held "
      "(section 4.4.5). INTLIM (section 4.3.2): while any command u_i >= pos_upper_i or "
      "u_i <= pos_lower_i, Z is not integrated.";
  info.params = {
      {"sigma", ParamKind::Vector, {0.3, 0.7}, "", "diagonal of the tuning matrix Sigma, one per output (Table 4-2)", {}},
      {"rho", ParamKind::Scalar, 0.8, "", "ratio of integral to proportional control (Table 4-2)", {}},
      {"intlim", ParamKind::Boolean, true, "", "stop integrating while a surface is commanded to a position limit", {}},
      {"H0", ParamKind::Vector, tableA2B1(), "", std::string("gains until the first acceptable H: ") + kTableA2B1Doc, {}},
      {"min_rcond", ParamKind::Scalar, 1e-8, "", "smallest accepted reciprocal condition number of H", {}},
  };
  info.inputs = {{"e", -1, "tracking error r - y (m = entries of sigma)"},
                 {"H", -1, "step-response matrix H(T) = B1, m x m row-major"},
                 {"pos_upper", -1, "upper surface position limits (m), same units as u"},
                 {"pos_lower", -1, "lower surface position limits (m)"}};
  info.outputs = {{"u", -1, "surface commands (m)"}};
  info.sample_time = superblock::SampleTimeRule::Discrete;
  info.feedthrough = "u from e and H (not from the limits, which only gate the integrator)";
  info.states = "discrete: the error integral Z (m)";
  info.metrics = {{"gain_rejections", "H values rejected as singular, ill-conditioned or not finite"},
                  {"intlim_time", "seconds during which INTLIM held the integrator"},
                  {"intlim_steps", "samples during which INTLIM held the integrator"},
                  {"K1", "proportional gain matrix at the end of the run"},
                  {"Z", "error integral at the end of the run"}};
  info.example = {{"id", "law"},
                  {"type", "PorterPI"},
                  {"sample_time", 0.01},
                  {"params", {{"sigma", {0.3, 0.7}}, {"rho", 0.8}, {"intlim", true}}}};
  info.create = [](const Params& p) { return std::make_unique<PorterPIBlock>(p); };
  registry.add(std::move(info));
}

}  // namespace adaptive_blocks
