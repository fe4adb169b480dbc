// Mux: y = [u1; u2; ...; un], concatenated.
#include <cstring>

#include "routing_widths.hpp"
#include "std_blocks.hpp"

namespace superblock::stdblocks {
namespace {

class Mux final : public Block, public NoUpdate {
 public:
  explicit Mux(const Params& p) : widths_(readWidths(p)), where_(p.blockLocation()) {
    for (std::size_t k = 0; k < widths_.size(); ++k) addInput("u" + std::to_string(k + 1));
    addOutput("y");
  }

  void inferWidths(Widths& w) override {
    int total = 0, unknown = -1, n_unknown = 0;
    const bool settled = rounds_.settled();
    for (int k = 0; k < w.numInputs(); ++k) {
      if (widths_[k] > 0)
        requireIn(w, k, widths_[k], where_, "u" + std::to_string(k + 1),
                  "widths[" + std::to_string(k) + "] is " + std::to_string(widths_[k]), settled);
      if (w.in(k) >= 0) {
        total += w.in(k);
      } else {
        unknown = k;
        ++n_unknown;
      }
    }
    const std::string why = "y is the concatenation of the inputs";
    if (n_unknown == 0) requireOut(w, 0, total, where_, "y", why);
    else if (n_unknown == 1 && w.out(0) >= 0) {
      if (w.out(0) <= total)
        widthError(where_, "output 'y' has width " + std::to_string(w.out(0)) + " but the known inputs already have " +
                               std::to_string(total) + " elements, leaving none for 'u" + std::to_string(unknown + 1) + "'");
      w.setIn(unknown, w.out(0) - total);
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
  std::vector<int> widths_;
  Location where_;
  InferRounds rounds_;
};

}  // namespace

void registerMux(Registry& registry) {
  BlockTypeInfo info;
  info.type = "Mux";
  info.category = "routing";
  info.doc = "Concatenates its inputs u1..un into one vector y, in order. widths gives one width "
             "per input (the number of inputs is its length); -1 takes the width of the connected "
             "signal.";
  info.params = {param("widths", ParamKind::Vector, nullptr, "", "width of each input, e.g. [1, 2]; -1 = inferred")};
  info.inputs = {{"u1..un", -1, "one input per entry of widths"}};
  info.outputs = {{"y", -1, "[u1; ...; un] (width = sum of widths)"}};
  info.sample_time = SampleTimeRule::Inherited;
  info.feedthrough = "y from every input";
  info.states = "none";
  info.example = {{"id", "pack"}, {"type", "Mux"}, {"params", {{"widths", nlohmann::json::array({1, 2})}}}};
  info.create = [](const Params& p) { return std::make_unique<Mux>(p); };
  registry.add(std::move(info));
}

}  // namespace superblock::stdblocks
