// ActuatorMonitor: end-of-run statistics of a control surface for the thesis' actuator checks
// ("the control surface deflections are checked for possible reaching of position and/or rate
// limits", section 4.3.4): peak position and rate, and the time spent at a position limit and
// moving at the rate limit.
#include <algorithm>
#include <cmath>
#include <string>

#include "aero_blocks.hpp"
#include "aero_util.hpp"

namespace superblock::aero {
namespace {

class ActuatorMonitor final : public Block, public GeneratesCode {
 public:
  explicit ActuatorMonitor(const Params& p)
      : rate_limit_in_(p.vector("rate_limit")),
        pos_tol_(p.scalar("position_tolerance")),
        rate_tol_(p.scalar("rate_tolerance")),
        where_(p.blockLocation()) {
    for (Eigen::Index i = 0; i < rate_limit_in_.size(); ++i)
      if (!(rate_limit_in_(i) > 0.0))
        p.fail("rate_limit", "rate_limit must be > 0, got " + num(rate_limit_in_(i)));
    if (!(pos_tol_ >= 0.0)) p.fail("position_tolerance", "must be >= 0");
    if (!(rate_tol_ >= 0.0)) p.fail("rate_tolerance", "must be >= 0");
    fixed_ = rate_limit_in_.size() > 1 ? static_cast<int>(rate_limit_in_.size()) : -1;
    addInput("position", -1, "surface position");
    addInput("rate", -1, "surface rate (zero while stopped at a position limit)");
    addInput("upper", -1, "upper position limit");
    addInput("lower", -1, "lower position limit");
  }

  void inferWidths(Widths& w) override {
    int n = fixed_;
    for (int i = 0; i < 4 && n < 0; ++i) n = w.in(i);
    if (n < 0) return;
    const char* names[] = {"position", "rate", "upper", "lower"};
    for (int i = 0; i < 4; ++i)
      requireIn(w, i, n, where_, names[i], "one element per surface (rate_limit has " +
                                               std::to_string(rate_limit_in_.size()) + ")");
  }

  bool feedthrough(int, int) const override { return false; }

  void initialize(const InitContext&) override {
    n_ = inputWidth(0);
    rate_limit_ = rate_limit_in_.size() == 1 ? Eigen::VectorXd::Constant(n_, rate_limit_in_(0))
                                             : rate_limit_in_;
    // setZero/setConstant keep the storage of an earlier run (same n): writeCode's fields stay valid.
    max_abs_pos_.setZero(n_);
    max_abs_rate_.setZero(n_);
    max_pos_.setConstant(n_, -HUGE_VAL);
    min_pos_.setConstant(n_, HUGE_VAL);
    time_pos_.setZero(n_);
    time_rate_.setZero(n_);
    at_pos_.setZero(n_);
    at_rate_.setZero(n_);
    started_ = false;
  }

  // update() statement for statement, per element.
  bool writeCode(Method m, CodeWriter& w) override {
    if (m == Method::Output) {
      w.line("/* output() does nothing */");
      return true;
    }
    if (m != Method::Update) return false;
    const std::string started = w.field(&started_, "bool"), t_prev = w.field(&t_prev_, "double");
    const std::string dt = w.local();
    w.line("const double " + dt + " = " + started + " ? " + w.time() + " - " + t_prev + " : 0.0;");
    for (int i = 0; i < n_; ++i) {
      auto f = [&](auto& v, const char* type) { return w.field(&v(i), type); };
      const std::string pos = w.in(0, i), rate = w.in(1, i), ap = f(at_pos_, "int"), ar = f(at_rate_, "int");
      w.line(f(time_pos_, "double") + " += " + ap + " * " + dt + ";");
      w.line(f(time_rate_, "double") + " += " + ar + " * " + dt + ";");
      const std::string map = f(max_abs_pos_, "double"), mar = f(max_abs_rate_, "double");
      const std::string mp = f(max_pos_, "double"), np = f(min_pos_, "double");
      w.line(map + " = std::max(" + map + ", std::abs(" + pos + "));");
      w.line(mar + " = std::max(" + mar + ", std::abs(" + rate + "));");
      w.line(mp + " = std::max(" + mp + ", " + pos + ");");
      w.line(np + " = std::min(" + np + ", " + pos + ");");
      w.line(ap + " = " + pos + " >= " + w.in(2, i) + " - " + w.number(pos_tol_) + " || " + pos + " <= " + w.in(3, i) +
             " + " + w.number(pos_tol_) + ";");
      w.line(ar + " = std::abs(" + rate + ") >= " + w.number(rate_limit_(i)) + " * (1.0 - " + w.number(rate_tol_) + ");");
    }
    w.line(t_prev + " = " + w.time() + ";");
    w.line(started + " = true;");
    return true;
  }

  void output(const StepContext&) override {}

  // Left-rectangle accounting over the major steps: the state seen at t_k counts for [t_k, t_k+1).
  void update(const StepContext& ctx) override {
    const double* pos = inData(0);
    const double* rate = inData(1);
    const double* up = inData(2);
    const double* lo = inData(3);
    const double dt = started_ ? ctx.t - t_prev_ : 0.0;
    for (int i = 0; i < n_; ++i) {
      time_pos_(i) += at_pos_(i) * dt;
      time_rate_(i) += at_rate_(i) * dt;
      max_abs_pos_(i) = std::max(max_abs_pos_(i), std::abs(pos[i]));
      max_abs_rate_(i) = std::max(max_abs_rate_(i), std::abs(rate[i]));
      max_pos_(i) = std::max(max_pos_(i), pos[i]);
      min_pos_(i) = std::min(min_pos_(i), pos[i]);
      at_pos_(i) = pos[i] >= up[i] - pos_tol_ || pos[i] <= lo[i] + pos_tol_;
      at_rate_(i) = std::abs(rate[i]) >= rate_limit_(i) * (1.0 - rate_tol_);
    }
    t_prev_ = ctx.t;
    started_ = true;
  }

  nlohmann::json metrics() const override {
    if (!started_) return nullptr;
    return {{"max_abs_position", perElement(max_abs_pos_)},
            {"max_position", perElement(max_pos_)},
            {"min_position", perElement(min_pos_)},
            {"max_abs_rate", perElement(max_abs_rate_)},
            {"time_at_position_limit", perElement(time_pos_)},
            {"time_at_rate_limit", perElement(time_rate_)}};
  }

 private:
  Eigen::VectorXd rate_limit_in_, rate_limit_;
  double pos_tol_, rate_tol_;
  Location where_;
  int fixed_ = -1, n_ = 0;
  Eigen::VectorXd max_abs_pos_, max_abs_rate_, max_pos_, min_pos_, time_pos_, time_rate_;
  Eigen::VectorXi at_pos_, at_rate_;
  double t_prev_ = 0.0;
  bool started_ = false;
};

}  // namespace

void registerActuatorMonitor(Registry& registry) {
  BlockTypeInfo info;
  info.type = "ActuatorMonitor";
  info.category = "aero";
  info.doc =
      "Watches a control surface: peak position and rate, and the time at the position and rate "
      "limits, for the thesis' surface checks (section 4.3.4, Table 4-1). A sink; over the major "
      "steps it records the peak |position| and |rate| and the time spent at a position limit "
      "(position within position_tolerance of upper or lower, or beyond) and at the rate limit "
      "(|rate| >= rate_limit * (1 - rate_tolerance)). Feed it the "
      "surface rate after the rate canceller, so a surface stopped at a position limit is not "
      "counted as rate limited.";
  info.params = {
      param("rate_limit", ParamKind::Vector, nullptr, "deg/s", "rate limit (scalar or per element)"),
      param("position_tolerance", ParamKind::Scalar, 1e-6, "deg", "distance from a limit counted as at the limit"),
      param("rate_tolerance", ParamKind::Scalar, 1e-9, "", "relative tolerance on the rate limit"),
  };
  info.inputs = {{"position", -1, "surface position"},
                 {"rate", -1, "surface rate"},
                 {"upper", -1, "upper position limit"},
                 {"lower", -1, "lower position limit"}};
  info.sample_time = SampleTimeRule::Inherited;
  info.feedthrough = "none (no outputs)";
  info.states = "none";
  info.metrics = {
      {"max_abs_position", "peak |position| (deg)"},
      {"max_position", "largest position (deg)"},
      {"min_position", "smallest position (deg)"},
      {"max_abs_rate", "peak |rate| (deg/s)"},
      {"time_at_position_limit", "time at a position limit (s)"},
      {"time_at_rate_limit", "time moving at the rate limit (s)"}};
  info.example = {{"id", "monitor"}, {"type", "ActuatorMonitor"}, {"params", {{"rate_limit", 90}}}};
  info.create = [](const Params& p) { return std::make_unique<ActuatorMonitor>(p); };
  registry.add(std::move(info));
}

}  // namespace superblock::aero
