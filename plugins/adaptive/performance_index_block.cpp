// PerformanceIndex: P-INDX of Figure 4-71, eq (4-10).
#include <cstdint>
#include <optional>

#include "adaptive/performance_index.hpp"
#include "block_params.hpp"
#include "superblock/sdk.hpp"

namespace adaptive_blocks {
namespace {

using namespace superblock;

// InternalState: the running integrals of (4-10) do not feed back; linearization holds them.
class PerformanceIndexBlock final : public Block, public InternalState {
 public:
  static auto declare() {
    using P = PerformanceIndexBlock;
    const auto ran = [](const P& b) { return b.pindx_.has_value(); };
    return Declaration<P>("PerformanceIndex", "adaptive",
                          "P-INDX (Figure 4-71), the model-following criterion of eq (4-10): for each output i, "
                          "error_i(t) = (1/t) int_start^t |y_model,i - y_host,i| dt and limit_i(t) = (1/t) "
                          "int_start^t |fraction y_model,i| dt, integrated with the trapezoid rule over the block's "
                          "sample hits; the criterion is met when error_i <= limit_i. Thesis values: start = 0.01 s, "
                          "fraction = 0.1. The two running integrals per output are internal memory, not engine "
                          "states.")
        .param("start", &P::start_, 0.01, "lower limit of the integrals (4-10)")
        .unit("s")
        .param("fraction", &P::fraction_, 0.1, "allowed error as a fraction of |y_model| (ten percent)")
        .input("y_model", "model (reference) outputs")
        .input("y_host", "host aircraft outputs")
        .sameWidthAs("y_model")
        .output("error", "(1/t) int |y_model - y_host| dt, the running average absolute error")
        .sameWidthAs("y_model")
        .output("limit", "(1/t) int |fraction y_model| dt, the running average allowed error")
        .sameWidthAs("y_model")
        .feedthrough(all)
        .metric("error", "final average absolute error per output", [](const P& b) { return vectorJson(b.pindx_->error()); })
        .when("the run initialized the block", ran)
        .metric("limit", "final average allowed error per output", [](const P& b) { return vectorJson(b.pindx_->limit()); })
        .when("the run initialized the block", ran)
        .metric("met", "per output: error <= limit",
                [](const P& b) {
                  nlohmann::json met = nlohmann::json::array();
                  for (Eigen::Index i = 0; i < b.pindx_->error().size(); ++i) met.push_back(b.pindx_->met(static_cast<int>(i)));
                  return met;
                })
        .when("the run initialized the block", ran)
        .sampleTime(SampleTimeRule::Discrete)
        .example(R"({"id": "pindx", "sample_time": 0.01})");
  }

  void setup(const Params& p) {
    withParamErrors(p, [&] { adaptive::PerformanceIndex check(1, start_, fraction_); });
    params_ = p;
  }

  // The declared rules give y_host, error and limit the width of y_model; y_model also takes that
  // of y_host.
  void inferWidths(Widths& w) override {
    Block::inferWidths(w);
    if (w.in(0) < 0 && w.in(1) >= 0) w.setIn(0, w.in(1));
  }

  void initialize(const InitContext&) override {
    pindx_.emplace(withParamErrors(params_, [&] { return adaptive::PerformanceIndex(inputWidth(0), start_, fraction_); }));
    out(0).setZero();
    out(1).setZero();
  }

  void output(const StepContext& ctx) override {
    if (ctx.tick != last_tick_) {
      last_tick_ = ctx.tick;
      pindx_->step(ctx.t, in(0), in(1));
    }
    out(0) = pindx_->error();
    out(1) = pindx_->limit();
  }

 private:
  double start_ = 0, fraction_ = 0;  // parameters: their defaults are the declaration's
  Params params_;
  std::optional<adaptive::PerformanceIndex> pindx_;
  std::int64_t last_tick_ = -1;
};
SUPERBLOCK_BLOCK(PerformanceIndexBlock);

}  // namespace
}  // namespace adaptive_blocks
