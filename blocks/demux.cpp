// Demux: splits u into consecutive pieces y1..yn.
#include <cstring>

#include "routing_widths.hpp"
#include "superblock/sdk.hpp"

namespace superblock::stdblocks {
namespace {

class Demux final : public Block, public NoUpdate {
 public:
  static auto declare() {
    return Declaration<Demux>("Demux", "routing",
                              "Splits its input u into consecutive pieces y1..yn with the given widths, which must "
                              "add up to the width of u. One entry may be -1: it takes the remaining elements.")
        .param("widths", &Demux::widths_in_, required, "width of each output, e.g. [2, 1]; one may be -1")
        .input("u", "input (width = sum of widths)")
        .outputs("y", "one output per entry of widths", [](const Demux& b) { return b.widths_.size(); })
        .feedthrough("y", "u")
        .example(R"({"id": "split", "params": {"widths": [2, 1]}})");
  }

  void setup(const Params& p) {
    widths_ = portWidths(widths_in_, p);
    int n_unknown = 0;
    for (int wk : widths_) n_unknown += wk < 0;
    if (n_unknown > 1) p.fail("widths", "at most one entry of widths can be -1 (inferred)");
  }

  void inferWidths(Widths& w) override {
    long total = 0;  // widths are <= limits::kMaxWidth each, the sum is checked before it is an int
    int unknown = -1;
    const bool settled = rounds_.settled();
    for (int k = 0; k < w.numOutputs(); ++k) {
      if (widths_[k] > 0) {
        requireOut(w, k, widths_[k], where(), "y" + std::to_string(k + 1),
                   "widths[" + std::to_string(k) + "] is " + std::to_string(widths_[k]));
        total += widths_[k];
      } else if (w.out(k) >= 0) {
        total += w.out(k);
      } else {
        unknown = k;
      }
    }
    if (total > limits::kMaxWidth)
      widthError(where(), "the widths of y1..yn add up to " + std::to_string(total) + ", above the limit of " +
                              std::to_string(limits::kMaxWidth) + " elements of one signal");
    if (unknown < 0) {
      requireIn(w, 0, static_cast<int>(total), where(), "u", "the widths of y1..yn add up to " + std::to_string(total), settled);
    } else if (w.in(0) >= 0) {
      if (w.in(0) <= total)
        widthError(where(), "input 'u' has width " + std::to_string(w.in(0)) + " but the given widths already take " +
                                std::to_string(total) + " elements, leaving none for 'y" + std::to_string(unknown + 1) + "'");
      w.setOut(unknown, w.in(0) - static_cast<int>(total));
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
  Eigen::VectorXd widths_in_;
  std::vector<int> widths_;
  InferRounds rounds_;
};
SUPERBLOCK_BLOCK(Demux);

}  // namespace
}  // namespace superblock::stdblocks
