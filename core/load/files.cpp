// Diagram files: the top file, sub-diagram files named by SuperBlocks (with the include chain that
// refuses recursion), and "extends" chains.
#include <algorithm>

#include "load/load_internal.hpp"

namespace superblock::detail {

namespace fs = std::filesystem;

fs::path canonicalOf(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? fs::absolute(p).lexically_normal() : c;
}

Json readDiagramFile(const fs::path& file) {
  const std::string display = file.string();
  std::string why;
  const auto text = readTextFile(file, &why);
  if (!text) {
    std::error_code ec;
    throw Error(ErrorCode::Io, {display, "", ""},
                fs::exists(file, ec) ? "cannot read the diagram file: it " + why : "diagram file not found");
  }
  return parseJsonText(*text, display);
}

std::vector<std::vector<VariableDef>> resolveExtends(Json& doc, std::string& file,
                                                     std::vector<std::string>& extended) {
  std::vector<std::vector<VariableDef>> levels;
  std::vector<fs::path> seen;
  while (doc.is_object() && doc.contains("extends")) {
    const Location here{file, "", ""};
    checkKeys(doc, {"$schema", "format", "extends", "name", "description", "variables", "simulation"}, here,
              "a diagram that extends another");
    if (!doc.contains("format") || !doc["format"].is_string() || doc["format"].get<std::string>() != kFormat)
      throw Error(doc.contains("format") ? ErrorCode::Format : ErrorCode::MissingKey,
                  {file, doc.contains("format") ? "/format" : "", ""},
                  std::string("expected \"format\": \"") + kFormat + "\"");
    const Json& ext = doc["extends"];
    if (!ext.is_string() || ext.get<std::string>().empty())
      throw Error(ErrorCode::ParamKind, {file, "/extends", ""},
                  "\"extends\" must name the base diagram file, got " + jsonTypeName(ext));
    fs::path base = ext.get<std::string>();
    if (base.is_relative()) base = fs::path(file).parent_path() / base;
    const std::string base_display = base.lexically_normal().string();
    if (!file.empty()) seen.push_back(canonicalOf(file));
    if (std::find(seen.begin(), seen.end(), canonicalOf(base)) != seen.end())
      throw Error(ErrorCode::Include, {file, "/extends", ""}, "\"extends\" chain returns to " + base_display);
    std::string why;
    const auto text = readTextFile(base, &why);
    if (!text)
      throw Error(ErrorCode::Include, {file, "/extends", ""},
                  "cannot read the extended diagram " + base_display + ": it " + why);
    Json base_doc = parseJsonText(*text, base_display);
    if (!base_doc.is_object())
      throw Error(ErrorCode::ParamKind, {base_display, "", ""},
                  "a diagram must be a JSON object, got " + jsonTypeName(base_doc));

    levels.push_back(doc.contains("variables")
                         ? parseVariables(doc["variables"], here, "/variables", fs::path(file).parent_path())
                         : std::vector<VariableDef>{});
    for (const char* key : {"name", "description"})
      if (doc.contains(key)) base_doc[key] = doc[key];
    if (doc.contains("simulation")) {
      if (!doc["simulation"].is_object())
        throw Error(ErrorCode::ParamKind, {file, "/simulation", ""},
                    "\"simulation\" must be an object, got " + jsonTypeName(doc["simulation"]));
      if (!base_doc.contains("simulation")) base_doc["simulation"] = Json::object();
      for (const auto& [key, value] : doc["simulation"].items()) base_doc["simulation"][key] = value;
    }
    extended.push_back(file);
    doc = std::move(base_doc);
    file = base_display;
  }
  return levels;
}

const Json& readSubDiagram(const Text& written, const Location& where, const std::string& block_path,
                           Loading& load, std::string& file) {
  file = resolvePath(written);
  const fs::path canonical = canonicalOf(file);
  for (const auto& c : load.chain)
    if (c.canonical == canonical) {
      std::string list;
      for (const auto& e : load.chain) list += e.display + " -> ";
      throw Error(ErrorCode::Include, where,
                  "recursive superblock: " + list + file + " (a diagram cannot contain itself)");
    }
  auto cached = load.parsed.find(canonical);
  if (cached == load.parsed.end()) {
    std::string why;
    const auto text = readTextFile(file, &why);
    if (!text) {
      std::error_code ec;
      const bool exists = fs::exists(file, ec);
      throw Error(ErrorCode::Include, where,
                  "cannot read sub-diagram file '" + file + "'" + (exists ? ": it " + why : ": no such file") +
                      " (written as '" + written.text + "', relative to the directory of the file that names it)");
    }
    try {
      cached = load.parsed.emplace(canonical, parseJsonText(*text, file)).first;
    } catch (const Error& e) {
      Location l = e.where();
      l.block_path = block_path;
      throw Error(e.code(), l, e.message());
    }
  }
  load.chain.push_back({canonical, file});
  return cached->second;
}

}  // namespace superblock::detail
