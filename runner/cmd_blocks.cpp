#include <iomanip>
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "superblock/block_type.hpp"

namespace superblock::cli {

namespace {
std::string portNames(const std::vector<PortSpec>& ports) {
  if (ports.empty()) return "-";
  std::string s;
  for (const auto& p : ports) s += (s.empty() ? "" : ",") + p.name;
  return s;
}
}  // namespace

int blocksCommand(const QStringList& args) {
  QCommandLineParser parser;
  parser.setApplicationDescription("List the block types of every loaded plugin.");
  addPluginOptions(parser);
  parser.addOption({"json", "Print the full metadata of every block type as JSON."});
  int code = kExitOk;
  if (!parse(parser, args, code)) return code;

  return guarded([&]() -> int {
    Registry registry;
    loadAllPlugins(registry, parser);
    if (parser.isSet("json")) {
      nlohmann::json out = {{"plugins", nlohmann::json::array()}, {"blocks", nlohmann::json::array()}};
      for (const auto& p : registry.plugins())
        out["plugins"].push_back({{"name", p.name}, {"version", p.version}, {"api", p.api},
                                  {"file", p.file}, {"description", p.description}, {"blocks", p.blocks}});
      for (const auto& type : registry.types()) {
        nlohmann::json j = toJson(*registry.find(type));
        j["plugin"] = registry.pluginOf(type);
        out["blocks"].push_back(std::move(j));
      }
      std::cout << out.dump(2) << "\n";
      return kExitOk;
    }
    std::cout << std::left << std::setw(22) << "TYPE" << std::setw(10) << "PLUGIN" << std::setw(12)
              << "RATE" << std::setw(22) << "INPUTS" << std::setw(14) << "OUTPUTS" << "DOC\n";
    for (const auto& type : registry.types()) {
      const BlockTypeInfo& info = *registry.find(type);
      std::string doc = info.doc.substr(0, info.doc.find(". "));
      std::cout << std::left << std::setw(22) << type << std::setw(10) << registry.pluginOf(type)
                << std::setw(12) << toString(info.sample_time) << std::setw(22) << portNames(info.inputs)
                << std::setw(14) << portNames(info.outputs) << doc << "\n";
    }
    return kExitOk;
  });
}

}  // namespace superblock::cli
