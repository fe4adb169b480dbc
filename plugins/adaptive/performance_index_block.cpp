// PerformanceIndex: P-INDX of Figure 4-71, eq (4-10).
#include <memory>
#include <optional>

#include "adaptive/performance_index.hpp"
#include "adaptive_plugin.hpp"
#include "superblock/host/block_type.hpp"
#include "superblock/sdk/internal_state.hpp"
#include "superblock/host/registry.hpp"

namespace adaptive_blocks {
namespace {

using superblock::Block;
using superblock::ParamKind;
using superblock::Params;

// InternalState: the running integrals of (4-10) do not feed back; linearization holds them.
class PerformanceIndexBlock final : public Block, public superblock::InternalState {
 public:
  explicit PerformanceIndexBlock(const Params& p)
      : params_(p), start_(p.scalar("start")), fraction_(p.scalar("fraction")) {
    withParamErrors(p, [&] { adaptive::PerformanceIndex check(1, start_, fraction_); });
    addInput("y_model", -1, "model (reference) outputs");
    addInput("y_host", -1, "host aircraft outputs");
    addOutput("error", -1, "(1/t) int |y_model - y_host| dt");
    addOutput("limit", -1, "(1/t) int |fraction y_model| dt");
  }

  void inferWidths(superblock::Widths& w) override {
    int n = -1;
    for (int i = 0; i < 2; ++i) n = std::max(n, w.in(i));
    for (int j = 0; j < 2; ++j) n = std::max(n, w.out(j));
    if (n < 0) return;
    w.setIn(0, n);
    w.setIn(1, n);
    w.setOut(0, n);
    w.setOut(1, n);
  }

  void initialize(const superblock::InitContext&) override {
    pindx_.emplace(withParamErrors(params_, [&] { return adaptive::PerformanceIndex(inputWidth(0), start_, fraction_); }));
    out(0).setZero();
    out(1).setZero();
  }

  void output(const superblock::StepContext& ctx) override {
    if (ctx.tick != last_tick_) {
      last_tick_ = ctx.tick;
      pindx_->step(ctx.t, in(0), in(1));
    }
    out(0) = pindx_->error();
    out(1) = pindx_->limit();
  }

  nlohmann::json metrics() const override {
    if (!pindx_) return nullptr;
    nlohmann::json met = nlohmann::json::array();
    for (Eigen::Index i = 0; i < pindx_->error().size(); ++i) met.push_back(pindx_->met(static_cast<int>(i)));
    return {{"error", vectorJson(pindx_->error())}, {"limit", vectorJson(pindx_->limit())}, {"met", met}};
  }

 private:
  Params params_;
  double start_, fraction_;
  std::optional<adaptive::PerformanceIndex> pindx_;
  std::int64_t last_tick_ = -1;
};

}  // namespace

void registerPerformanceIndex(superblock::Registry& registry) {
  superblock::BlockTypeInfo info;
  info.type = "PerformanceIndex";
  info.category = "adaptive";
  info.doc =
      "P-INDX (Figure 4-71), the model-following criterion of eq (4-10): for each output i, "
      "error_i(t) = (1/t) int_start^t |y_model,i - y_host,i| dt and limit_i(t) = (1/t) "
      "int_start^t |fraction y_model,i| dt, integrated with the trapezoid rule over the block's "
      "sample hits; the criterion is met when error_i <= limit_i. Thesis values: start = 0.01 s, "
      "fraction = 0.1.";
  info.params = {
      {"start", ParamKind::Scalar, 0.01, "s", "lower limit of the integrals (4-10)", {}},
      {"fraction", ParamKind::Scalar, 0.1, "", "allowed error as a fraction of |y_model| (ten percent)", {}},
  };
  info.inputs = {{"y_model", -1, "model outputs (reference)"}, {"y_host", -1, "host outputs, same width"}};
  info.outputs = {{"error", -1, "running average absolute error"}, {"limit", -1, "running average allowed error"}};
  info.sample_time = superblock::SampleTimeRule::Discrete;
  info.feedthrough = "error and limit from both inputs";
  info.states = "discrete, internal: the two running integrals per output";
  info.metrics = {{"error", "final average absolute error per output"},
                  {"limit", "final average allowed error per output"},
                  {"met", "per output: error <= limit"}};
  info.example = {{"id", "pindx"}, {"type", "PerformanceIndex"}, {"sample_time", 0.01}};
  info.create = [](const Params& p) { return std::make_unique<PerformanceIndexBlock>(p); };
  registry.add(std::move(info));
}

}  // namespace adaptive_blocks
