// The declaration-consistency check of a plugin's block types (superblock/testing.hpp).
#include <algorithm>
#include <set>

#include "superblock/testing.hpp"

namespace superblock::testing {

namespace {

// compile() flattens it: it has no instance, and its example names a sub-diagram file.
constexpr const char* kStructural = "SuperBlock";

// The instance's ports against the documented ones, in order: "u" is one port (absent only when
// it has a condition), "u1..un" the ports u1, u2, ..., and "<...>" (ports the instance names
// itself) every port up to the next documented name.
void checkPorts(const std::vector<PortDoc>& docs, const std::vector<PortSpec>& ports, const char* kind,
                const std::function<void(const std::string&)>& problem) {
  std::size_t k = 0;
  for (std::size_t d = 0; d < docs.size(); ++d) {
    const PortDoc& doc = docs[d];
    if (const std::size_t dots = doc.name.find("1.."); dots != std::string::npos) {
      const std::string prefix = doc.name.substr(0, dots);
      for (int n = 1; k < ports.size() && ports[k].name == prefix + std::to_string(n); ++n) ++k;
    } else if (doc.name.starts_with("<")) {
      while (k < ports.size() && (d + 1 == docs.size() || ports[k].name != docs[d + 1].name)) ++k;
    } else if (k < ports.size() && ports[k].name == doc.name) {
      if (doc.width >= 0 && ports[k].width != doc.width)
        problem(std::string(kind) + " '" + doc.name + "' has width " + std::to_string(ports[k].width) +
                ", documented " + std::to_string(doc.width));
      ++k;
    } else if (doc.when.empty()) {
      problem("the example's instance has no " + std::string(kind) + " '" + doc.name + "', which is documented");
    }
  }
  for (; k < ports.size(); ++k)
    problem("the example's instance has " + std::string(kind) + " '" + ports[k].name + "', which is not documented");
  for (const PortSpec& p : ports)
    if (p.doc.empty()) problem("the instance's " + std::string(kind) + " '" + p.name + "' has no doc");
}

void checkType(const Registry& registry, const BlockTypeInfo& info, const std::filesystem::path& example_file,
               const std::function<void(const std::string&)>& problem) {
  if (info.category.empty()) problem("no category");
  if (info.doc.empty()) problem("no doc");
  for (const ParamSpec& p : info.params)
    if (p.doc.empty()) problem("parameter '" + p.name + "' has no doc");
  for (const auto* ports : {&info.inputs, &info.outputs})
    for (const PortDoc& p : *ports)
      if (p.doc.empty()) problem((ports == &info.inputs ? "input '" : "output '") + p.name + "' has no doc");
  for (const MetricSpec& m : info.metrics)
    if (m.doc.empty()) problem("metric '" + m.name + "' has no doc");
  if (info.feedthrough.empty()) problem("no feedthrough stated");
  if (info.states.empty()) problem("no states stated");
  if (!info.example.is_object()) {
    problem("no example");
    return;
  }
  if (info.example.value("type", "") != info.type) problem("its example is of type " + info.example.value("type", "?"));
  if (info.type == kStructural) return;

  // The example as the only block of a diagram: it loads, and makes an instance.
  std::unique_ptr<Block> block;
  try {
    const DiagramNode d =
        loadDiagram(nlohmann::json{{"format", "superblock/1"}, {"blocks", {info.example}}}, example_file, registry);
    block = info.create(d.blocks.at(0).params);
  } catch (const std::exception& e) {
    problem(std::string("its example does not build: ") + e.what());
    return;
  }
  if (!block) {
    problem("its factory made no block from the example");
    return;
  }
  if (info.rules && block->typeRules() != info.rules.get()) problem("the instance is not made from the type's declaration");
  checkPorts(info.inputs, block->inputs(), "input", problem);
  checkPorts(info.outputs, block->outputs(), "output", problem);
}

}  // namespace

std::vector<std::string> checkConsistency(const Registry& registry, const std::string& plugin,
                                          const std::filesystem::path& example_file) {
  std::vector<std::string> problems;
  std::vector<std::string> types;
  for (const std::string& t : registry.types())
    if (registry.pluginOf(t) == plugin) types.push_back(t);
  if (types.empty()) problems.push_back("plugin '" + plugin + "': no block types registered");
  for (const std::string& t : types)
    checkType(registry, *registry.find(t), example_file,
              [&](const std::string& p) { problems.push_back("plugin '" + plugin + "', block type '" + t + "': " + p); });

  if (plugin == "builtin") return problems;  // registered in-process: no metadata
  const auto& plugins = registry.plugins();
  const auto it = std::find_if(plugins.begin(), plugins.end(), [&](const PluginInfo& p) { return p.name == plugin; });
  if (it == plugins.end()) {
    problems.push_back("plugin '" + plugin + "' is not loaded");
    return problems;
  }
  const std::set<std::string> listed(it->blocks.begin(), it->blocks.end()), registered(types.begin(), types.end());
  for (const std::string& t : listed)
    if (!registered.count(t)) problems.push_back("plugin '" + plugin + "': its metadata lists '" + t + "', which it does not register");
  for (const std::string& t : registered)
    if (!listed.count(t)) problems.push_back("plugin '" + plugin + "': registers '" + t + "', which its metadata does not list");
  if (listed.size() != it->blocks.size()) problems.push_back("plugin '" + plugin + "': its metadata lists a type twice");
  return problems;
}

}  // namespace superblock::testing
