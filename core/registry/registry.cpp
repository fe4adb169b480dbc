#include "superblock/host/registry.hpp"

#include <algorithm>

namespace superblock {

std::unique_ptr<Block> Registry::instantiate(const BlockTypeInfo& info, const Params& params,
                                             const Location& where) const {
  const std::string who = "block type '" + info.type + "' (plugin '" + pluginOf(info.type) + "')";
  std::unique_ptr<Block> block;
  try {
    block = info.create(params);
  } catch (const Error& e) {
    const Location& l = e.where();
    if (l.file.empty() && l.pointer.empty() && l.block_path.empty()) throw Error(e.code(), where, e.message());
    throw;
  } catch (const std::exception& e) {
    throw Error(ErrorCode::Plugin, where, who + " failed to create: " + e.what());
  }
  if (!block) throw Error(ErrorCode::Plugin, where, who + " returned no block");
  return block;
}

Registry::Registry() { registerBuiltinBlocks(*this); }

void Registry::beginPlugin(PluginInfo info) {
  current_ = info.name;
  plugins_.push_back(std::move(info));
}

void Registry::endPlugin() { current_ = "builtin"; }

void Registry::removePlugin(const std::string& name) {
  std::erase_if(types_, [&](const auto& t) { return owner_.at(t.first) == name; });
  std::erase_if(owner_, [&](const auto& o) { return o.second == name; });
  std::erase_if(plugins_, [&](const PluginInfo& p) { return p.name == name; });
}

void Registry::addFailure(PluginFailure failure) { failures_.push_back(std::move(failure)); }

void Registry::add(BlockTypeInfo info) {
  if (info.type.empty()) throw Error(ErrorCode::Plugin, {}, "plugin '" + current_ + "' registered a block type with an empty id");
  if (!info.create)
    throw Error(ErrorCode::Plugin, {},
                "plugin '" + current_ + "' registered block type '" + info.type + "' without a factory");
  auto it = owner_.find(info.type);
  if (it != owner_.end())
    throw Error(ErrorCode::Plugin, {},
                "block type '" + info.type + "' is provided by both plugin '" + it->second +
                    "' and plugin '" + current_ + "'");
  owner_[info.type] = current_;
  std::string type = info.type;
  types_.emplace(std::move(type), std::move(info));
}

const BlockTypeInfo* Registry::find(const std::string& type) const {
  auto it = types_.find(type);
  return it == types_.end() ? nullptr : &it->second;
}

const BlockTypeInfo& Registry::get(const std::string& type, const Location& where) const {
  if (const BlockTypeInfo* info = find(type)) return *info;
  for (const PluginFailure& f : failures_)
    if (std::find(f.blocks.begin(), f.blocks.end(), type) != f.blocks.end())
      throw Error(ErrorCode::UnknownBlockType, where,
                  "block type '" + type + "' is not available: its plugin " + f.file + " failed to load: " + f.message);
  throw Error(ErrorCode::UnknownBlockType, where,
              "unknown block type '" + type + "'" + didYouMean(type, types()) +
                  " (run 'superblock blocks' to list the loaded types)");
}

std::vector<std::string> Registry::types() const {
  std::vector<std::string> out;
  out.reserve(types_.size());
  for (const auto& [name, _] : types_) out.push_back(name);
  return out;
}

const std::string& Registry::pluginOf(const std::string& type) const {
  static const std::string none;
  auto it = owner_.find(type);
  return it == owner_.end() ? none : it->second;
}

}  // namespace superblock
