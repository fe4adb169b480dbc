// A bad plugin is a clear, hard error naming the library, checked before it is instantiated where
// the metadata allows it (Qt Creator's PluginSpec discipline); never a crash.
#include <gtest/gtest.h>

#include "cli_helpers.hpp"

namespace {

sbtest::Outcome blocksWith(const std::string& fixture) {
  return sbtest::superblock("blocks --plugin-path " + std::string(FIXTURE_PLUGIN_ROOT) + "/" + fixture);
}

void expectPluginError(const sbtest::Outcome& r, const std::string& library, const std::string& what) {
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(library), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(what), std::string::npos) << r.output;
}

TEST(PluginLoading, WrongApiVersionIsRefusedBeforeLoading) {
  expectPluginError(blocksWith("wrong_api"), "libfixture_wrong_api.so", "built for plugin API 99");
}

TEST(PluginLoading, DuplicateBlockTypeNamesBothPlugins) {
  // --plugin-path is searched first, so the fixture registers Gain and the std plugin is refused.
  const auto r = blocksWith("duplicate");
  expectPluginError(r, "libsuperblock_std.so", "declares block type 'Gain'");
  EXPECT_NE(r.output.find("plugin 'std'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("plugin 'fixture_duplicate'"), std::string::npos) << r.output;
}

TEST(PluginLoading, ThrowingRegistrationIsReported) {
  expectPluginError(blocksWith("throws"), "libfixture_throws.so", "fixture failure in registerBlocks");
}

TEST(PluginLoading, CorruptLibraryIsReported) {
  expectPluginError(blocksWith("corrupt"), "libcorrupt.so", "not a loadable Qt plugin");
}

TEST(PluginLoading, TheEnvironmentPathIsSearchedToo) {
  const auto r = sbtest::shell("SUPERBLOCK_PLUGIN_PATH=" + std::string(FIXTURE_PLUGIN_ROOT) + "/wrong_api " +
                               SUPERBLOCK_CLI + " blocks");
  expectPluginError(r, "libfixture_wrong_api.so", "built for plugin API 99");
}

}  // namespace
