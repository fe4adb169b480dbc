// `superblock blocks --markdown`: docs/blocks.md is generated from the block metadata.
#include <gtest/gtest.h>

#include "shipped_diagrams.hpp"
#include "cli_helpers.hpp"

using namespace authoring_test;

TEST(BlocksMarkdown, CommittedReferenceIsCurrent) {
  const auto out = sbtest::superblock("blocks --markdown");
  ASSERT_EQ(out.exit_code, 0) << out.output;
  EXPECT_TRUE(out.output == readText(source("docs/blocks.md")))
      << "docs/blocks.md is stale: run superblock blocks --markdown --out docs/blocks.md";
}

TEST(BlocksMarkdown, EveryTypeWithItsParametersPortsAndExample) {
  const std::string md = readText(source("docs/blocks.md"));
  for (const auto& type : registry().types()) {
    const auto at = md.find("\n### " + type + "\n");
    ASSERT_NE(at, std::string::npos) << type;
    const auto next = md.find("\n### ", at + 1);
    const std::string section = md.substr(at, next == std::string::npos ? std::string::npos : next - at);
    const superblock::BlockTypeInfo& info = *registry().find(type);
    for (const auto& p : info.params) {
      const std::string row = "| `" + p.name + "` | " + superblock::toString(p.kind) + " | ";
      EXPECT_NE(section.find(row), std::string::npos) << type << "." << p.name;
    }
    for (const auto& p : info.inputs) EXPECT_NE(section.find("| `" + p.name + "` |"), std::string::npos) << type;
    for (const auto& m : info.metrics) EXPECT_NE(section.find("`" + m.name + "`"), std::string::npos) << type;
    EXPECT_NE(section.find("- **Sample time:** "), std::string::npos) << type;
    if (!info.example.is_null())
      EXPECT_NE(section.find("\"type\": \"" + type + "\""), std::string::npos) << type;
  }
}
