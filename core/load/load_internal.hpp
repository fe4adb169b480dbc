// The steps of loadDiagram(), one file each: files.cpp (diagram files, sub-diagram files and the
// include chain, "extends"), overrides.cpp (what overrides a diagram's variables), blocks.cpp (block
// objects), simulation.cpp (the "simulation" section, simulation.hpp), wiring.cpp (connections and
// logs).
// diagram_loader.cpp walks a diagram object and calls them. Internal to the loader.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "load/loader_json.hpp"
#include "load/loader_values.hpp"
#include "load/loader_variables.hpp"
#include "superblock/host/diagram.hpp"

namespace superblock {
class Registry;
}

namespace superblock::detail {

inline constexpr const char* kFormat = "superblock/1";
inline constexpr const char* kSuperBlock = "SuperBlock";

// Where one diagram object was written.
struct Source {
  std::string file;            // Location.file: the path as given (sub-diagrams: as resolved)
  std::filesystem::path dir;   // relative paths written in it are relative to this
  std::string prefix;          // pointer of the diagram object in its file ("" at a file root)
  std::string block_path;      // path of the enclosing superblock ("" at the top)

  Location at(const std::string& relative) const { return {file, prefix + relative, block_path}; }
};

// A file being loaded.
struct ChainEntry {
  std::filesystem::path canonical;
  std::string display;
};

// One loadDiagram() call: what every step reads, and the files being loaded, outermost first, to
// refuse a file that includes itself.
struct Loading {
  const Registry& registry;
  const LoadOptions& options;
  std::vector<ChainEntry> chain;
  // Sub-diagram files parsed so far, by canonical path: a file used by many SuperBlocks is read once.
  std::map<std::filesystem::path, Json> parsed = {};
  std::size_t blocks = 0;  // blocks loaded so far, every use of a sub-diagram counted (limits::kMaxBlocks)
  int depth = 0;           // SuperBlocks enclosing the level being loaded (limits::kMaxSuperblockDepth)
};

// Builds the overrides of a diagram's variables once its declarations are known.
using OverrideBuilder = std::function<std::vector<VariableDef>(const std::vector<VariableDef>&)>;

// diagram_loader.cpp: one diagram object with its sub-diagrams; `top` reads its simulation
// section. `resolved`: this level's resolved JSON (DiagramNode::resolved is set on the top only).
DiagramNode loadLevel(Loading& load, const Json& doc, const Source& src, const OverrideBuilder& overrides,
                      bool top, Json& resolved);

// files.cpp

// A file's identity in the include chain.
std::filesystem::path canonicalOf(const std::filesystem::path& p);

// The top diagram file, parsed.
Json readDiagramFile(const std::filesystem::path& file);

// "extends": BASE makes this document BASE with its variables and simulation keys overridden (and
// its name and description replaced). Replaces `doc`/`file` by the base, repeatedly for a chain,
// appends each extending file to `extended` and returns each one's variable overrides, outermost
// first.
std::vector<std::vector<VariableDef>> resolveExtends(Json& doc, std::string& file,
                                                     std::vector<std::string>& extended);

// The sub-diagram file that SuperBlock `block_path` names (`written`, at `where`), parsed (once per
// loadDiagram(): kept in load.parsed), and put on load.chain (the caller takes it off once loaded).
// `file` gets its resolved path.
const Json& readSubDiagram(const Text& written, const Location& where, const std::string& block_path,
                           Loading& load, std::string& file);

// overrides.cpp

// The top diagram's: each extending file's variables (`levels`, outermost first; `base_file` names
// the extended diagram), then --set (`set`, located in `set_src`).
std::vector<VariableDef> topOverrides(const std::vector<VariableDef>& declared,
                                      const std::vector<std::vector<VariableDef>>& levels,
                                      const std::string& base_file,
                                      const std::map<std::string, std::string>& set, const Source& set_src);

// A sub-diagram's: the params of its SuperBlock `node`, written in and evaluated against the
// including diagram (`env`, `src`). `resolved_params` gets their resolved JSON.
std::vector<VariableDef> superBlockOverrides(const std::vector<VariableDef>& declared, const Json& params,
                                             const Env& env, const Source& src, const BlockNode& node,
                                             Json& resolved_params);

// blocks.cpp: the block object `b` at `rel` in `src`. `ids`: the ids so far, with the pointer of
// each one's definition.
BlockNode loadBlock(Loading& load, const Json& b, const std::string& rel, const Source& src, const Env& env,
                    std::map<std::string, std::string>& ids, Json& resolved);

// wiring.cpp: "connections" and "log" into `node`; each returns its resolved JSON.
Json loadConnections(const Json& doc, const Source& src, DiagramNode& node);
Json loadLogs(const Json& doc, const Source& src, DiagramNode& node);

}  // namespace superblock::detail
