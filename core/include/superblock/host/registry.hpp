// Block types keyed by type id, filled by plugins.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "superblock/host/block_type.hpp"

namespace superblock {

struct PluginInfo {
  std::string name;
  std::string version;
  int api = 0;
  std::string file;  // shared library path; empty for types registered in-process
  std::string description;
  std::vector<std::string> blocks;
};

// A plugin the loader refused (plugin_loader.hpp); none of its block types is in the registry.
struct PluginFailure {
  std::string file;
  std::string name;                 // empty when the metadata did not give it
  std::vector<std::string> blocks;  // the declared block types, when the metadata listed them
  std::string message;              // why it was refused
};

class Registry {
 public:
  // A new registry holds the structural types of the core: SuperBlock, Inport and Outport.
  Registry();
  // Adds a type on behalf of a plugin. A type id already present is Error(Plugin) naming both
  // plugins. Types registered while no plugin is current belong to "builtin".
  void add(BlockTypeInfo info);
  // Adds a declared type (sdk/declare.hpp): add<Gain>() in-process, or a plugin's registration.
  void add(detail::DeclaredType declared) { add(describe(std::move(declared))); }
  template <class T>
  void add() {
    add(detail::declareType<T>());
  }
  const BlockTypeInfo* find(const std::string& type) const;
  // Throws Error(UnknownBlockType) with a "did you mean" suggestion; `where` locates the use. For a
  // type declared by a plugin that failed to load, the message names that plugin's file and why.
  const BlockTypeInfo& get(const std::string& type, const Location& where) const;
  std::vector<std::string> types() const;  // sorted
  const std::string& pluginOf(const std::string& type) const;
  // An instance of `info` made from `params`, as compile() makes one: an Error without a location
  // is located at `where`; any other exception, or no block, is Error(Plugin) naming the type and
  // its plugin.
  std::unique_ptr<Block> instantiate(const BlockTypeInfo& info, const Params& params, const Location& where) const;

  const std::vector<PluginInfo>& plugins() const { return plugins_; }
  // Used by the plugin loader around a plugin's registerBlocks().
  void beginPlugin(PluginInfo info);
  void endPlugin();
  // Removes a plugin's entry and every type it registered (a refused plugin's, by the loader).
  void removePlugin(const std::string& name);
  void addFailure(PluginFailure failure);
  const std::vector<PluginFailure>& failures() const { return failures_; }

 private:
  std::map<std::string, BlockTypeInfo> types_;
  std::map<std::string, std::string> owner_;
  std::vector<PluginInfo> plugins_;
  std::vector<PluginFailure> failures_;
  std::string current_ = "builtin";
};

// Registers SuperBlock, Inport and Outport (core/registry/builtin_blocks.cpp). Called by Registry().
void registerBuiltinBlocks(Registry& registry);

}  // namespace superblock
