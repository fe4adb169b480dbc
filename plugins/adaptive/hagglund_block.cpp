// Hagglund: the ADAPT block of Figure 4-70 (the thesis' FORTRAN subroutine), wrapping
// adaptive::StepResponseIdentifier: conditioning of the delayed samples from DEL U / DEL Y,
// Hagglund's U-D identifier, the parameter-estimate filter and the scaling of section 4.4.5.
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "adaptive/identifier.hpp"
#include "block_params.hpp"
#include "superblock/sdk.hpp"

namespace adaptive_blocks {
namespace {

using namespace superblock;

enum Port { kUDel, kY, kYDel, kA, kB };
enum Out { kH, kTheta, kFaultR, kPDiag };

// A finite number, else null (a statistic that never got a value).
nlohmann::json finiteOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// InternalState: theta, the U-D factors of P, the fault detector and the filters are nonlinear
// memory, not engine states; linearization holds them frozen (the frozen-parameter loop).
class HagglundBlock final : public Block, public InternalState {
 public:
  static auto declare() {
    using H = HagglundBlock;
    const auto ran = [](const H& b) { return b.id_.has_value(); };
    return Declaration<H>(
               "Hagglund", "adaptive",
               "ADAPT (Figure 4-70): Hagglund's recursive identifier of the step-response matrix H(T) = B1 "
               "(section 3.4, Appendix C; U-D factorised, one scalar update per output). Each sample: "
               "perturbations by differences and the epsilon low-pass (4-13..4-15) on every delayed sample "
               "pair from DEL U / DEL Y; the regressor of the vector difference equation (3-9), scaled by "
               "1/scale_factor (4-23); in mode b1 the other coefficients (the fixed part, from the plant's A, "
               "B by ZOH and the characteristic polynomial, recomputed when A or B change, or latched at "
               "switch-on with fixed_part = nominal) enter as omega (3-12); constant-information discounting "
               "(a), the fault detector (gamma1, gamma2, r0) and the delayed variance estimator (gamma3, "
               "tau, r1). Before switch_on only the variance estimator runs and H = H0. The estimate of B1 "
               "is rate limited (xi percent) and low-pass filtered (omega, Tustin) before it leaves on H. "
               "The estimator (theta, U, D, w, r, v, residual history) and the filters are internal memory, "
               "not engine states.")
        .param("mode", &H::mode_, "b1", "b1: identify B1 only; full: the whole order-N parameter vector (5.3.5)")
        .choices({"b1", "full"})
        .param("order", &H::order_, 4, "order N of the difference equation; b1 mode needs N = plant states")
        .atLeast(1)
        .atMost(10)
        .param("fixed_part", &H::fixed_part_, "current", "known coefficients from the current plant, or latched at switch-on")
        .choices({"current", "nominal"})
        .param("scale_factor", &H::scale_factor_, 1.0, "SF: theta scaled by SF, regressor by 1/SF (4-22, 4-23); 100 = 1/T")
        .param("switch_on", &H::switch_on_, 2.0, "time adaptation starts (5.3.1); H = H0 before")
        .unit("s")
        .param("a", &H::a_, 5e-5, "desired parameter variance, P -> a I (Table 4-3)")
        .param("gamma1", &H::gamma1_, 0.85, "fault detector direction filter (3-67), Table 4-3")
        .param("gamma2", &H::gamma2_, 0.95, "fault detector sign-test smoothing (3-69), Table 4-3")
        .param("r0", &H::r0_, 0.5, "fault threshold (3-64), Table 4-3")
        .param("gamma3", &H::gamma3_, 0.95, "variance estimator weighting (3-60), Table 4-3")
        .param("tau", &H::tau_, 20, "variance estimator delay (3-60), Table 4-3")
        .unit("samples")
        .atLeast(0)
        .atMost(100000)
        .param("r1", &H::r1_, 0.2, "variance estimator holds while r >= r1 (3-60), Table 4-3")
        .param("v0", &H::v0_, 1e-10, "initial prediction-error variance (5.3.1)")
        .unit("deg^2")
        .param("epsilon", &H::epsilon_, 0.2, "input/output perturbation filter constant (4-15), Table 4-3")
        .param("omega", &H::omega_, 2.25, "parameter-estimate filter pole (4-16), Table 4-3")
        .unit("rad/s")
        .param("xi", &H::xi_, 25.0, "parameter-estimate rate limit, percent of the last input (4-21b), Table 4-3")
        .unit("%")
        .param("lambda", &H::lambda_, 1e-6, "rate-limiter bypass band around zero (4-21a)")
        .param("H0", &H::h0_, tableA2B1(), std::string("initial step-response matrix: ") + kTableA2B1Doc)
        .param("C", &H::C_, {{1, 0, -1, 0}, {0, 0, 0, 1}},
               "plant output matrix (outputs x states); default flight-path angle and pitch rate (4-3)")
        .input("u_del", "[u(k-1); ...; u(k-L)] from DEL U, L >= order + 1")
        .input("y", "measured output y(k): the estimate at k uses it")
        .width("m, the outputs (rows of C)", [](const H& b) { return b.m_; })
        .input("y_del", "[y(k-1); ...; y(k-L)] from DEL Y, same L as u_del")
        .input("A", "plant A, row-major (the fixed part of the difference equation)")
        .width("n*n, n = columns of C (states)", [](const H& b) { return b.n_ * b.n_; })
        .input("B", "plant B, row-major")
        .width("n*m", [](const H& b) { return b.n_ * b.m_; })
        .output("H", "filtered step-response matrix estimate, row-major (H0 until switch-on)")
        .width("m*m", [](const H& b) { return b.m_ * b.m_; })
        .output("theta", "raw (unfiltered, unscaled) estimate of B1, row-major")
        .width("m*m", [](const H& b) { return b.m_ * b.m_; })
        .output("fault_r", "fault detector statistic r (3-69)")
        .width(1)
        .output("P_diag", "diagonal of the parameter covariance P (scaled parameters)")
        .width("b1: m*m; full: N m*m + N", [](const H& b) { return b.np_; })
        .feedthrough(all)  // the estimate at k uses y(k)
        .metric("max_r", "largest fault statistic after switch-on (null before)",
                [](const H& b) { return finiteOrNull(b.max_r_); })
        .when("the run initialized the block", ran)
        .metric("first_fault_time", "first time r >= r0 after switch-on, null when none",
                [](const H& b) { return b.first_fault_time_ >= 0.0 ? nlohmann::json(b.first_fault_time_) : nlohmann::json(nullptr); })
        .when("the run initialized the block", ran)
        .metric("fault_count", &H::fault_count_, "number of times r crossed r0 upwards")
        .when("the run initialized the block", ran)
        .metric("H", "final filtered estimate (outputs x outputs)", [](const H& b) { return matrixJson(b.id_->H()); })
        .when("the run initialized the block", ran)
        .metric("theta", "final raw estimate of B1", [](const H& b) { return matrixJson(b.id_->rawB1()); })
        .when("the run initialized the block", ran)
        .metric("health",
                "updates, skipped_updates (refused to keep P positive definite), no_information, fault_additions, "
                "min_d/max_d of the U-D factor, condition (of P at the end), plant_rejections (non-finite A, B), "
                "filter_holds",
                [](const H& b) { return b.health(); })
        .when("the run initialized the block", ran)
        .sampleTime(SampleTimeRule::Discrete)
        .example(R"({"id": "adapt", "sample_time": 0.01, "params": {"mode": "b1", "scale_factor": 100, "switch_on": 2.0}})");
  }

  void setup(const Params& p) {
    cfg_.mode = mode_ == "full" ? adaptive::EstimationMode::Full : adaptive::EstimationMode::B1;
    cfg_.fixed_part = fixed_part_ == "nominal" ? adaptive::FixedPart::Nominal : adaptive::FixedPart::Current;
    cfg_.order = order_;
    cfg_.scale_factor = scale_factor_;
    cfg_.switch_on = switch_on_;
    adaptive::HagglundConfig& h = cfg_.hagglund;
    h.a = a_, h.gamma1 = gamma1_, h.gamma2 = gamma2_, h.r0 = r0_, h.gamma3 = gamma3_, h.tau = tau_, h.r1 = r1_, h.v0 = v0_;
    adaptive::ConditioningConfig& c = cfg_.conditioning;
    c.epsilon = epsilon_, c.omega = omega_, c.xi = xi_, c.lambda = lambda_;
    cfg_.C = C_;
    m_ = static_cast<int>(C_.rows());
    n_ = static_cast<int>(C_.cols());
    cfg_.H0 = squareRowMajor(p, "H0", h0_, m_,
                             "outputs x outputs row-major, outputs = rows of C = " + std::to_string(m_));
    // Validate everything now (T is checked again with the real period in initialize()).
    np_ = withParamErrors(p, [&] { return adaptive::StepResponseIdentifier(n_, cfg_).parameters(); });
    params_ = p;
  }

  void inferWidths(Widths& w) override {
    Block::inferWidths(w);
    const int need = m_ * (cfg_.order + 1);
    for (int port : {kUDel, kYDel}) {
      const int width = w.in(port);
      if (width < 0) continue;
      if (width % m_ != 0 || width < need)
        widthError(where(),
                   "input '" + inputs()[port].name + "' has width " + std::to_string(width) + "; expected a multiple of " +
                       std::to_string(m_) + " (outputs) of at least " + std::to_string(need) +
                       " = outputs x (order + 1) delayed samples",
                   port);
    }
    if (w.in(kUDel) >= 0 && w.in(kYDel) >= 0 && w.in(kUDel) != w.in(kYDel))
      widthError(where(), "inputs 'u_del' (width " + std::to_string(w.in(kUDel)) + ") and 'y_del' (width " +
                              std::to_string(w.in(kYDel)) + ") must hold the same number of delayed samples");
  }

  void initialize(const InitContext& ctx) override {
    cfg_.T = ctx.sample_time.period;
    id_.emplace(withParamErrors(params_, [&] { return adaptive::StepResponseIdentifier(n_, cfg_); }));
    A_.setZero(n_, n_);
    B_.setZero(n_, m_);
    pdiag_.setZero(np_);
    last_tick_ = -1;
    max_r_ = -std::numeric_limits<double>::infinity();
    first_fault_time_ = -1.0;
    fault_count_ = 0;
    above_ = false;
    writeOutputs();
  }

  void output(const StepContext& ctx) override {
    // The estimate uses y(k) (feedthrough), so it is computed here; once per hit.
    if (ctx.tick != last_tick_) {
      last_tick_ = ctx.tick;
      const double* a = inData(kA);
      const double* b = inData(kB);
      for (int r = 0; r < n_; ++r) {
        for (int c = 0; c < n_; ++c) A_(r, c) = a[r * n_ + c];
        for (int c = 0; c < m_; ++c) B_(r, c) = b[r * m_ + c];
      }
      id_->step(ctx.t, in(kUDel), in(kY), in(kYDel), A_, B_);
      if (id_->adapting()) {
        const double r = id_->estimator().faultStatistic();
        if (r > max_r_) max_r_ = r;
        const bool above = r >= cfg_.hagglund.r0;
        if (above && !above_) {
          ++fault_count_;
          if (first_fault_time_ < 0.0) first_fault_time_ = ctx.t;
        }
        above_ = above;
      }
    }
    writeOutputs();
  }

 private:
  void writeOutputs() {
    double* h = outData(kH);
    double* th = outData(kTheta);
    for (int r = 0; r < m_; ++r)
      for (int c = 0; c < m_; ++c) {
        h[r * m_ + c] = id_->H()(r, c);
        th[r * m_ + c] = id_->rawB1()(r, c);
      }
    outData(kFaultR)[0] = id_->estimator().faultStatistic();
    id_->covarianceDiagonal(pdiag_);
    out(kPDiag) = pdiag_;
  }

  nlohmann::json health() const {
    const auto& hl = id_->estimator().health();
    return {{"updates", hl.updates},
            {"skipped_updates", hl.skipped_updates},
            {"no_information", hl.no_information},
            {"fault_additions", hl.fault_additions},
            {"skipped_fault_additions", hl.skipped_fault_additions},
            {"min_d", finiteOrNull(hl.min_d)},
            {"max_d", hl.max_d},
            {"condition", finiteOrNull(id_->estimator().covarianceCondition())},
            {"plant_rejections", id_->plantRejections()},
            {"filter_holds", id_->filterHolds()}};
  }

  // Parameters, as given (their defaults are the declaration's); setup() makes cfg_ of them.
  std::string mode_, fixed_part_;
  int order_ = 0, tau_ = 0;
  double scale_factor_ = 0, switch_on_ = 0, a_ = 0, gamma1_ = 0, gamma2_ = 0, r0_ = 0, gamma3_ = 0, r1_ = 0, v0_ = 0,
         epsilon_ = 0, omega_ = 0, xi_ = 0, lambda_ = 0;
  Eigen::VectorXd h0_;
  Eigen::MatrixXd C_;

  Params params_;
  adaptive::IdentifierConfig cfg_;
  int m_ = 0, n_ = 0, np_ = 0;
  std::optional<adaptive::StepResponseIdentifier> id_;
  Eigen::MatrixXd A_, B_;
  Eigen::VectorXd pdiag_;
  std::int64_t last_tick_ = -1;
  double max_r_ = 0.0, first_fault_time_ = -1.0;
  std::int64_t fault_count_ = 0;
  bool above_ = false;
};
SUPERBLOCK_BLOCK(HagglundBlock);

}  // namespace
}  // namespace adaptive_blocks
