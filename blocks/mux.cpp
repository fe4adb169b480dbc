// Mux: y = [u1; u2; ...; un], concatenated.
#include <cstring>

#include "routing_widths.hpp"
#include "superblock/sdk.hpp"

namespace superblock::stdblocks {
namespace {

class Mux final : public Block, public NoUpdate {
 public:
  static auto declare() {
    return Declaration<Mux>("Mux", "routing",
                            "Concatenates its inputs u1..un into one vector y, in order. widths gives one width "
                            "per input (the number of inputs is its length); -1 takes the width of the connected "
                            "signal.")
        .param("widths", &Mux::widths_in_, required, "width of each input, e.g. [1, 2]; -1 = inferred")
        .inputs("u", "one input per entry of widths", [](const Mux& b) { return b.widths_.size(); })
        .output("y", "[u1; ...; un] (width = sum of widths)")
        .feedthrough("y", "u")
        .example(R"({"id": "pack", "params": {"widths": [1, 2]}})");
  }

  void setup(const Params& p) { widths_ = portWidths(widths_in_, p); }

  void inferWidths(Widths& w) override {
    long total = 0;  // widths are <= limits::kMaxWidth each, the sum is checked before it is an int
    int unknown = -1, n_unknown = 0;
    const bool settled = rounds_.settled();
    for (int k = 0; k < w.numInputs(); ++k) {
      if (widths_[k] > 0)
        requireIn(w, k, widths_[k], where(), "u" + std::to_string(k + 1),
                  "widths[" + std::to_string(k) + "] is " + std::to_string(widths_[k]), settled);
      if (w.in(k) >= 0) {
        total += w.in(k);
      } else {
        unknown = k;
        ++n_unknown;
      }
    }
    const std::string why = "y is the concatenation of the inputs";
    if (total > limits::kMaxWidth)
      widthError(where(), "output 'y' would have " + std::to_string(total) + " elements, above the limit of " +
                              std::to_string(limits::kMaxWidth) + " elements of one signal");
    if (n_unknown == 0) requireOut(w, 0, static_cast<int>(total), where(), "y", why);
    else if (n_unknown == 1 && w.out(0) >= 0) {
      if (w.out(0) <= total)
        widthError(where(), "output 'y' has width " + std::to_string(w.out(0)) + " but the known inputs already have " +
                                std::to_string(total) + " elements, leaving none for 'u" + std::to_string(unknown + 1) + "'");
      w.setIn(unknown, w.out(0) - static_cast<int>(total));
    }
  }

  // u_k is y[w_1 + .. + w_(k-1), + w_k): the engine lets the producers write into y directly when
  // it can (StepHints) and then never calls output().
  bool inputIsSlice(int input, int& output, int& offset) const override {
    output = 0;
    offset = 0;
    for (int k = 0; k < input; ++k) offset += inputWidth(k);
    return true;
  }

  void output(const StepContext&) override {
    double* y = outData(0);
    for (int k = 0; k < static_cast<int>(widths_.size()); ++k) {
      const int n = inputWidth(k);
      std::memcpy(y, inData(k), sizeof(double) * n);
      y += n;
    }
  }

 private:
  Eigen::VectorXd widths_in_;
  std::vector<int> widths_;
  InferRounds rounds_;
};
SUPERBLOCK_BLOCK(Mux);

}  // namespace
}  // namespace superblock::stdblocks
