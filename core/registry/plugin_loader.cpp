// Plugin loading in the manner of Qt Creator's PluginSpec: read the metadata, check the interface id,
// the API version and the declared block types, and only then instantiate.
#include "superblock/host/plugin_loader.hpp"

#include <algorithm>
#include <cstdlib>
#include <set>
#include <sstream>

#include <QJsonArray>
#include <QJsonObject>
#include <QLibrary>
#include <QPluginLoader>

#include "superblock/sdk/plugin.hpp"

namespace superblock {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void pluginError(const fs::path& file, const std::string& message) {
  Location where;
  where.file = file.string();
  throw Error(ErrorCode::Plugin, where, message);
}

// The executable's folder, empty when it cannot be known. Never the working folder: a library
// there (someone else's checkout, a shared /tmp) would be loaded and run.
fs::path executableDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec || !exe.is_absolute() ? fs::path() : exe.parent_path();
}

// Fills `info` with what the metadata gives before checking it, so that a refused plugin's failure
// still names the plugin and its declared block types where the metadata has them.
void readMetadata(QPluginLoader& loader, const fs::path& file, PluginInfo& info) {
  const QJsonObject md = loader.metaData();
  if (md.isEmpty())
    pluginError(file, "not a loadable Qt plugin (corrupt or not a plugin library): " +
                          loader.errorString().toStdString());
  const std::string iid = md.value("IID").toString().toStdString();
  if (iid != SUPERBLOCK_PLUGIN_IID)
    pluginError(file, "plugin interface id is '" + iid + "', expected '" SUPERBLOCK_PLUGIN_IID "'");
  const QJsonObject meta = md.value("MetaData").toObject();
  info.file = file.string();
  info.name = meta.value("name").toString().toStdString();
  info.version = meta.value("version").toString().toStdString();
  info.description = meta.value("description").toString().toStdString();
  const QJsonValue blocks = meta.value("blocks");
  for (const QJsonValue& b : blocks.toArray())
    if (b.isString()) info.blocks.push_back(b.toString().toStdString());
  if (info.name.empty()) pluginError(file, "plugin metadata has no \"name\"");
  if (info.version.empty()) pluginError(file, "plugin '" + info.name + "' metadata has no \"version\"");
  if (!meta.value("api").isDouble())
    pluginError(file, "plugin '" + info.name + "' metadata has no numeric \"api\"");
  info.api = meta.value("api").toInt();
  if (info.api != kPluginApiVersion)
    pluginError(file, "plugin '" + info.name + "' was built for plugin API " +
                          std::to_string(info.api) + ", this Superblock provides API " +
                          std::to_string(kPluginApiVersion) + "; rebuild the plugin");
  if (!blocks.isArray() || blocks.toArray().isEmpty())
    pluginError(file, "plugin '" + info.name + "' metadata must list its block types in \"blocks\"");
  if (info.blocks.size() != static_cast<std::size_t>(blocks.toArray().size()))
    pluginError(file, "plugin '" + info.name + "' metadata \"blocks\" must hold strings");
}

// The checks of loadPlugin(); `info` holds what the metadata said when it throws. A plugin refused
// after it was instantiated is rolled back and unloaded.
void load(Registry& registry, const fs::path& file, PluginInfo& info) {
  if (!fs::exists(file)) pluginError(file, "plugin file does not exist");
  QPluginLoader loader(QString::fromStdString(fs::absolute(file).string()));
  // Resolve every symbol at load time: a plugin with a missing symbol is refused here with the
  // dynamic linker's message, instead of aborting the process in the middle of a run.
  loader.setLoadHints(QLibrary::ResolveAllSymbolsHint);
  readMetadata(loader, file, info);

  if (info.name == "builtin") pluginError(file, "plugin name 'builtin' is reserved for the core's block types");
  for (const PluginInfo& loaded : registry.plugins())
    if (loaded.name == info.name)
      pluginError(file, "plugin '" + info.name + "' is already loaded from " + loaded.file);
  std::set<std::string> declared;
  for (const auto& type : info.blocks) {
    if (!declared.insert(type).second)
      pluginError(file, "plugin '" + info.name + "' declares block type '" + type + "' twice");
    if (registry.find(type))
      pluginError(file, "plugin '" + info.name + "' declares block type '" + type +
                            "', already provided by plugin '" + registry.pluginOf(type) + "'");
  }

  QObject* object = loader.instance();
  if (!object) pluginError(file, "cannot load plugin '" + info.name + "': " + loader.errorString().toStdString());
  auto* plugin = qobject_cast<BlockPlugin*>(object);
  if (!plugin) {
    loader.unload();
    pluginError(file, "plugin '" + info.name + "' does not implement " SUPERBLOCK_PLUGIN_IID);
  }

  const std::vector<std::string> types_before = registry.types();
  const std::set<std::string> before(types_before.begin(), types_before.end());
  std::string failure;
  registry.beginPlugin(info);
  try {
    plugin->registerBlocks(registry);
  } catch (const std::exception& e) {
    failure = std::string("failed while registering its blocks: ") + e.what();
  } catch (...) {
    failure = "failed while registering its blocks: an exception not derived from std::exception";
  }
  registry.endPlugin();

  std::set<std::string> added;
  for (const auto& type : registry.types())
    if (!before.count(type)) added.insert(type);
  if (failure.empty() && added != declared) {
    std::string missing, extra;
    for (const auto& t : declared)
      if (!added.count(t)) missing += " " + t;
    for (const auto& t : added)
      if (!declared.count(t)) extra += " " + t;
    failure = "registered other block types than its metadata declares" +
              (missing.empty() ? "" : "; declared but not registered:" + missing) +
              (extra.empty() ? "" : "; registered but not declared:" + extra);
  }
  if (!failure.empty()) {
    // The exception is gone and no factory of the plugin stays reachable: its code can go.
    registry.removePlugin(info.name);
    loader.unload();
    pluginError(file, "plugin '" + info.name + "' " + failure);
  }
}

}  // namespace

std::vector<fs::path> pluginSearchPath(const std::vector<std::string>& cli_paths,
                                       std::vector<std::string>* warnings) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& p : cli_paths) {
    if (!fs::is_directory(p, ec))
      throw Error(ErrorCode::Usage, {},
                  "--plugin-path '" + p + "' is not a folder; expected a folder of plugin libraries");
    out.emplace_back(p);
  }
  if (const char* env = std::getenv("SUPERBLOCK_PLUGIN_PATH")) {
    std::stringstream ss(env);
    std::string item;
    while (std::getline(ss, item, ':')) {
      if (item.empty()) continue;
      if (fs::is_directory(item, ec)) out.emplace_back(item);
      else if (warnings) warnings->push_back("SUPERBLOCK_PLUGIN_PATH entry '" + item + "' is not a folder; skipped");
    }
  }
  if (const fs::path exe_dir = executableDir(); !exe_dir.empty())
    out.push_back((exe_dir / SUPERBLOCK_PLUGIN_RELDIR).lexically_normal());
  else if (warnings)
    warnings->push_back("the executable's own path cannot be read (/proc/self/exe), so its plugin folder is "
                        "unknown: no default plugins are loaded (use --plugin-path or SUPERBLOCK_PLUGIN_PATH)");
  return out;
}

void loadPlugin(Registry& registry, const fs::path& file) {
  PluginInfo info;
  load(registry, file, info);
}

int loadPlugins(Registry& registry, const std::vector<fs::path>& folders) {
  int count = 0;
  std::set<fs::path> seen;  // the same folder may be named twice (--plugin-path and the default)
  for (const auto& folder : folders) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) continue;
    if (!seen.insert(fs::canonical(folder, ec)).second) continue;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(folder, ec))
      if (entry.is_regular_file() && QLibrary::isLibrary(QString::fromStdString(entry.path().string())))
        files.push_back(entry.path());
    std::sort(files.begin(), files.end());  // deterministic load order
    for (const auto& f : files) {
      PluginInfo info;
      try {
        load(registry, f, info);
        ++count;
      } catch (const Error& e) {
        registry.addFailure({f.string(), info.name, info.blocks, e.message()});
      }
    }
  }
  return count;
}

}  // namespace superblock
