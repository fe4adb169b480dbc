// Block objects: keys, id, type (looked up in the registry), sample_time, and either the type's
// parameters (evaluated, defaults filled) or, for a SuperBlock, its sub-diagram.
#include <algorithm>

#include "load/expression.hpp"
#include "load/load_internal.hpp"
#include "load/units.hpp"
#include "superblock/host/limits.hpp"
#include "superblock/host/registry.hpp"

namespace superblock::detail {

namespace {

// A SuperBlock's sub-diagram, inline or from a file, with its params over the sub-diagram's
// variables.
void superBlock(Loading& load, const Json& b, const Json& params, const Source& src, const Env& env, BlockNode& node,
                Json& resolved) {
  const Location& where = node.where;
  node.params = Params(node.type, where, {});
  if (!b.contains("diagram"))
    throw Error(ErrorCode::MissingKey, where,
                "SuperBlock '" + node.id + "' needs \"diagram\": a file name or an inline diagram object");
  const Json& d = b["diagram"];
  const Location dwhere = withPointer(where, where.pointer + "/diagram");

  if (load.depth >= limits::kMaxSuperblockDepth)
    throw Error(ErrorCode::Include, where,
                "SuperBlock '" + node.id + "' is nested " + std::to_string(load.depth + 1) +
                    " levels deep; at most " + std::to_string(limits::kMaxSuperblockDepth) +
                    " levels of SuperBlocks are allowed");
  Source sub;
  const Json* sub_doc = &d;
  bool pushed = false;
  if (d.is_object()) {
    sub = {src.file, src.dir, dwhere.pointer, node.path};
  } else if (d.is_string()) {
    const Text t = evalText(d, env, src.dir, dwhere, "\"diagram\" of SuperBlock '" + node.id + "'");
    std::string file;
    sub_doc = &readSubDiagram(t, dwhere, node.path, load, file);
    sub = {file, std::filesystem::path(file).parent_path(), "", node.path};
    pushed = true;
  } else {
    throw Error(ErrorCode::ParamKind, dwhere,
                "\"diagram\" must be a file name or an inline diagram object, got " + jsonTypeName(d));
  }

  Json resolved_params = Json::object();
  Json child_resolved;
  ++load.depth;
  DiagramNode child = loadLevel(
      load, *sub_doc, sub,
      [&](const std::vector<VariableDef>& declared) {
        return superBlockOverrides(declared, params, env, src, node, resolved_params);
      },
      false, child_resolved);
  --load.depth;
  if (pushed) load.chain.pop_back();
  resolved["params"] = std::move(resolved_params);
  resolved["diagram"] = std::move(child_resolved);
  node.sub = std::make_unique<DiagramNode>(std::move(child));
}

}  // namespace

BlockNode loadBlock(Loading& load, const Json& b, const std::string& rel, const Source& src, const Env& env,
                    std::map<std::string, std::string>& ids, Json& resolved) {
  Location where = src.at(rel);
  if (++load.blocks > limits::kMaxBlocks)
    throw Error(ErrorCode::Include, where,
                "the diagram has more than " + std::to_string(limits::kMaxBlocks) +
                    " blocks once every SuperBlock's sub-diagram is counted where it is used (the limit of "
                    "one diagram); this block is one too many");
  if (!b.is_object())
    throw Error(ErrorCode::ParamKind, where,
                "a block must be an object with \"id\" and \"type\", got " + jsonTypeName(b));
  const std::string& id = requireString(b, "id", where, "a block");
  if (!isIdentifier(id, /*allow_dash=*/true))
    throw Error(ErrorCode::ParamValue, src.at(rel + "/id"), "block id '" + id + "' must match [A-Za-z_][A-Za-z0-9_-]*");
  if (auto [it, fresh] = ids.emplace(id, src.prefix + rel); !fresh)
    throw Error(ErrorCode::ParamValue, src.at(rel + "/id"),
                "duplicate block id '" + id + "' (first defined at " + it->second + ")");

  BlockNode node;
  node.id = id;
  node.path = src.block_path.empty() ? id : src.block_path + "/" + id;
  where.block_path = node.path;
  node.where = where;
  const auto loc = [&](const std::string& sub) { return withPointer(where, where.pointer + sub); };

  checkKeys(b, {"id", "type", "params", "sample_time", "zero_crossing", "enable", "trigger", "diagram", "doc"}, where, "block '" + id + "'");
  node.type = requireString(b, "type", where, "block '" + id + "'");
  const BlockTypeInfo& info = load.registry.get(node.type, loc("/type"));
  if (b.contains("doc") && !b["doc"].is_string())
    throw Error(ErrorCode::ParamKind, loc("/doc"), "\"doc\" must be a string");

  const Json empty = Json::object();
  const Json& params = b.contains("params") ? b["params"] : empty;
  if (!params.is_object())
    throw Error(ErrorCode::ParamKind, loc("/params"),
                "\"params\" must be an object of name: value, got " + jsonTypeName(params));

  resolved = Json::object();
  resolved["id"] = id;
  resolved["type"] = node.type;
  if (b.contains("doc")) resolved["doc"] = b["doc"];

  // sample_time: on the block, or among its params.
  if (b.contains("sample_time") && params.contains("sample_time"))
    throw Error(ErrorCode::SampleTime, loc("/params/sample_time"),
                "sample_time is given both on the block and in its params; give it once");
  if (b.contains("sample_time") || params.contains("sample_time")) {
    const bool on_block = b.contains("sample_time");
    node.sample_time_where = loc(on_block ? "/sample_time" : "/params/sample_time");
    const Json& st = on_block ? b["sample_time"] : params["sample_time"];
    node.sample_time = evalSampleTime(st, env, node.sample_time_where);
    units::checkBareName(st, env.vars, "s", "sample_time", node.sample_time_where);
    resolved["sample_time"] = sampleTimeJson(*node.sample_time);
  }

  if (b.contains("zero_crossing")) {
    if (!b["zero_crossing"].is_boolean())
      throw Error(ErrorCode::ParamKind, loc("/zero_crossing"),
                  "\"zero_crossing\" must be true or false, got " + jsonTypeName(b["zero_crossing"]));
    node.zero_crossing = b["zero_crossing"].get<bool>();
    if (!node.zero_crossing) resolved["zero_crossing"] = false;
  }

  for (const char* key : {"enable", "trigger"})
    if (b.contains(key) && node.type != kSuperBlock)
      throw Error(ErrorCode::UnknownKey, loc(std::string("/") + key),
                  std::string("\"") + key + "\" is only allowed on SuperBlock blocks, not on " + node.type);
  if (b.contains("enable")) {
    node.enable_where = loc("/enable");
    const Json& e = b["enable"];
    if (!e.is_object())
      throw Error(ErrorCode::ParamKind, node.enable_where,
                  "\"enable\" must be an object {\"states\": \"held\" | \"reset\"}, got " + jsonTypeName(e));
    checkKeys(e, {"states"}, node.enable_where, "\"enable\"");
    node.enable_states = "held";
    if (e.contains("states")) {
      const Location w = loc("/enable/states");
      if (!e["states"].is_string() || (e["states"] != "held" && e["states"] != "reset"))
        throw Error(ErrorCode::ParamValue, w, "\"states\" of \"enable\" must be \"held\" or \"reset\", got " + e["states"].dump());
      node.enable_states = e["states"].get<std::string>();
    }
    resolved["enable"] = {{"states", node.enable_states}};
  }
  if (b.contains("trigger")) {
    node.trigger_where = loc("/trigger");
    const Json& g = b["trigger"];
    if (!g.is_string() || (g != "rising" && g != "falling" && g != "either"))
      throw Error(ErrorCode::ParamValue, node.trigger_where,
                  "\"trigger\" must be \"rising\", \"falling\" or \"either\", got " + g.dump());
    node.trigger = g.get<std::string>();
    resolved["trigger"] = node.trigger;
  }

  if (node.type == kSuperBlock) {
    superBlock(load, b, params, src, env, node, resolved);
    return node;
  }
  if (b.contains("diagram"))
    throw Error(ErrorCode::UnknownKey, loc("/diagram"),
                "\"diagram\" is only allowed on SuperBlock blocks, not on " + node.type);

  std::vector<std::string> declared;
  for (const auto& spec : info.params) declared.push_back(spec.name);
  for (const auto& [key, value] : params.items()) {
    if (key == "sample_time" || std::find(declared.begin(), declared.end(), key) != declared.end()) continue;
    throw Error(ErrorCode::UnknownKey, loc(childPointer("/params", key)),
                "unknown parameter '" + key + "' of " + node.type + suggestion(key, declared));
  }
  std::map<std::string, ParamValue> values;
  Json resolved_params = Json::object();
  for (const auto& spec : info.params) {
    ParamValue v;
    if (params.contains(spec.name)) {
      const Location w = loc(childPointer("/params", spec.name));
      v = evalParam(spec, node.type, params[spec.name], env, src.dir, w, true);
      units::checkBareName(params[spec.name], env.vars, spec.unit, "'" + spec.name + "' of " + node.type, w);
    } else if (spec.default_value.is_null()) {
      throw Error(ErrorCode::MissingKey, loc(b.contains("params") ? "/params" : ""),
                  "missing required parameter '" + spec.name + "' of " + node.type + " (" + toString(spec.kind) +
                      (spec.doc.empty() ? "" : ": " + spec.doc) + ")");
    } else {
      try {
        v = evalParam(spec, node.type, Json(spec.default_value), env, src.dir, loc("/params"), false);
      } catch (const Error& e) {
        throw Error(e.code(), e.where(),
                    e.message() + " (in the default value that block type " + node.type + " declares)");
      }
    }
    resolved_params[spec.name] = paramJson(v);
    values.emplace(spec.name, std::move(v));
  }
  resolved["params"] = std::move(resolved_params);
  node.params = Params(node.type, where, std::move(values));
  return node;
}

}  // namespace superblock::detail
