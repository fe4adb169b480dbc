// The block type metadata of the std plugin: complete documentation, and an example that loads
// and constructs, with the ports the documentation lists.
#include <algorithm>

#include "blocks_support.hpp"

namespace blocks_test {
namespace {

std::vector<std::string> stdTypes() {
  std::vector<std::string> out;
  for (const auto& t : registry().types())
    if (registry().pluginOf(t) == "std") out.push_back(t);
  return out;
}

TEST(Metadata, TheDeclaredBlockListIsWhatIsRegistered) {
  const auto& plugins = registry().plugins();
  auto it = std::find_if(plugins.begin(), plugins.end(), [](const auto& p) { return p.name == "std"; });
  ASSERT_NE(it, plugins.end());
  auto declared = it->blocks;
  std::sort(declared.begin(), declared.end());
  EXPECT_EQ(declared, stdTypes());
  EXPECT_EQ(declared.size(), 20u);
}

TEST(Metadata, EveryTypeIsDocumentedAndItsExampleBuilds) {
  for (const auto& type : stdTypes()) {
    SCOPED_TRACE(type);
    const superblock::BlockTypeInfo& info = *registry().find(type);
    EXPECT_FALSE(info.category.empty());
    EXPECT_GT(info.doc.size(), 40u);
    EXPECT_FALSE(info.feedthrough.empty());
    EXPECT_FALSE(info.states.empty());
    for (const auto& p : info.params) EXPECT_FALSE(p.doc.empty()) << p.name;
    for (const auto& m : info.metrics) EXPECT_FALSE(m.doc.empty()) << m.name;
    ASSERT_TRUE(info.example.is_object());
    EXPECT_EQ(info.example.value("type", ""), type);
    // The example as the only block of a diagram: it loads, and its factory accepts it.
    const json doc = {{"format", "superblock/1"}, {"blocks", json::array({info.example})}};
    superblock::DiagramNode d;
    try {
      d = superblock::loadDiagram(doc, "example.json", registry());
    } catch (const superblock::Error& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    std::unique_ptr<superblock::Block> block = info.create(d.blocks.at(0).params);
    ASSERT_NE(block, nullptr);
    // Fixed ports are named as documented; variadic ones ("u1..un") are numbered from 1.
    const auto names = [](const std::vector<superblock::PortSpec>& ports) {
      std::vector<std::string> out;
      for (const auto& p : ports) out.push_back(p.name);
      return out;
    };
    const auto expected = [](const std::vector<superblock::PortSpec>& doc_ports, std::size_t n) {
      std::vector<std::string> out;
      for (const auto& p : doc_ports) {
        const auto dots = p.name.find("..");
        if (dots == std::string::npos) {
          out.push_back(p.name);
          continue;
        }
        for (std::size_t k = 1; out.size() < n; ++k) out.push_back(p.name.substr(0, dots - 1) + std::to_string(k));
      }
      return out;
    };
    EXPECT_EQ(names(block->inputs()), expected(info.inputs, block->inputs().size()));
    EXPECT_EQ(names(block->outputs()), expected(info.outputs, block->outputs().size()));
  }
}

}  // namespace
}  // namespace blocks_test
