#include "export_fmu.hpp"

#include <dlfcn.h>
#include <elf.h>
#include <link.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <optional>
#include <cstdio>
#include <fstream>
#include <functional>
#include <random>
#include <set>
#include <sstream>

#include <QString>
#include <QXmlStreamWriter>
#include <nlohmann/json.hpp>

#include "cache/private_dir.hpp"
#include "superblock/fmi/archive.hpp"
#include "superblock/host/diagram.hpp"
#include "superblock/host/engine.hpp"
#include "superblock/host/model.hpp"
#include "superblock/host/registry.hpp"
#include "superblock/sdk/error.hpp"

namespace fs = std::filesystem;

namespace superblock::fmu {
namespace {

constexpr std::uintmax_t kMaxElfBytes = std::uintmax_t{1} << 30;

std::string num(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

std::string readFile(const fs::path& file, std::uintmax_t cap) {
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  if (ec) throw Error(ErrorCode::Io, {}, file.string() + ": " + ec.message());
  if (size > cap) throw Error(ErrorCode::Io, {}, file.string() + ": larger than " + std::to_string(cap) + " bytes");
  std::ifstream in(file, std::ios::binary);
  std::string s(static_cast<std::size_t>(size), '\0');
  if (!in.read(s.data(), static_cast<std::streamsize>(size)))
    throw Error(ErrorCode::Io, {}, file.string() + ": cannot be read");
  return s;
}

// DT_NEEDED entries of an ELF64 shared object, read from its file.
std::vector<std::string> neededOf(const fs::path& file) {
  const std::string b = readFile(file, kMaxElfBytes);
  const auto bad = [&](const char* what) { return Error(ErrorCode::Fmu, {}, file.string() + ": not a 64-bit ELF shared library (" + what + ")"); };
  if (b.size() < sizeof(Elf64_Ehdr) || b.compare(0, 4, "\x7f" "ELF") != 0 || b[EI_CLASS] != ELFCLASS64) throw bad("header");
  Elf64_Ehdr eh;
  std::memcpy(&eh, b.data(), sizeof eh);
  const auto phdr = [&](std::size_t i) {
    Elf64_Phdr p;
    const std::uint64_t at = eh.e_phoff + i * sizeof(Elf64_Phdr);
    if (at + sizeof p > b.size()) throw bad("program headers");
    std::memcpy(&p, b.data() + at, sizeof p);
    return p;
  };
  std::vector<Elf64_Phdr> loads;
  std::optional<Elf64_Phdr> dyn;
  for (std::size_t i = 0; i < eh.e_phnum; ++i) {
    const Elf64_Phdr p = phdr(i);
    if (p.p_type == PT_LOAD) loads.push_back(p);
    if (p.p_type == PT_DYNAMIC) dyn = p;
  }
  if (!dyn) return {};
  if (dyn->p_offset + dyn->p_filesz > b.size()) throw bad("dynamic section");
  std::uint64_t strtab = 0, strsz = 0;
  std::vector<std::uint64_t> needed;
  for (std::uint64_t at = dyn->p_offset; at + sizeof(Elf64_Dyn) <= dyn->p_offset + dyn->p_filesz; at += sizeof(Elf64_Dyn)) {
    Elf64_Dyn d;
    std::memcpy(&d, b.data() + at, sizeof d);
    if (d.d_tag == DT_NULL) break;
    if (d.d_tag == DT_NEEDED) needed.push_back(d.d_un.d_val);
    if (d.d_tag == DT_STRTAB) strtab = d.d_un.d_ptr;
    if (d.d_tag == DT_STRSZ) strsz = d.d_un.d_val;
  }
  std::uint64_t off = 0;
  bool found = false;
  for (const Elf64_Phdr& p : loads)
    if (strtab >= p.p_vaddr && strtab < p.p_vaddr + p.p_filesz) off = strtab - p.p_vaddr + p.p_offset, found = true;
  if (!found || off + strsz > b.size()) throw bad("string table");
  std::vector<std::string> out;
  for (std::uint64_t n : needed) {
    if (n >= strsz) throw bad("DT_NEEDED");
    const char* s = b.data() + off + n;
    out.emplace_back(s, strnlen(s, static_cast<std::size_t>(strsz - n)));
  }
  return out;
}

// `file` without its debug sections, written to `out` by objcopy (binutils) when it is on PATH: a
// build's libraries carry ten times their code in DWARF. Otherwise, or when objcopy fails, `file`.
fs::path withoutDebugInfo(const fs::path& file, const fs::path& out) {
  std::string a0 = "objcopy", a1 = "--strip-debug", a2 = file.string(), a3 = out.string();
  char* argv[] = {a0.data(), a1.data(), a2.data(), a3.data(), nullptr};
  pid_t pid = 0;
  if (posix_spawnp(&pid, "objcopy", nullptr, nullptr, argv, ::environ) != 0) return file;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::error_code ec;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !fs::is_regular_file(out, ec)) return file;
  return out;
}

// The C and C++ runtime every process has: never bundled. Nor a sanitizer's runtime (an ASan
// build's libraries need it): it must be the process's own, loaded first, never a second copy.
bool isSystemRuntime(const std::string& soname) {
  static const char* kNames[] = {"ld-linux", "libc.so", "libm.so", "libdl.so", "libpthread.so", "librt.so",
                                 "libresolv.so", "libutil.so", "libmvec.so", "libanl.so", "libstdc++.so",
                                 "libgcc_s.so", "linux-vdso", "libasan.so", "libubsan.so", "liblsan.so",
                                 "libtsan.so"};
  for (const char* n : kNames)
    if (soname.rfind(n, 0) == 0) return true;
  return false;
}

fs::path loadedPath(void* handle, const std::string& name) {
  link_map* lm = nullptr;
  if (dlinfo(handle, RTLD_DI_LINKMAP, &lm) != 0 || !lm || !lm->l_name || !*lm->l_name)
    throw Error(ErrorCode::Fmu, {}, "cannot find the file of the loaded library " + name);
  return fs::path(lm->l_name);
}

// The folder of libsuperblock.so: the runtime and the loader are built and installed next to it.
fs::path engineLibDir() {
  Dl_info info{};
  if (!dladdr(reinterpret_cast<void*>(&jsonHash), &info) || !info.dli_fname)
    throw Error(ErrorCode::Fmu, {}, "cannot find the engine library's folder (dladdr)");
  return fs::canonical(fs::path(info.dli_fname)).parent_path();
}

std::string xmlDocument(const std::function<void(QXmlStreamWriter&)>& body) {
  QString text;
  QXmlStreamWriter w(&text);
  w.setAutoFormatting(true);
  w.setAutoFormattingIndent(2);
  w.writeStartDocument();
  body(w);
  w.writeEndDocument();
  return text.toStdString();
}

QString q(const std::string& s) { return QString::fromStdString(s); }

std::string newToken() {
  std::random_device rd;
  char b[64];
  std::snprintf(b, sizeof b, "{%08x-%04x-%04x-%04x-%04x%08x}", rd(), rd() & 0xffff, (rd() & 0x0fff) | 0x4000,
                (rd() & 0x3fff) | 0x8000, rd() & 0xffff, rd());
  return b;
}

// The diagram's own files: every diagram file it reads (sub-diagrams, bases it extends) and every
// data file a Path parameter or a string variable names.
void collectFiles(const DiagramNode& d, std::set<fs::path>& files) {
  const auto add = [&](const fs::path& p) {
    std::error_code ec;
    if (p.empty() || !fs::is_regular_file(p, ec)) return;
    files.insert(fs::weakly_canonical(fs::absolute(p)));
  };
  add(d.file);
  for (const auto& [name, v] : d.variables)
    if (v.is_string && !v.text.empty()) add(fs::path(v.text).is_absolute() ? fs::path(v.text) : v.base_dir / v.text);
  for (const BlockNode& b : d.blocks) {
    for (const auto& [name, v] : b.params.all())
      if (v.kind == ParamKind::Path && !v.text.empty()) add(v.text);
    if (b.sub) collectFiles(*b.sub, files);
  }
}

// Bases named by "extends", followed from each diagram file (the loaded tree does not keep them).
void collectBases(std::set<fs::path>& files) {
  std::vector<fs::path> todo(files.begin(), files.end());
  while (!todo.empty()) {
    const fs::path f = todo.back();
    todo.pop_back();
    if (f.extension() != ".json") continue;
    const nlohmann::json doc = nlohmann::json::parse(readFile(f, std::uintmax_t{64} << 20), nullptr, false);
    if (!doc.is_object() || !doc.contains("extends") || !doc["extends"].is_string()) continue;
    const fs::path base = fs::weakly_canonical(f.parent_path() / doc["extends"].get<std::string>());
    if (files.insert(base).second) todo.push_back(base);
  }
}

// The deepest folder holding every file.
fs::path commonRoot(const std::set<fs::path>& files) {
  fs::path root = files.begin()->parent_path();
  for (const fs::path& f : files) {
    while (!root.empty() && root != root.root_path()) {
      const auto [a, b] = std::mismatch(root.begin(), root.end(), f.begin(), f.end());
      if (a == root.end()) break;
      root = root.parent_path();
    }
  }
  return root;
}

// Docs of the top diagram's variables, as written ({"value": ..., "doc": ...}).
std::map<std::string, std::string> variableDocs(const fs::path& file) {
  std::map<std::string, std::string> docs;
  const nlohmann::json doc = nlohmann::json::parse(readFile(file, std::uintmax_t{64} << 20), nullptr, false);
  if (!doc.is_object() || !doc.contains("variables") || !doc["variables"].is_object()) return docs;
  for (const auto& [k, v] : doc["variables"].items())
    if (v.is_object() && v.contains("doc") && v["doc"].is_string()) docs[k] = v["doc"].get<std::string>();
  return docs;
}

struct Port {
  std::string id;  // the root Inport/Outport
  int width = 1;
};

struct FmiVar {
  std::string name, causality, description, unit;
  std::string target;      // port id or diagram variable
  int width = 1;           // values of this value reference (FMI 3 arrays: the port's width)
  int element = 0;         // FMI 2 scalars of a vector port: its element
  int port_width = 1;
  std::vector<double> start;
  int port = -1;           // index into rootInports() / rootOutports()
};

// For each root Outport (in rootOutports() order), the root Inports (indices into rootInports())
// its value depends on within the same instant: a path of feedthrough from one to the other.
std::vector<std::vector<int>> directDependencies(const Model& m) {
  const std::size_t nsig = m.signalList().size();
  std::vector<std::vector<std::pair<int, int>>> readers(nsig);  // signal -> (block, input)
  for (std::size_t b = 0; b < m.blocks().size(); ++b)
    for (std::size_t i = 0; i < m.blocks()[b].inputs.size(); ++i)
      readers[static_cast<std::size_t>(m.blocks()[b].inputs[i])].emplace_back(static_cast<int>(b), static_cast<int>(i));
  std::vector<std::vector<int>> deps(m.rootOutports().size());
  for (std::size_t k = 0; k < m.rootInports().size(); ++k) {
    std::vector<char> reached(nsig, 0);
    std::vector<int> todo = {m.blocks()[static_cast<std::size_t>(m.rootInports()[k])].outputs[0]};
    reached[static_cast<std::size_t>(todo[0])] = 1;
    while (!todo.empty()) {
      const int sig = todo.back();
      todo.pop_back();
      for (const auto& [b, i] : readers[static_cast<std::size_t>(sig)]) {
        const ModelBlock& mb = m.blocks()[static_cast<std::size_t>(b)];
        for (std::size_t o = 0; o < mb.outputs.size(); ++o) {
          const auto next = static_cast<std::size_t>(mb.outputs[o]);
          if (reached[next] || !mb.block->feedthrough(i, static_cast<int>(o))) continue;
          reached[next] = 1;
          todo.push_back(mb.outputs[o]);
        }
      }
    }
    for (std::size_t j = 0; j < m.rootOutports().size(); ++j) {
      const ModelBlock& out = m.blocks()[static_cast<std::size_t>(m.rootOutports()[j])];
      if (reached[static_cast<std::size_t>(out.inputs[0])]) deps[j].push_back(static_cast<int>(k));
    }
  }
  return deps;
}

}  // namespace

std::string modelIdentifier(const fs::path& out) {
  std::string id = out.stem().string();
  for (char& c : id)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') c = '_';
  if (id.empty() || std::isdigit(static_cast<unsigned char>(id[0]))) id = "_" + id;
  return id;
}

std::vector<std::pair<std::string, fs::path>> bundledLibraries(const std::vector<fs::path>& roots) {
  std::vector<std::pair<std::string, fs::path>> order;
  std::set<std::string> seen;
  // Depth first, a library after everything it needs.
  std::function<void(const std::string&, const fs::path&)> visit = [&](const std::string& name, const fs::path& file) {
    for (const std::string& dep : neededOf(file)) {
      if (isSystemRuntime(dep) || !seen.insert(dep).second) continue;
      void* h = dlopen(dep.c_str(), RTLD_LAZY | RTLD_NOLOAD);
      if (!h) throw Error(ErrorCode::Fmu, {}, file.string() + " needs " + dep + ", which is not loaded: " + dlerror());
      const fs::path path = fs::canonical(loadedPath(h, dep));
      dlclose(h);
      visit(dep, path);
    }
    if (!name.empty()) order.emplace_back(name, file);
  };
  for (const fs::path& r : roots) {
    void* h = dlopen(r.c_str(), RTLD_LAZY | RTLD_LOCAL);
    if (!h) throw Error(ErrorCode::Fmu, {}, "cannot load " + r.string() + ": " + dlerror());
    visit("", r);
  }
  return order;
}

ExportReport exportFmu(const fs::path& diagram, const fs::path& out, const Registry& registry,
                       const ExportOptions& options) {
  if (options.fmi != 2 && options.fmi != 3)
    throw Error(ErrorCode::Usage, {}, "--fmi expects 3 or 2, got " + std::to_string(options.fmi));
  if (out.extension() != ".fmu") throw Error(ErrorCode::Usage, {}, "--out " + out.string() + ": expected a NAME.fmu file");
  LoadOptions load;
  load.set = options.set;
  const DiagramNode d = loadDiagram(diagram, registry, load);
  const std::unique_ptr<Model> m = compile(d, registry);
  const bool v3 = options.fmi == 3;
  ExportReport report;
  report.fmu = out;
  report.model_identifier = modelIdentifier(out);
  const std::string& id = report.model_identifier;
  const std::string platform = v3 ? "x86_64-linux" : "linux64";

  // ---- variables: time (FMI 3), outputs, inputs, parameters ----
  std::vector<FmiVar> vars;
  if (v3) vars.push_back({"time", "independent", "simulation time", "s", "", 1, 0, 1, {}});
  const auto ports = [&](const std::vector<int>& blocks, bool input) {
    for (std::size_t pi = 0; pi < blocks.size(); ++pi) {
      const int b = blocks[pi];
      const ModelBlock& mb = m->blocks()[static_cast<std::size_t>(b)];
      const ModelSignal& sig = m->signal(input ? mb.outputs[0] : mb.inputs[0]);
      const std::string causality = input ? "input" : "output";
      if (v3 || sig.width == 1) {
        vars.push_back({mb.path, causality, "", "", mb.path, sig.width, 0, sig.width, std::vector<double>(sig.width, 0.0),
                        static_cast<int>(pi)});
      } else {
        for (int e = 0; e < sig.width; ++e)  // FMI 2: scalars name[1] .. name[n], as Modelica tools name them
          vars.push_back({mb.path + "[" + std::to_string(e + 1) + "]", causality, "", "", mb.path, 1, e, sig.width, {0.0},
                          static_cast<int>(pi)});
      }
      (input ? report.inputs : report.outputs).push_back(mb.path);
    }
  };
  ports(m->rootOutports(), false);
  ports(m->rootInports(), true);
  const std::map<std::string, std::string> docs = variableDocs(d.file);
  for (const auto& [name, v] : d.variables) {
    if (v.is_string) {
      report.left_out.push_back(name + " (a string)");
      continue;
    }
    if (v.number.size() != 1) {
      report.left_out.push_back(name + " (a vector or matrix)");
      continue;
    }
    const auto doc = docs.find(name);
    vars.push_back({name, "parameter", doc == docs.end() ? "" : doc->second,
                    v.unit.find(',') == std::string::npos ? v.unit : "", name, 1, 0, 1, {v.number(0, 0)}});
    report.parameters.push_back(name);
  }

  // ---- files: the diagram's, the runtime, the plugins and what they need ----
  std::set<fs::path> files;
  collectFiles(d, files);
  collectBases(files);
  if (files.size() > kMaxResourceFiles)
    throw Error(ErrorCode::Usage, {}, diagram.string() + ": more than " + std::to_string(kMaxResourceFiles) + " files to bundle");
  std::uintmax_t resource_bytes = 0;
  for (const fs::path& f : files) resource_bytes += fs::file_size(f);
  if (resource_bytes > kMaxResourceBytes)
    throw Error(ErrorCode::Usage, {}, diagram.string() + ": its files are larger than 1 GiB in all");
  const fs::path root = commonRoot(files);
  const fs::path top = fs::weakly_canonical(fs::absolute(d.file));

  const fs::path libdir = engineLibDir();
  const fs::path runtime = libdir / "libsuperblock_fmu_runtime.so";
  const fs::path loader = libdir / "libsuperblock_fmu_loader.so";
  for (const fs::path& f : {runtime, loader})
    if (!fs::is_regular_file(f)) throw Error(ErrorCode::Fmu, {}, f.string() + ": the FMU runtime is not built or installed");
  std::set<std::string> plugin_names;
  for (const ModelBlock& b : m->blocks())
    if (b.plugin != "builtin") plugin_names.insert(b.plugin);
  std::vector<fs::path> plugin_files;
  for (const PluginInfo& p : registry.plugins())
    if (plugin_names.count(p.name) && !p.file.empty()) plugin_files.push_back(fs::canonical(p.file));
  std::vector<fs::path> roots = plugin_files;
  roots.push_back(runtime);
  const auto libs = bundledLibraries(roots);

  // ---- generated files, in a private folder of this process ----
  std::string why;
  const fs::path tmp = cache::makeProcessDir("superblock-export-", why);
  if (tmp.empty()) throw Error(ErrorCode::Io, {}, "no private temporary folder for the export: " + why);
  const auto writeText = [&](const std::string& name, const std::string& text) {
    const fs::path p = tmp / name;
    std::ofstream o(p, std::ios::binary);
    o << text;
    if (!o) throw Error(ErrorCode::Io, {}, p.string() + ": cannot be written");
    return p;
  };

  const std::string token = newToken();
  const std::vector<std::vector<int>> deps = directDependencies(*m);
  const double h = m->baseStep();
  const double t_final = static_cast<double>(m->finalTick()) * h;
  std::set<std::string> units;
  for (const FmiVar& v : vars)
    if (!v.unit.empty()) units.insert(v.unit);

  const std::string xml = xmlDocument([&](QXmlStreamWriter& w) {
    w.writeStartElement("fmiModelDescription");
    w.writeAttribute("fmiVersion", v3 ? "3.0" : "2.0");
    w.writeAttribute("modelName", q(d.name.empty() ? diagram.stem().string() : d.name));
    w.writeAttribute(v3 ? "instantiationToken" : "guid", q(token));
    w.writeAttribute("generationTool", q(std::string("Superblock ") + kEngineVersion));
    w.writeAttribute("variableNamingConvention", "structured");
    if (!v3) w.writeAttribute("numberOfEventIndicators", "0");
    w.writeStartElement("CoSimulation");
    w.writeAttribute("modelIdentifier", q(id));
    w.writeAttribute("canHandleVariableCommunicationStepSize", "true");
    w.writeAttribute("canGetAndSetFMUState", "false");
    w.writeAttribute("canSerializeFMUState", "false");
    if (v3) w.writeAttribute("fixedInternalStepSize", q(num(h)));
    w.writeEndElement();
    if (!units.empty()) {
      w.writeStartElement("UnitDefinitions");
      for (const std::string& u : units) {
        w.writeStartElement("Unit");
        w.writeAttribute("name", q(u));
        w.writeEndElement();
      }
      w.writeEndElement();
    }
    w.writeStartElement("DefaultExperiment");
    w.writeAttribute("startTime", "0");
    w.writeAttribute("stopTime", q(num(t_final)));
    w.writeAttribute("stepSize", q(num(h)));
    w.writeEndElement();
    w.writeStartElement("ModelVariables");
    for (std::size_t vr = 0; vr < vars.size(); ++vr) {
      const FmiVar& v = vars[vr];
      const bool param = v.causality == "parameter";
      const bool has_start = param || v.causality == "input";
      std::string start;
      for (std::size_t k = 0; k < v.start.size(); ++k) start += (k ? " " : "") + num(v.start[k]);
      w.writeStartElement(v3 ? "Float64" : "ScalarVariable");
      w.writeAttribute("name", q(v.name));
      w.writeAttribute("valueReference", q(std::to_string(vr)));
      if (!v.description.empty()) w.writeAttribute("description", q(v.description));
      w.writeAttribute("causality", q(v.causality));
      w.writeAttribute("variability", param ? "fixed" : "continuous");
      if (v3) {
        if (!v.unit.empty()) w.writeAttribute("unit", q(v.unit));
        if (has_start) w.writeAttribute("start", q(start));
        if (v.width > 1) {
          w.writeStartElement("Dimension");
          w.writeAttribute("start", q(std::to_string(v.width)));
          w.writeEndElement();
        }
      } else {
        if (param) w.writeAttribute("initial", "exact");
        w.writeStartElement("Real");
        if (!v.unit.empty()) w.writeAttribute("unit", q(v.unit));
        if (has_start) w.writeAttribute("start", q(start));
        w.writeEndElement();
      }
      w.writeEndElement();
    }
    w.writeEndElement();
    // Dependencies: the inputs an output depends on within the instant (structural feedthrough);
    // an importer breaks algebraic loops at the others.
    const auto dependencies = [&](const FmiVar& out) {
      std::string list;
      for (std::size_t vr = 0; vr < vars.size(); ++vr) {
        if (vars[vr].causality != "input") continue;
        const auto& d = deps[static_cast<std::size_t>(out.port)];
        if (std::find(d.begin(), d.end(), vars[vr].port) == d.end()) continue;
        list += (list.empty() ? "" : " ") + std::to_string(v3 ? vr : vr + 1);
      }
      return list;
    };
    w.writeStartElement("ModelStructure");
    if (v3) {
      for (const char* kind : {"Output", "InitialUnknown"})
        for (std::size_t vr = 0; vr < vars.size(); ++vr)
          if (vars[vr].causality == "output") {
            w.writeStartElement(kind);
            w.writeAttribute("valueReference", q(std::to_string(vr)));
            w.writeAttribute("dependencies", q(dependencies(vars[vr])));
            w.writeEndElement();
          }
    } else {
      for (const char* kind : {"Outputs", "InitialUnknowns"}) {
        w.writeStartElement(kind);
        for (std::size_t vr = 0; vr < vars.size(); ++vr)
          if (vars[vr].causality == "output") {
            w.writeStartElement("Unknown");
            w.writeAttribute("index", q(std::to_string(vr + 1)));  // 1-based, in ModelVariables order
            w.writeAttribute("dependencies", q(dependencies(vars[vr])));
            w.writeEndElement();
          }
        w.writeEndElement();
      }
    }
    w.writeEndElement();
    w.writeEndElement();
  });

  nlohmann::json config = {{"format", "superblock-fmu/1"},
                           {"fmi", options.fmi},
                           {"model_identifier", id},
                           {"platform", platform},
                           {"instantiation_token", token},
                           {"diagram", ("diagram" / top.lexically_relative(root)).generic_string()},
                           {"set", options.set},
                           {"step", h},
                           {"variables", nlohmann::json::array()}};
  for (std::size_t vr = 0; vr < vars.size(); ++vr) {
    const FmiVar& v = vars[vr];
    nlohmann::json j = {{"vr", vr}, {"name", v.name}, {"width", v.width}};
    j["kind"] = v.causality == "independent" ? "time" : v.causality;
    if (!v.target.empty()) j["target"] = v.target;
    if (v.causality == "input" || v.causality == "output") j["element"] = v.element, j["port_width"] = v.port_width;
    if (!v.start.empty()) j["start"] = v.start;
    config["variables"].push_back(std::move(j));
  }

  std::string manifest;
  for (const auto& [name, file] : libs) manifest += name + "\n";
  manifest += runtime.filename().string() + "\n";

  std::vector<std::pair<std::string, fs::path>> entries;
  entries.emplace_back("modelDescription.xml", writeText("modelDescription.xml", xml));
  entries.emplace_back("resources/superblock/fmu.json", writeText("fmu.json", config.dump(2) + "\n"));
  for (const fs::path& f : files) entries.emplace_back(("resources/diagram" / f.lexically_relative(root)).generic_string(), f);
  const std::string bin = "binaries/" + platform + "/";
  entries.emplace_back(bin + id + ".so", loader);
  entries.emplace_back(bin + id + "/manifest.txt", writeText("manifest.txt", manifest));
  fs::create_directories(tmp / "strip" / "plugins");
  const auto lean = [&](const fs::path& file, const std::string& name) { return withoutDebugInfo(file, tmp / "strip" / name); };
  for (const auto& [name, file] : libs) {
    entries.emplace_back(bin + id + "/" + name, lean(file, name));
    report.libraries.push_back(name);
  }
  entries.emplace_back(bin + id + "/" + runtime.filename().string(), lean(runtime, runtime.filename().string()));
  report.libraries.push_back(runtime.filename().string());
  for (const fs::path& p : plugin_files) {
    entries.emplace_back(bin + id + "/plugins/" + p.filename().string(), lean(p, "plugins/" + p.filename().string()));
    report.plugins.push_back(p.filename().string());
  }
  fmi::writeZip(out, entries);
  report.bytes = fs::file_size(out);
  return report;
}

}  // namespace superblock::fmu
