// "connections" and "log": their structure and the form of their endpoints; the compiler resolves
// the names.
#include "load/load_internal.hpp"

namespace superblock::detail {

namespace {

// "block.port": exactly one dot between non-empty parts.
bool isEndpoint(const std::string& s) {
  const auto dot = s.find('.');
  return dot != std::string::npos && dot > 0 && dot + 1 < s.size() && s.find('.', dot + 1) == std::string::npos;
}

// "a.b.c": two or more non-empty parts.
bool isSignalPath(const std::string& s) {
  if (s.find('.') == std::string::npos) return false;
  std::size_t start = 0;
  while (true) {
    const auto dot = s.find('.', start);
    const auto end = dot == std::string::npos ? s.size() : dot;
    if (end == start) return false;
    if (dot == std::string::npos) return true;
    start = dot + 1;
  }
}

}  // namespace

Json loadConnections(const Json& doc, const Source& src, DiagramNode& node) {
  Json out = Json::array();
  if (!doc.contains("connections")) return out;
  const Json& cs = doc["connections"];
  if (!cs.is_array())
    throw Error(ErrorCode::ParamKind, src.at("/connections"),
                "\"connections\" must be an array of [\"block.port\", \"block.port\"] pairs, got " + jsonTypeName(cs));
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const std::string rel = childPointer("/connections", i);
    const Json& c = cs[i];
    if (!c.is_array() || c.size() != 2)
      throw Error(ErrorCode::Connection, src.at(rel),
                  "a connection must be a pair [\"from_block.port\", \"to_block.port\"], got " + c.dump());
    for (std::size_t k = 0; k < 2; ++k)
      if (!c[k].is_string() || !isEndpoint(c[k].get<std::string>()))
        throw Error(ErrorCode::Connection, src.at(childPointer(rel, k)),
                    "connection endpoint " + c[k].dump() +
                        " must be a string \"block.port\" (one dot between a block id of this diagram and a port "
                        "name)");
    node.connections.push_back({c[0].get<std::string>(), c[1].get<std::string>(), src.at(rel)});
    out.push_back(c);
  }
  return out;
}

Json loadLogs(const Json& doc, const Source& src, DiagramNode& node) {
  Json out = Json::array();
  if (!doc.contains("log")) return out;
  const Json& ls = doc["log"];
  if (!ls.is_array())
    throw Error(ErrorCode::ParamKind, src.at("/log"), "\"log\" must be an array of signals, got " + jsonTypeName(ls));
  for (std::size_t i = 0; i < ls.size(); ++i) {
    const std::string rel = childPointer("/log", i);
    const Json& l = ls[i];
    DiagramNode::Log entry;
    entry.where = src.at(rel);
    std::string signal_rel = rel;
    if (l.is_string()) {
      entry.signal = l.get<std::string>();
    } else if (l.is_object()) {
      checkKeys(l, {"signal", "name", "group"}, entry.where, "a log entry");
      entry.signal = requireString(l, "signal", entry.where, "a log entry");
      signal_rel = rel + "/signal";
      if (l.contains("name")) entry.name = requireString(l, "name", entry.where, "a log entry");
      if (l.contains("group")) entry.group = requireString(l, "group", entry.where, "a log entry");
    } else {
      throw Error(ErrorCode::ParamKind, entry.where,
                  "a log entry must be \"block.port\" or {\"signal\": ..., \"name\": ..., \"group\": ...}, got " +
                      jsonTypeName(l));
    }
    if (!isSignalPath(entry.signal))
      throw Error(ErrorCode::Connection, src.at(signal_rel),
                  "log signal '" + entry.signal +
                      "' must be \"block.port\" (or \"superblock.block.port\" to reach inside a superblock)");
    if (entry.name.empty()) entry.name = entry.signal;
    Json j = Json::object();
    j["signal"] = entry.signal;
    j["name"] = entry.name;
    if (!entry.group.empty()) j["group"] = entry.group;
    out.push_back(std::move(j));
    node.logs.push_back(std::move(entry));
  }
  return out;
}

}  // namespace superblock::detail
