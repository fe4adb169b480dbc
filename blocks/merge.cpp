// Merge: y = the input written last, for the Outports of enabled and triggered superblocks.
#include <cstdint>
#include <cstring>

#include "superblock/host/limits.hpp"
#include "superblock/sdk.hpp"

namespace superblock::stdblocks {
namespace {

class Merge final : public Block, public NoUpdate, public ReadsWriteStamps {
 public:
  static auto declare() {
    return Declaration<Merge>("Merge", "routing",
                              "Passes the input written most recently: each input comes straight from an Outport "
                              "of an enabled or triggered superblock (a located error otherwise; an Outport with "
                              "when_disabled \"reset\" is refused too), and y is the value of the one whose "
                              "superblock ran last, also when that value did not change. Before any of them has "
                              "run y = initial. Two written at one major step: the one run later in the block "
                              "order. u1..un and y have one width. Not inlined in accelerator mode (called).")
        .param("inputs", &Merge::count_, 2, "number of inputs u1..un").atLeast(1)
        .param("initial", &Merge::initial_, 0.0, "y before any input is written: a scalar, or one value per element")
        .inputs("u", "Outports of conditional superblocks", [](const Merge& b) { return b.count_; })
        .output("y", "the input written last")
        .feedthrough("y", "u")
        .example(R"({"id": "merged", "params": {"inputs": 2, "initial": 0}})");
  }

  void setup(const Params& p) {
    if (initial_.size() == 0) p.fail("initial", "initial is empty; give a scalar or one value per element");
    if (count_ > limits::kMaxPorts)
      p.fail("inputs", "inputs is " + std::to_string(count_) + ", above the limit of " +
                           std::to_string(limits::kMaxPorts) + " ports of one block");
    stamp_.assign(static_cast<std::size_t>(count_), nullptr);
  }

  void inferWidths(Widths& w) override {
    int n = initial_.size() > 1 ? static_cast<int>(initial_.size()) : w.out(0);
    for (int k = 0; k < count_ && n < 0; ++k) n = w.in(k);
    if (n < 0) return;
    const std::string why = initial_.size() > 1 ? "initial has " + std::to_string(initial_.size()) + " elements"
                                                : std::string("u1..un and y have one width");
    for (int k = 0; k < count_; ++k) requireIn(w, k, n, where(), "u" + std::to_string(k + 1), why);
    requireOut(w, 0, n, where(), "y", why);
  }

  void bindWriteStamp(int input, const std::uint64_t* stamp) override { stamp_[static_cast<std::size_t>(input)] = stamp; }

  void initialize(const InitContext&) override {
    n_ = outputWidth(0);
    out(0) = broadcast(initial_, n_);
  }

  void output(const StepContext&) override {
    int latest = -1;
    std::uint64_t best = 0;
    for (int k = 0; k < count_; ++k) {
      const std::uint64_t s = *stamp_[static_cast<std::size_t>(k)];
      if (s > best) best = s, latest = k;
    }
    // Before any write y keeps `initial`; afterwards the held value of the latest writer.
    if (latest >= 0) std::memcpy(outData(0), inData(latest), sizeof(double) * static_cast<std::size_t>(n_));
  }

 private:
  int count_ = 2;
  Eigen::VectorXd initial_;
  std::vector<const std::uint64_t*> stamp_;
  int n_ = 0;
};
SUPERBLOCK_BLOCK(Merge);

}  // namespace
}  // namespace superblock::stdblocks
