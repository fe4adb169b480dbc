// Demux: splits u into consecutive pieces y1..yn.
#include <cstring>

#include "routing_widths.hpp"
#include "std_blocks.hpp"

namespace superblock::stdblocks {
namespace {

class Demux final : public Block, public NoUpdate {
 public:
  explicit Demux(const Params& p) : widths_(readWidths(p)), where_(p.blockLocation()) {
    int n_unknown = 0;
    for (int wk : widths_) n_unknown += wk < 0;
    if (n_unknown > 1) p.fail("widths", "at most one entry of widths can be -1 (inferred)");
    addInput("u");
    for (std::size_t k = 0; k < widths_.size(); ++k) addOutput("y" + std::to_string(k + 1));
  }

  void inferWidths(Widths& w) override {
    int total = 0, unknown = -1;
    const bool settled = rounds_.settled();
    for (int k = 0; k < w.numOutputs(); ++k) {
      if (widths_[k] > 0) {
        requireOut(w, k, widths_[k], where_, "y" + std::to_string(k + 1),
                   "widths[" + std::to_string(k) + "] is " + std::to_string(widths_[k]));
        total += widths_[k];
      } else if (w.out(k) >= 0) {
        total += w.out(k);
      } else {
        unknown = k;
      }
    }
    if (unknown < 0) {
      requireIn(w, 0, total, where_, "u", "the widths of y1..yn add up to " + std::to_string(total), settled);
    } else if (w.in(0) >= 0) {
      if (w.in(0) <= total)
        widthError(where_, "input 'u' has width " + std::to_string(w.in(0)) + " but the given widths already take " +
                               std::to_string(total) + " elements, leaving none for 'y" + std::to_string(unknown + 1) + "'");
      w.setOut(unknown, w.in(0) - total);
    }
  }

  // y_k is u[w_1 + .. + w_(k-1), + w_k): the engine makes every output a view of u and never
  // calls output() (StepHints); output() remains the reference for a plan without views.
  bool outputIsSlice(int output, int& input, int& offset) const override {
    input = 0;
    offset = 0;
    for (int k = 0; k < output; ++k) offset += outputWidth(k);
    return true;
  }

  void output(const StepContext&) override {
    const double* u = inData(0);
    for (int k = 0; k < static_cast<int>(widths_.size()); ++k) {
      const int n = outputWidth(k);
      std::memcpy(outData(k), u, sizeof(double) * n);
      u += n;
    }
  }

 private:
  std::vector<int> widths_;
  Location where_;
  InferRounds rounds_;
};

}  // namespace

void registerDemux(Registry& registry) {
  BlockTypeInfo info;
  info.type = "Demux";
  info.category = "routing";
  info.doc = "Splits its input u into consecutive pieces y1..yn with the given widths, which must "
             "add up to the width of u. One entry may be -1: it takes the remaining elements.";
  info.params = {param("widths", ParamKind::Vector, nullptr, "", "width of each output, e.g. [2, 1]; one may be -1")};
  info.inputs = {{"u", -1, "input (width = sum of widths)"}};
  info.outputs = {{"y1..yn", -1, "one output per entry of widths"}};
  info.sample_time = SampleTimeRule::Inherited;
  info.feedthrough = "every output from u";
  info.states = "none";
  info.example = {{"id", "split"}, {"type", "Demux"}, {"params", {{"widths", nlohmann::json::array({2, 1})}}}};
  info.create = [](const Params& p) { return std::make_unique<Demux>(p); };
  registry.add(std::move(info));
}

}  // namespace superblock::stdblocks
