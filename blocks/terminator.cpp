// Terminator: consumes a signal that nothing else uses.
#include "superblock/sdk.hpp"

namespace superblock::stdblocks {
namespace {

class Terminator final : public Block, public NoUpdate {
 public:
  static auto declare() {
    return Declaration<Terminator>("Terminator", "routing",
                                   "Ends a signal that is not used elsewhere, so that an unconnected output is "
                                   "explicit. Accepts any width.")
        .input("u", "any signal")
        .feedthrough(none)
        .example(R"({"id": "unused"})");
  }
  void output(const StepContext&) override {}
};
SUPERBLOCK_BLOCK(Terminator);

}  // namespace
}  // namespace superblock::stdblocks
