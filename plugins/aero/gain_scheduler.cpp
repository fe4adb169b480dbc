// GainScheduler (Figures 4-3, 4-4): a vector of parameters (a matrix flattened row-major) that
// follows a schedule of flight conditions in time -- steps (the thesis switches Mach 0.9 to
// Mach 0.3 at t = 6 s) and linear ramps between conditions (slow parameter change).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "flight_data.hpp"
#include "kernels/schedule.hpp"
#include "superblock/sdk.hpp"

namespace superblock::aero {
namespace {

struct Segment {
  double t_start, t_end;
  Eigen::Index from, to;
};

class GainScheduler final : public Block, public StepHints, public GeneratesCode {
 public:
  static auto declare() {
    return Declaration<GainScheduler>(
               "GainScheduler", "aero",
               "Gain scheduler (thesis Figures 4-3, 4-4): outputs the parameters of the current flight "
               "condition, flattened row-major. The conditions are the rows of `values`, or come from a "
               "flight data file (`file`, e.g. diagrams/thesis/data/afti_f16.json) as `quantity`: A (4x4 "
               "airframe matrix of eq 4-1 from the primed derivatives), B (4x2), H (2x2 step-response "
               "matrix H(T) = C Psi of eq 2-45 for sample period T), pos_upper / pos_lower / rate_limit "
               "(Table 4-1, elevator and flaperon, deg and deg/s relative to trim), trim_surfaces. The "
               "schedule rows [t_start, t_end, from, to] move from condition `from` to `to`: a step when "
               "t_end = t_start (the new condition holds from t_start on), a linear ramp of the parameters "
               "otherwise. A row takes effect at the first major step at or after t_start, for the whole "
               "step that follows (none of the step before). Before the first row the condition is "
               "`initial`; each row must start from the condition the previous one ended in. A schedule "
               "past the end of the run means no change.")
        .param("file", &GainScheduler::file_, "none", "flight data file (JSON); exclusive with values")
        .file()
        .param("quantity", &GainScheduler::quantity_, "",
               "with file: A, B, H, pos_upper, pos_lower, rate_limit or trim_surfaces")
        .param("T", &GainScheduler::T_, 0.01, "sample period for quantity H")
        .unit("s")
        .param("values", &GainScheduler::values_, 0.0, "one row of parameters per condition; exclusive with file")
        .param("schedule", &GainScheduler::schedule_, 0.0,
               "optional rows [t_start, t_end, from, to]; condition indices count from 0")
        .unit("s, s, -, -")
        .param("initial", &GainScheduler::initial_, 0, "condition index before the first schedule row")
        .output("y", "the scheduled parameters, row-major")
        .width("columns of values, or 16/8/4/2 by quantity",
               [](const GainScheduler& b) { return b.values_.cols(); })
        .output("condition", "the condition index, fractional during a ramp")
        .width(1)
        .feedthrough(none)
        .sampleTime(SampleTimeRule::Source)
        .example(R"({"id": "sched_A", "params": {"file": "data/afti_f16.json", "quantity": "A", "schedule": [[6, 6, 0, 1]]}})");
  }

  void setup(const Params& p) {
    const bool has_file = p.given("file"), has_values = p.given("values");
    if (has_file == has_values)
      p.failBlock(has_file ? "give either file (with quantity) or values, not both"
                           : p.blockType() + " needs file (a flight data file) with quantity, or values "
                                             "(one row of parameters per condition)");
    if (has_file) {
      const auto& names = flightQuantities();
      if (std::find(names.begin(), names.end(), quantity_) == names.end()) {
        std::string list;
        for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
        p.fail("quantity", "quantity is '" + quantity_ + "'; expected one of " + list);
      }
      if (quantity_ == "H" && !(T_ > 0.0)) p.fail("T", "T must be > 0 for quantity H, got " + num(T_));
      const FlightData data = readFlightData(file_, where().block_path);
      values_ = quantityTable(data, quantity_, T_);  // one row per condition, as if given
    } else {
      if (p.given("quantity")) p.fail("quantity", "quantity applies to file, not to values");
      if (values_.size() == 0) p.fail("values", "values is empty; give one row per condition");
      if (!values_.allFinite()) p.fail("values", "values must be finite");
    }
    const Eigen::Index n_cond = values_.rows();
    if (initial_ < 0 || initial_ >= n_cond)
      p.fail("initial", "initial condition " + std::to_string(initial_) + " is out of range 0.." +
                            std::to_string(n_cond - 1));
    if (p.given("schedule")) readSchedule(p, n_cond);
  }

  void initialize(const InitContext& ctx) override {
    cursor_ = 0;
    written_ = -1;
    h_ = ctx.base_step;
    next_tick_ = std::numeric_limits<long>::min();
    last_tick_ = std::numeric_limits<long>::min();
  }

  // The call only at the ticks at which the output may change (next_tick_, kept by output()):
  // between them output() would find its written values current and return.
  bool writeCode(Method m, CodeWriter& w) override {
    if (m != Method::Output || !w.major()) return false;
    w.callSelfWhen(SUPERBLOCK_KERNEL(sbaero::scheduleDue), w.tick(), w.field(next_tick_), w.field(last_tick_));
    return true;
  }

  bool needsUpdate() const override { return false; }
  // The cursor finds the segment of any tick (it moves both ways): a function of the time.
  bool outputOnDemand() const override { return true; }
  // Steps take effect at major steps (below), so without ramps the output is the major step's
  // at every solver stage and the engine need not call it there.
  bool outputHeldBetweenMajorSteps() const override {
    return std::none_of(segments_.begin(), segments_.end(), [](const Segment& g) { return g.t_end > g.t_start; });
  }

  void output(const StepContext& ctx) override {
    if (ctx.major && !sbaero::scheduleDue(ctx.tick, next_tick_, last_tick_)) return;  // as the plan's guard
    // A segment starts at the first major step at or after t_start: solver stages belong to the
    // step that begins at tick * h, so a step change acts like a zero-order hold -- the whole
    // step after the change has the new parameters, none of the step before. Ramps then follow
    // the stage time. The cursor counts the started segments (time moves mostly forward).
    const double t_ref = static_cast<double>(ctx.tick) * h_ + 1e-6 * h_;
    const double t = ctx.t;
    const Eigen::Index n = static_cast<Eigen::Index>(segments_.size());
    while (cursor_ < n && segments_[cursor_].t_start <= t_ref) ++cursor_;
    while (cursor_ > 0 && segments_[cursor_ - 1].t_start > t_ref) --cursor_;
    Eigen::Index from = initial_, to = initial_;
    double lambda = 0.0;
    if (cursor_ > 0) {
      const Segment& g = segments_[cursor_ - 1];
      from = g.from;
      to = g.to;
      lambda = (g.t_end <= g.t_start || t >= g.t_end) ? 1.0
                                                        : std::clamp((t - g.t_start) / (g.t_end - g.t_start), 0.0, 1.0);
    }
    // The same segment at the same end of its blend writes the same values again: skip that (the
    // buffer is only ours). During a ramp lambda moves, so nothing is skipped.
    const Eigen::Index key = lambda == 1.0 ? 2 * cursor_ + 1 : lambda == 0.0 ? 2 * cursor_ : -1;
    noteNextChange(ctx.tick, t);
    if (key >= 0 && key == written_) return;
    written_ = key;
    double* y = outData(0);
    for (Eigen::Index j = 0; j < values_.cols(); ++j) y[j] = values_(from, j) + lambda * (values_(to, j) - values_(from, j));
    outData(1)[0] = static_cast<double>(from) + lambda * static_cast<double>(to - from);
  }

 private:
  // The schedule's rows as segments, each checked against the conditions and the row before it.
  void readSchedule(const Params& p, Eigen::Index n_cond) {
    const Eigen::MatrixXd& s = schedule_;
    if (s.cols() != 4)
      p.fail("schedule", "schedule is " + std::to_string(s.rows()) + "x" + std::to_string(s.cols()) +
                             "; expected rows [t_start, t_end, from, to]");
    Eigen::Index current = initial_;
    double last_end = -1e300;
    for (Eigen::Index r = 0; r < s.rows(); ++r) {
      const std::string row = "row " + std::to_string(r) + ": ";
      Segment g{s(r, 0), s(r, 1), 0, 0};
      if (!std::isfinite(g.t_start) || !std::isfinite(g.t_end) || g.t_end < g.t_start)
        p.fail("schedule", row + "need finite t_start <= t_end, got [" + num(g.t_start) + ", " + num(g.t_end) + "]");
      if (g.t_start < last_end)
        p.fail("schedule", row + "starts at " + num(g.t_start) + " s, before the previous row ends at " +
                               num(last_end) + " s");
      for (int k : {2, 3}) {
        const double c = s(r, k);
        if (c != std::floor(c) || c < 0 || c >= static_cast<double>(n_cond))
          p.fail("schedule", row + (k == 2 ? "from" : "to") + " = " + num(c) + " is not a condition index 0.." +
                                 std::to_string(n_cond - 1));
      }
      g.from = static_cast<Eigen::Index>(s(r, 2));
      g.to = static_cast<Eigen::Index>(s(r, 3));
      if (g.from != current)
        p.fail("schedule", row + "starts from condition " + std::to_string(g.from) +
                               " but the condition before it is " + std::to_string(current));
      current = g.to;
      last_end = g.t_end;
      segments_.push_back(g);
    }
  }

  // The first tick at which output() may write again: the next one during a ramp, else the first
  // tick whose t_ref can reach the next segment's start (one early, to stay on the safe side).
  void noteNextChange(std::int64_t tick, double t) {
    last_tick_ = tick;
    const bool ramping = cursor_ > 0 && segments_[cursor_ - 1].t_end > segments_[cursor_ - 1].t_start &&
                         !(t >= segments_[cursor_ - 1].t_end);
    if (ramping || !(h_ > 0.0)) {
      next_tick_ = tick + 1;
      return;
    }
    if (cursor_ >= static_cast<Eigen::Index>(segments_.size())) {
      next_tick_ = std::numeric_limits<long>::max();
      return;
    }
    const double first = std::floor((segments_[cursor_].t_start - 1e-6 * h_) / h_) - 1.0;
    next_tick_ = std::max<long>(tick + 1, first < 9e18 ? static_cast<long>(first) : std::numeric_limits<long>::max());
  }

  std::string file_, quantity_;
  double T_ = 0;  // a parameter: its default is the declaration's
  Eigen::MatrixXd values_;  // one row per condition (from the file's quantity when file is given)
  Eigen::MatrixXd schedule_;
  long initial_ = 0;
  std::vector<Segment> segments_;
  Eigen::Index cursor_ = 0;  // number of segments started
  long next_tick_ = 0;       // no change of the output before this major step (writeCode)
  long last_tick_ = 0;       // the tick of the last call
  Eigen::Index written_ = -1;  // 2 * cursor + (lambda == 1) of the values written; -1: none, a ramp
  double h_ = 0.0;             // base step (s)
};
SUPERBLOCK_BLOCK(GainScheduler);

}  // namespace
}  // namespace superblock::aero
