// Hagglund: the ADAPT block of Figure 4-70 (the thesis' FORTRAN subroutine), wrapping
// adaptive::StepResponseIdentifier: conditioning of the delayed samples from DEL U / DEL Y,
// Hagglund's U-D identifier, the parameter-estimate filter and the scaling of section 4.4.5.
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "adaptive/identifier.hpp"
#include "adaptive_plugin.hpp"
#include "superblock/host/block_type.hpp"
#include "superblock/sdk/internal_state.hpp"
#include "superblock/host/registry.hpp"

namespace adaptive_blocks {
namespace {

using superblock::Block;
using superblock::ParamKind;
using superblock::Params;

enum Port { kUDel, kY, kYDel, kA, kB };
enum Out { kH, kTheta, kFaultR, kPDiag };

// InternalState: theta, the U-D factors of P, the fault detector and the filters are nonlinear
// memory, not engine states; linearization holds them frozen (the frozen-parameter loop).
class HagglundBlock final : public Block, public superblock::InternalState {
 public:
  explicit HagglundBlock(const Params& p) : params_(p), where_(p.blockLocation()) {
    cfg_.mode = p.string("mode") == "full" ? adaptive::EstimationMode::Full : adaptive::EstimationMode::B1;
    cfg_.fixed_part = p.string("fixed_part") == "nominal" ? adaptive::FixedPart::Nominal : adaptive::FixedPart::Current;
    const long order = p.integer("order");
    if (order < 1 || order > 10) p.fail("order", "must be 1..10, got " + std::to_string(order));
    cfg_.order = static_cast<int>(order);
    cfg_.scale_factor = p.scalar("scale_factor");
    cfg_.switch_on = p.scalar("switch_on");
    auto& h = cfg_.hagglund;
    h.a = p.scalar("a");
    h.gamma1 = p.scalar("gamma1");
    h.gamma2 = p.scalar("gamma2");
    h.r0 = p.scalar("r0");
    h.gamma3 = p.scalar("gamma3");
    const long tau = p.integer("tau");
    if (tau < 0 || tau > 100000) p.fail("tau", "must be 0..100000 samples, got " + std::to_string(tau));
    h.tau = static_cast<int>(tau);
    h.r1 = p.scalar("r1");
    h.v0 = p.scalar("v0");
    auto& c = cfg_.conditioning;
    c.epsilon = p.scalar("epsilon");
    c.omega = p.scalar("omega");
    c.xi = p.scalar("xi");
    c.lambda = p.scalar("lambda");
    cfg_.C = p.matrix("C");
    m_ = static_cast<int>(cfg_.C.rows());
    n_ = static_cast<int>(cfg_.C.cols());
    const Eigen::VectorXd h0 = p.vector("H0");
    if (h0.size() != m_ * m_)
      p.fail("H0", "has " + std::to_string(h0.size()) + " values; expected " + std::to_string(m_ * m_) +
                       " (outputs x outputs row-major, outputs = rows of C = " + std::to_string(m_) + ")");
    cfg_.H0 = Eigen::Map<const Eigen::Matrix<double, -1, -1, Eigen::RowMajor>>(h0.data(), m_, m_);
    // Validate everything now (T is checked again with the real period in initialize()).
    withParamErrors(p, [&] { check_.emplace(n_, cfg_); });
    np_ = check_->parameters();
    check_.reset();
    addInput("u_del", -1, "[u(k-1); ...; u(k-L)] from DEL U, L >= order + 1");
    addInput("y", m_, "measured output y(k)");
    addInput("y_del", -1, "[y(k-1); ...; y(k-L)] from DEL Y, same L as u_del");
    addInput("A", n_ * n_, "plant A, row-major (the fixed part of the difference equation)");
    addInput("B", n_ * m_, "plant B, row-major");
    addOutput("H", m_ * m_, "filtered step-response matrix estimate, row-major (H0 until switch-on)");
    addOutput("theta", m_ * m_, "raw (unfiltered, unscaled) estimate of B1, row-major");
    addOutput("fault_r", 1, "fault detector statistic r (3-69)");
    addOutput("P_diag", np_, "diagonal of the parameter covariance P (scaled parameters)");
  }

  void inferWidths(superblock::Widths& w) override {
    Block::inferWidths(w);
    const int need = m_ * (cfg_.order + 1);
    for (int port : {kUDel, kYDel}) {
      const int width = w.in(port);
      if (width < 0) continue;
      const char* name = port == kUDel ? "u_del" : "y_del";
      if (width % m_ != 0 || width < need)
        throw superblock::Error(superblock::ErrorCode::Width, where_,
                                std::string("input '") + name + "' has width " + std::to_string(width) +
                                    "; expected a multiple of " + std::to_string(m_) + " (outputs) of at least " +
                                    std::to_string(need) + " = outputs x (order + 1) delayed samples");
    }
    if (w.in(kUDel) >= 0 && w.in(kYDel) >= 0 && w.in(kUDel) != w.in(kYDel))
      throw superblock::Error(superblock::ErrorCode::Width, where_,
                              "inputs 'u_del' (width " + std::to_string(w.in(kUDel)) + ") and 'y_del' (width " +
                                  std::to_string(w.in(kYDel)) + ") must hold the same number of delayed samples");
  }

  void initialize(const superblock::InitContext& ctx) override {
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

  void output(const superblock::StepContext& ctx) override {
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

  nlohmann::json metrics() const override {
    if (!id_) return nullptr;
    const auto& hl = id_->estimator().health();
    nlohmann::json m;
    m["max_r"] = std::isfinite(max_r_) ? nlohmann::json(max_r_) : nlohmann::json(nullptr);
    m["first_fault_time"] = first_fault_time_ >= 0.0 ? nlohmann::json(first_fault_time_) : nlohmann::json(nullptr);
    m["fault_count"] = fault_count_;
    m["H"] = matrixJson(id_->H());
    m["theta"] = matrixJson(id_->rawB1());
    m["health"] = {{"updates", hl.updates},
                   {"skipped_updates", hl.skipped_updates},
                   {"no_information", hl.no_information},
                   {"fault_additions", hl.fault_additions},
                   {"skipped_fault_additions", hl.skipped_fault_additions},
                   {"min_d", std::isfinite(hl.min_d) ? nlohmann::json(hl.min_d) : nlohmann::json(nullptr)},
                   {"max_d", hl.max_d},
                   {"condition", std::isfinite(id_->estimator().covarianceCondition())
                                     ? nlohmann::json(id_->estimator().covarianceCondition())
                                     : nlohmann::json(nullptr)},
                   {"plant_rejections", id_->plantRejections()},
                   {"filter_holds", id_->filterHolds()}};
    return m;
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

  Params params_;
  superblock::Location where_;
  adaptive::IdentifierConfig cfg_;
  int m_ = 0, n_ = 0, np_ = 0;
  std::optional<adaptive::StepResponseIdentifier> check_, id_;
  Eigen::MatrixXd A_, B_;
  Eigen::VectorXd pdiag_;
  std::int64_t last_tick_ = -1;
  double max_r_ = 0.0, first_fault_time_ = -1.0;
  std::int64_t fault_count_ = 0;
  bool above_ = false;
};

superblock::ParamSpec num(const char* name, double def, const char* unit, const char* doc) {
  return {name, ParamKind::Scalar, def, unit, doc, {}};
}

}  // namespace

void registerHagglund(superblock::Registry& registry) {
  superblock::BlockTypeInfo info;
  info.type = "Hagglund";
  info.category = "adaptive";
  info.doc =
      "ADAPT (Figure 4-70): Hagglund's recursive identifier of the step-response matrix H(T) = B1 "
      "(section 3.4, Appendix C; U-D factorised, one scalar update per output). Each sample: "
      "perturbations by differences and the epsilon low-pass (4-13..4-15) on every delayed sample "
      "pair from DEL U / DEL Y; the regressor of the vector difference equation (3-9), scaled by "
      "1/scale_factor (4-23); in mode b1 the other coefficients (the fixed part, from the plant's A, "
      "B by ZOH and the characteristic polynomial, recomputed when A or B change, or latched at "
      "switch-on with fixed_part = nominal) enter as omega (3-12); constant-information discounting "
      "(a), the fault detector (gamma1, gamma2, r0) and the delayed variance estimator (gamma3, "
      "tau, r1). Before switch_on only the variance estimator runs and H = H0. The estimate of B1 "
      "is rate limited (xi percent) and low-pass filtered (omega, Tustin) before it leaves on H.";
  info.params = {
      {"mode", ParamKind::String, "b1", "", "b1: identify B1 only; full: the whole order-N parameter vector (5.3.5)", {"b1", "full"}},
      {"order", ParamKind::Integer, 4, "", "order N of the difference equation; b1 mode needs N = plant states", {}},
      {"fixed_part", ParamKind::String, "current", "", "known coefficients from the current plant, or latched at switch-on", {"current", "nominal"}},
      num("scale_factor", 1.0, "", "SF: theta scaled by SF, regressor by 1/SF (4-22, 4-23); 100 = 1/T"),
      num("switch_on", 2.0, "s", "time adaptation starts (5.3.1); H = H0 before"),
      num("a", 5e-5, "", "desired parameter variance, P -> a I (Table 4-3)"),
      num("gamma1", 0.85, "", "fault detector direction filter (3-67), Table 4-3"),
      num("gamma2", 0.95, "", "fault detector sign-test smoothing (3-69), Table 4-3"),
      num("r0", 0.5, "", "fault threshold (3-64), Table 4-3"),
      num("gamma3", 0.95, "", "variance estimator weighting (3-60), Table 4-3"),
      {"tau", ParamKind::Integer, 20, "samples", "variance estimator delay (3-60), Table 4-3", {}},
      num("r1", 0.2, "", "variance estimator holds while r >= r1 (3-60), Table 4-3"),
      num("v0", 1e-10, "deg^2", "initial prediction-error variance (5.3.1)"),
      num("epsilon", 0.2, "", "input/output perturbation filter constant (4-15), Table 4-3"),
      num("omega", 2.25, "rad/s", "parameter-estimate filter pole (4-16), Table 4-3"),
      num("xi", 25.0, "%", "parameter-estimate rate limit, percent of the last input (4-21b), Table 4-3"),
      num("lambda", 1e-6, "", "rate-limiter bypass band around zero (4-21a)"),
      {"H0", ParamKind::Vector, tableA2B1(), "", std::string("initial step-response matrix: ") + kTableA2B1Doc, {}},
      {"C", ParamKind::Matrix, nlohmann::json::array({nlohmann::json::array({1, 0, -1, 0}), nlohmann::json::array({0, 0, 0, 1})}), "",
       "plant output matrix (outputs x states); default flight-path angle and pitch rate (4-3)", {}},
  };
  info.inputs = {{"u_del", -1, "[u(k-1); ...; u(k-L)], L >= order + 1 (DEL U)"},
                 {"y", -1, "y(k), outputs = rows of C"},
                 {"y_del", -1, "[y(k-1); ...; y(k-L)] (DEL Y)"},
                 {"A", -1, "plant A (states x states, row-major)"},
                 {"B", -1, "plant B (states x outputs, row-major)"}};
  info.outputs = {{"H", -1, "filtered step-response matrix estimate (outputs^2, row-major)"},
                  {"theta", -1, "raw estimate of B1 (outputs^2, row-major, unscaled)"},
                  {"fault_r", 1, "fault detector statistic r"},
                  {"P_diag", -1, "diagonal of P (b1: outputs^2; full: N outputs^2 + N)"}};
  info.sample_time = superblock::SampleTimeRule::Discrete;
  info.feedthrough = "every output from every input (the estimate at k uses y(k))";
  info.states = "discrete, internal: estimator (theta, U, D, w, r, v, residual history), filters";
  info.metrics = {{"max_r", "largest fault statistic after switch-on (null before)"},
                  {"first_fault_time", "first time r >= r0 after switch-on, null when none"},
                  {"fault_count", "number of times r crossed r0 upwards"},
                  {"H", "final filtered estimate (outputs x outputs)"},
                  {"theta", "final raw estimate of B1"},
                  {"health", "updates, skipped_updates (refused to keep P positive definite), "
                             "no_information, fault_additions, min_d/max_d of the U-D factor, condition (of P at the end), "
                             "plant_rejections (non-finite A, B), filter_holds"}};
  info.example = {{"id", "adapt"},
                  {"type", "Hagglund"},
                  {"sample_time", 0.01},
                  {"params", {{"mode", "b1"}, {"scale_factor", 100}, {"switch_on", 2.0}}}};
  info.create = [](const Params& p) { return std::make_unique<HagglundBlock>(p); };
  registry.add(std::move(info));
}

}  // namespace adaptive_blocks
