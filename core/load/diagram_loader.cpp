// loadDiagram(): resolves "extends", then walks the diagram object and calls the steps
// (load_internal.hpp) in order: keys and format, name, variables with their overrides, the
// simulation section (top only), blocks (sub-diagrams recursively), connections, logs.
#include <algorithm>

#include "load/load_internal.hpp"
#include "load/simulation.hpp"
#include "superblock/host/diagram.hpp"

namespace superblock {

namespace fs = std::filesystem;

namespace detail {

DiagramNode loadLevel(Loading& load, const Json& doc, const Source& src, const OverrideBuilder& overrides,
                      bool top, Json& resolved_out) {
  const Location here = src.at("");
  if (!doc.is_object())
    throw Error(ErrorCode::ParamKind, here, "a diagram must be a JSON object, got " + jsonTypeName(doc));
  checkKeys(doc, {"$schema", "format", "name", "description", "variables", "simulation", "blocks", "connections",
                  "log"},
            here, "");
  if (!doc.contains("format"))
    throw Error(ErrorCode::MissingKey, here, std::string("missing \"format\": expected \"") + kFormat + "\"");
  if (!doc["format"].is_string() || doc["format"].get<std::string>() != kFormat)
    throw Error(ErrorCode::Format, src.at("/format"),
                "format " + doc["format"].dump() + " is not supported; expected \"" + kFormat + "\"");

  DiagramNode node;
  node.file = src.file;
  node.pointer = src.prefix;
  node.name = src.block_path.empty() ? fs::path(src.file).stem().string()
                                     : src.block_path.substr(src.block_path.rfind('/') + 1);
  Json resolved = Json::object();
  resolved["format"] = kFormat;
  for (const char* key : {"name", "description"}) {
    if (!doc.contains(key)) continue;
    if (!doc[key].is_string())
      throw Error(ErrorCode::ParamKind, src.at(std::string("/") + key),
                  std::string("\"") + key + "\" must be a string, got " + jsonTypeName(doc[key]));
    resolved[key] = doc[key];
  }
  if (doc.contains("name")) node.name = doc["name"].get<std::string>();
  resolved["name"] = node.name;

  // Variables: declarations, overrides in place of the declarations, evaluation.
  std::vector<VariableDef> defs;
  if (doc.contains("variables")) defs = parseVariables(doc["variables"], here, src.prefix + "/variables", src.dir);
  for (auto& o : overrides(defs)) {
    auto it = std::find_if(defs.begin(), defs.end(), [&](const VariableDef& d) { return d.name == o.name; });
    applyOverride(*it, std::move(o), src.file);
  }
  Env env = evaluateVariables(defs);
  Json vars = Json::object();
  for (const auto& d : defs) vars[d.name] = variableJson(env.vars.at(d.name), env.flat.count(d.name) != 0);
  resolved["variables"] = std::move(vars);

  if (top) {
    node.simulation = readSimulation(doc.contains("simulation") ? &doc["simulation"] : nullptr, src.at("/simulation"),
                                     env, src.dir, load.options);
    resolved["simulation"] = simulationJson(*node.simulation);
  }

  if (!doc.contains("blocks"))
    throw Error(ErrorCode::MissingKey, here, "missing \"blocks\": expected an array of blocks");
  const Json& blocks = doc["blocks"];
  if (!blocks.is_array())
    throw Error(ErrorCode::ParamKind, src.at("/blocks"),
                "\"blocks\" must be an array of block objects, got " + jsonTypeName(blocks));
  if (blocks.empty())
    throw Error(ErrorCode::ParamValue, src.at("/blocks"), "\"blocks\" is empty; a diagram needs at least one block");
  std::map<std::string, std::string> ids;  // id -> pointer of its first definition
  Json resolved_blocks = Json::array();
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    Json rb;
    node.blocks.push_back(loadBlock(load, blocks[i], childPointer("/blocks", i), src, env, ids, rb));
    resolved_blocks.push_back(std::move(rb));
  }
  resolved["blocks"] = std::move(resolved_blocks);

  resolved["connections"] = loadConnections(doc, src, node);
  resolved["log"] = loadLogs(doc, src, node);

  node.variables = std::move(env.vars);
  resolved_out = std::move(resolved);
  return node;
}

}  // namespace detail

namespace {

DiagramNode loadTop(const detail::Json& doc, const std::string& file, const Registry& registry,
                    const LoadOptions& options) {
  using namespace detail;
  const Source top{file, fs::path(file).parent_path(), "", ""};
  Json effective = doc;
  std::string effective_file = file;
  std::vector<std::string> extended;  // files that extend, outermost first
  const std::vector<std::vector<VariableDef>> levels = resolveExtends(effective, effective_file, extended);

  const Source src{effective_file, fs::path(effective_file).parent_path(), "", ""};
  Loading load{registry, options, {}};
  if (!effective_file.empty()) load.chain.push_back({canonicalOf(effective_file), effective_file});
  Json resolved;
  DiagramNode node = loadLevel(
      load, effective, src,
      [&](const std::vector<VariableDef>& declared) {
        return topOverrides(declared, levels, effective_file, options.set, extended.empty() ? src : top);
      },
      true, resolved);
  // Converted once here: every level's resolved stays an ordered Json until it is inlined.
  node.resolved = nlohmann::json(std::move(resolved));
  if (!extended.empty()) node.resolved["extended_by"] = extended;
  return node;
}

}  // namespace

DiagramNode loadDiagram(const std::filesystem::path& file, const Registry& registry, const LoadOptions& options) {
  return loadTop(detail::readDiagramFile(file), file.string(), registry, options);
}

DiagramNode loadDiagram(const nlohmann::json& doc, const std::filesystem::path& file, const Registry& registry,
                        const LoadOptions& options) {
  return loadTop(detail::Json(doc), file.string(), registry, options);
}

}  // namespace superblock
