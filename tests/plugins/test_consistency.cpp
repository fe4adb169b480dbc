// The declaration-consistency check of the test kit over every plugin of the build and the core's
// own types: documented, examples that build with the declared ports, metadata that lists exactly
// what is registered. (The example plugin's own test runs it on the example: test_out_of_tree_plugin.)
#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "superblock/testing.hpp"

namespace {

namespace sbt = superblock::testing;

// The plugins this build made (CMake's list of the plugin targets that exist), sorted.
std::vector<std::string> builtPlugins() {
  std::vector<std::string> out;
  std::stringstream list(SUPERBLOCK_BUILT_PLUGINS);
  for (std::string name; std::getline(list, name, ',');) out.push_back(name);
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Consistency, EveryPluginOfTheBuildIsLoaded) {
  std::vector<std::string> loaded;
  for (const auto& p : sbt::registry().plugins()) loaded.push_back(p.name);
  std::sort(loaded.begin(), loaded.end());
  EXPECT_EQ(loaded, builtPlugins());
}

TEST(Consistency, EveryPluginAndTheCoreAreConsistent) {
  // The examples are taken to be written in diagrams/thesis/, where the data files they name are.
  const auto examples = std::filesystem::path(SUPERBLOCK_SOURCE_DIR) / "diagrams/thesis/example.json";
  std::vector<std::string> plugins = builtPlugins();
  plugins.push_back("builtin");
  // The FMU block's example names the test FMU "Lag.fmu": it is taken to be written next to it.
  const auto fmu_examples = std::filesystem::path(SUPERBLOCK_TEST_FMU_DIR) / "fmi3/example.json";
  for (const auto& plugin : plugins)
    EXPECT_EQ(sbt::checkConsistency(sbt::registry(), plugin, plugin == "fmi" ? fmu_examples : examples),
              std::vector<std::string>{})
        << plugin;
}

// The check finds what it is about: a type without docs, a plugin not loaded.
class Undocumented final : public superblock::Block {
 public:
  static auto declare() {
    return superblock::Declaration<Undocumented>("Undocumented", "", "").param("k", &Undocumented::k_, 1.0, "").input("u", "").output("y", "y");
  }
  void output(const superblock::StepContext&) override {}

 private:
  double k_ = 1.0;
};

TEST(Consistency, FindsWhatIsMissing) {
  superblock::Registry r;
  r.add<Undocumented>();
  const std::string at = "plugin 'builtin', block type 'Undocumented': ";
  EXPECT_EQ(sbt::checkConsistency(r, "builtin"),
            (std::vector<std::string>{at + "no category", at + "no doc", at + "parameter 'k' has no doc",
                                      at + "input 'u' has no doc", at + "no example"}));
  EXPECT_EQ(sbt::checkConsistency(r, "std"),
            (std::vector<std::string>{"plugin 'std': no block types registered", "plugin 'std' is not loaded"}));
}

}  // namespace
