// ActuatorMonitor: end-of-run statistics of a control surface for the thesis' actuator checks
// ("the control surface deflections are checked for possible reaching of position and/or rate
// limits", section 4.3.4): peak position and rate, and the time spent at a position limit and
// moving at the rate limit.
#include <cmath>
#include <string>

#include "kernels/actuator.hpp"
#include "superblock/sdk.hpp"

namespace superblock::aero {
namespace {

// A metric value: a scalar for one element, else an array.
nlohmann::json perElement(const Eigen::VectorXd& v) {
  if (v.size() == 1) return v(0);
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}

class ActuatorMonitor final : public Block, public GeneratesCode {
 public:
  static auto declare() {
    auto d = Declaration<ActuatorMonitor>(
                 "ActuatorMonitor", "aero",
                 "Watches a control surface: peak position and rate, and the time at the position and rate "
                 "limits, for the thesis' surface checks (section 4.3.4, Table 4-1). A sink; over the major "
                 "steps it records the peak |position| and |rate| and the time spent at a position limit "
                 "(position within position_tolerance of upper or lower, or beyond) and at the rate limit "
                 "(|rate| >= rate_limit * (1 - rate_tolerance)). Feed it the surface rate after the rate "
                 "canceller, so a surface stopped at a position limit is not counted as rate limited. Every "
                 "input has one element per surface.")
                 .param("rate_limit", &ActuatorMonitor::rate_limit_in_, required, "rate limit (scalar or per element)")
                 .unit("deg/s")
                 .above(0.0)
                 .param("position_tolerance", &ActuatorMonitor::pos_tol_, 1e-6,
                        "distance from a limit counted as at the limit")
                 .unit("deg")
                 .atLeast(0.0)
                 .param("rate_tolerance", &ActuatorMonitor::rate_tol_, 1e-9, "relative tolerance on the rate limit")
                 .atLeast(0.0)
                 .input("position", "surface position")
                 .input("rate", "surface rate (zero while stopped at a position limit)")
                 .input("upper", "upper position limit")
                 .input("lower", "lower position limit")
                 .feedthrough(none)
                 .example(R"({"id": "monitor", "params": {"rate_limit": 90}})");
    const struct {
      const char* name;
      Eigen::VectorXd ActuatorMonitor::*value;
      const char* doc;
    } stats[] = {{"max_abs_position", &ActuatorMonitor::max_abs_pos_, "peak |position| (deg)"},
                 {"max_position", &ActuatorMonitor::max_pos_, "largest position (deg)"},
                 {"min_position", &ActuatorMonitor::min_pos_, "smallest position (deg)"},
                 {"max_abs_rate", &ActuatorMonitor::max_abs_rate_, "peak |rate| (deg/s)"},
                 {"time_at_position_limit", &ActuatorMonitor::time_pos_, "time at a position limit (s)"},
                 {"time_at_rate_limit", &ActuatorMonitor::time_rate_, "time moving at the rate limit (s)"}};
    for (const auto& s : stats)
      d.metric(s.name, s.doc, [v = s.value](const ActuatorMonitor& b) { return perElement(b.*v); })
          .when("the run took a major step", [](const ActuatorMonitor& b) { return b.started_; });
    return d;
  }

  void setup(const Params&) { fixed_ = rate_limit_in_.size() > 1 ? static_cast<int>(rate_limit_in_.size()) : -1; }

  void inferWidths(Widths& w) override {
    int n = fixed_;
    for (int i = 0; i < 4 && n < 0; ++i) n = w.in(i);
    if (n < 0) return;
    for (int i = 0; i < 4; ++i)
      requireIn(w, i, n, where(), inputs()[i].name,
                "one element per surface (rate_limit has " + std::to_string(rate_limit_in_.size()) + ")");
  }

  void initialize(const InitContext&) override {
    n_ = inputWidth(0);
    rate_limit_ = broadcast(rate_limit_in_, n_);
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

  // Left-rectangle accounting over the major steps: the state seen at t_k counts for [t_k, t_k+1).
  template <class L>
  void updateLaw(L& l) {
    l.call(SUPERBLOCK_KERNEL(sbaero::monitorClock), l.time(), l.field(t_prev_), l.field(started_), l.field(dt_));
    for (int i = 0; i < n_; ++i)
      l.call(SUPERBLOCK_KERNEL(sbaero::monitorElement), l.input(0, i), l.input(1, i), l.input(2, i), l.input(3, i),
             l.number(pos_tol_), l.number(rate_limit_(i)), l.number(rate_tol_), l.field(dt_), l.field(time_pos_(i)),
             l.field(time_rate_(i)), l.field(max_abs_pos_(i)), l.field(max_abs_rate_(i)), l.field(max_pos_(i)),
             l.field(min_pos_(i)), l.field(at_pos_(i)), l.field(at_rate_(i)));
  }
  bool writeCode(Method m, CodeWriter& w) override {
    if (m == Method::Update) updateLaw(w);
    return m != Method::Derivatives;  // output() does nothing
  }
  void output(const StepContext&) override {}
  void update(const StepContext& ctx) override {
    Interpreter l(*this, ctx);
    updateLaw(l);
  }

 private:
  Eigen::VectorXd rate_limit_in_, rate_limit_;
  double pos_tol_ = 0, rate_tol_ = 0;  // parameters: their defaults are the declaration's
  int fixed_ = -1, n_ = 0;
  Eigen::VectorXd max_abs_pos_, max_abs_rate_, max_pos_, min_pos_, time_pos_, time_rate_;
  Eigen::VectorXi at_pos_, at_rate_;
  double t_prev_ = 0.0, dt_ = 0.0;
  bool started_ = false;
};
SUPERBLOCK_BLOCK(ActuatorMonitor);

}  // namespace
}  // namespace superblock::aero
