// The FMU runtime of an exported diagram (libsuperblock_fmu_runtime.so, bundled in the FMU and
// loaded by its thin binary, loader.c): the FMI 3 and FMI 2 co-simulation functions over one
// Instance, which runs the diagram in resources/ with the engine's stepping form (Simulation).
//
// Call order (either standard): instantiate (reads resources/superblock/fmu.json, loads the
// bundled plugins), set parameters and inputs, enter initialization (loads the diagram with the
// parameters set as --set and t_final = stopTime, compiles, Simulation::start()), exit
// initialization, then per communication step: set inputs, get outputs, doStep; terminate, free.
// Outputs are computed when first read at a communication point (or by the next doStep), so that
// inputs set before reading them are seen, as a source sampled at that point is in `superblock run`.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdarg>
#include <functional>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cache/private_dir.hpp"
#include "load/simulation.hpp"
#include "superblock/host/diagram.hpp"
#include "superblock/host/engine.hpp"
#include "superblock/host/model.hpp"
#include "superblock/host/plugin_loader.hpp"
#include "superblock/host/registry.hpp"
#include "superblock/host/simulation.hpp"

#define SUPERBLOCK_FMI2_DECLARE_FUNCTIONS
#define SUPERBLOCK_FMI3_DECLARE_FUNCTIONS
#include "superblock/fmi/fmi2.h"
#include "superblock/fmi/fmi3.h"

namespace fs = std::filesystem;

namespace superblock::fmu {
namespace {

constexpr std::uint64_t kMaxConfigBytes = 16u << 20;

// Status of either standard: OK, Warning, Discard, Error, Fatal have the same values in both.
enum class Status { Ok = 0, Warning = 1, Discard = 2, Error = 3, Fatal = 4 };

struct Var {
  enum class Kind { Time, Input, Output, Parameter } kind = Kind::Time;
  std::string name;     // the FMI variable
  std::string target;   // the root Inport/Outport id, or the diagram variable
  int width = 1;        // elements this value reference carries
  int element = 0;      // first element of the port (FMI 2 scalars of a vector port)
  int port_width = 1;   // the port's width in the exported diagram
  std::size_t offset = 0;  // in the signal buffer, once compiled
  std::vector<double> value;  // parameters and inputs: the value set (or the start)
  bool set = false;           // parameter: set by the importer (then passed as --set)
};

class Instance {
 public:
  using Log = std::function<void(Status, const std::string&)>;

  Instance(std::string name, const std::string& token, fs::path resources, int fmi, Log log)
      : name_(std::move(name)), resources_(std::move(resources)), log_(std::move(log)) {
    const fs::path file = resources_ / "superblock" / "fmu.json";
    std::error_code ec;
    const auto size = fs::file_size(file, ec);
    if (ec || size > kMaxConfigBytes)
      throw Error(ErrorCode::Fmu, {}, file.string() + ": missing or larger than 16 MiB");
    std::ifstream in(file, std::ios::binary);
    config_ = nlohmann::json::parse(in, nullptr, false);
    if (config_.is_discarded() || !config_.is_object())
      throw Error(ErrorCode::Fmu, {}, file.string() + ": not the JSON written by superblock export-fmu");
    if (config_.value("fmi", 0) != fmi)
      throw Error(ErrorCode::Fmu, {}, "this FMU was exported for FMI " + std::to_string(config_.value("fmi", 0)) +
                                          ", instantiated through FMI " + std::to_string(fmi));
    if (token != config_.value("instantiation_token", std::string()))
      throw Error(ErrorCode::Fmu, {}, "instantiation token '" + token + "' is not this FMU's ('" +
                                          config_.value("instantiation_token", std::string()) + "')");
    step_ = config_.at("step").get<double>();
    for (const auto& v : config_.at("variables")) {
      Var var;
      const std::string kind = v.at("kind");
      var.kind = kind == "input"       ? Var::Kind::Input
                 : kind == "output"    ? Var::Kind::Output
                 : kind == "parameter" ? Var::Kind::Parameter
                                       : Var::Kind::Time;
      var.name = v.value("name", std::string());
      var.target = v.value("target", std::string());
      var.width = v.value("width", 1);
      var.element = v.value("element", 0);
      var.port_width = v.value("port_width", var.width);
      var.value = v.value("start", std::vector<double>(static_cast<std::size_t>(var.width), 0.0));
      if (var.width < 1 || var.value.size() != static_cast<std::size_t>(var.width))
        throw Error(ErrorCode::Fmu, {}, file.string() + ": variable '" + var.name + "' has a bad width or start");
      const std::size_t vr = v.at("vr").get<std::size_t>();
      if (vr != vars_.size()) throw Error(ErrorCode::Fmu, {}, file.string() + ": value references are not 0, 1, 2, ...");
      vars_.push_back(std::move(var));
    }
    start_values_ = vars_;
    // The plugins the diagram uses, bundled next to the runtime (the loader checked the folder
    // it loaded from; this one is checked here, as every folder code is loaded from).
    const fs::path plugins = resources_.parent_path() / "binaries" / config_.at("platform").get<std::string>() /
                             config_.at("model_identifier").get<std::string>() / "plugins";
    if (fs::exists(plugins)) {
      if (const std::string why = cache::whyNotPrivateDir(plugins); !why.empty())
        throw Error(ErrorCode::Fmu, {}, plugins.string() + ": " + why + "; its plugins are not loaded");
      loadPlugins(registry_, {plugins});
      for (const PluginFailure& f : registry_.failures()) log(Status::Warning, "plugin not loaded: " + f.file + ": " + f.message);
    }
  }

  void log(Status s, const std::string& message) const {
    if (log_) log_(s, message);
  }

  // Start, stop: the experiment; the diagram is loaded and compiled here, with the parameters
  // (after a reset with the same parameters and stop time, the compiled model is run again).
  void enterInitialization(double start, bool stop_defined, double stop) {
    if (sim_) throw Error(ErrorCode::Usage, {}, "already initialized (reset first)");
    if (start != 0.0)
      throw Error(ErrorCode::Usage, {}, "start time " + num(start) + " s: a Superblock FMU starts at t = 0");
    LoadOptions options;
    const nlohmann::json set = config_.value("set", nlohmann::json::object());  // items() of a temporary would dangle
    for (const auto& [k, v] : set.items()) options.set[k] = v.get<std::string>();
    for (const Var& v : vars_)
      if (v.kind == Var::Kind::Parameter && v.set) options.set[v.target] = num(v.value[0]);
    if (stop_defined) {
      if (!(stop > 0.0)) throw Error(ErrorCode::Usage, {}, "stop time " + num(stop) + " s must be after the start");
      options.t_final = stop;
    }
    if (!model_ || options.set != compiled_set_ || options.t_final != compiled_t_final_) {
      model_.reset();
      diagram_ = std::make_unique<DiagramNode>(loadDiagram(resources_ / config_.at("diagram").get<std::string>(), registry_, options));
      model_ = compile(*diagram_, registry_);
      compiled_set_ = options.set;
      compiled_t_final_ = options.t_final;
    }
    if (model_->baseStep() != step_)
      throw Error(ErrorCode::Usage, {}, "the parameters changed the base step from " + num(step_) + " s to " +
                                            num(model_->baseStep()) + " s");
    for (Var& v : vars_) {
      if (v.kind != Var::Kind::Input && v.kind != Var::Kind::Output) continue;
      const int b = model_->findBlock(v.target);
      const auto& roots = v.kind == Var::Kind::Input ? model_->rootInports() : model_->rootOutports();
      if (b < 0 || std::find(roots.begin(), roots.end(), b) == roots.end())
        throw Error(ErrorCode::Internal, {}, "the diagram has no root port '" + v.target + "'");
      const ModelBlock& mb = model_->blocks()[static_cast<std::size_t>(b)];
      const ModelSignal& sig = model_->signal(v.kind == Var::Kind::Input ? mb.outputs[0] : mb.inputs[0]);
      if (sig.width != v.port_width)
        throw Error(ErrorCode::Usage, {}, "port '" + v.target + "' is " + std::to_string(sig.width) +
                                              " wide with these parameters, exported " + std::to_string(v.port_width) +
                                              " wide");
      v.offset = sig.offset + static_cast<std::size_t>(v.element);
    }
    sim_ = std::make_unique<Simulation>(*model_, SimulationOptions{false});
    if (!sim_->start()) throw *sim_->error();
    writeInputs();
    fresh_ = false;
  }

  void exitInitialization() {
    if (!sim_) throw Error(ErrorCode::Usage, {}, "exit initialization mode before entering it");
    stepping_ = true;
  }

  // Values of `vr` into out, `n` values in all; every value reference must be a Float64.
  void get(const std::uint32_t* vr, std::size_t nvr, double* out, std::size_t n) {
    std::size_t k = 0;
    bool outputs_read = false;
    for (std::size_t i = 0; i < nvr; ++i) {
      const Var& v = var(vr[i]);
      if (k + static_cast<std::size_t>(v.width) > n) throw Error(ErrorCode::Usage, {}, "more values than nValues");
      if (v.kind == Var::Kind::Output && !outputs_read) {
        if (!sim_) throw Error(ErrorCode::Usage, {}, "outputs are known after entering initialization mode");
        outputs();
        outputs_read = true;
      }
      for (int e = 0; e < v.width; ++e, ++k) {
        switch (v.kind) {
          case Var::Kind::Time: out[k] = sim_ ? sim_->time() : 0.0; break;
          case Var::Kind::Output: out[k] = model_->signalBuffer()[v.offset + static_cast<std::size_t>(e)]; break;
          default: out[k] = v.value[static_cast<std::size_t>(e)]; break;
        }
      }
    }
    if (k != n) throw Error(ErrorCode::Usage, {}, "nValues " + std::to_string(n) + " is not the " + std::to_string(k) + " values of these variables");
  }

  void set(const std::uint32_t* vr, std::size_t nvr, const double* in, std::size_t n) {
    std::size_t k = 0;
    for (std::size_t i = 0; i < nvr; ++i) {
      Var& v = var(vr[i]);
      if (k + static_cast<std::size_t>(v.width) > n) throw Error(ErrorCode::Usage, {}, "fewer values than the variables take");
      if (v.kind == Var::Kind::Parameter && sim_)
        throw Error(ErrorCode::Usage, {}, "parameter '" + v.name + "' is fixed: set it before entering initialization mode");
      if (v.kind != Var::Kind::Parameter && v.kind != Var::Kind::Input)
        throw Error(ErrorCode::Usage, {}, "'" + v.name + "' is not an input or parameter");
      for (int e = 0; e < v.width; ++e, ++k) {
        if (!std::isfinite(in[k])) throw Error(ErrorCode::Usage, {}, "value of '" + v.name + "' is not finite");
        v.value[static_cast<std::size_t>(e)] = in[k];
      }
      v.set = true;
      if (v.kind == Var::Kind::Input) inputs_changed_ = true;
    }
    if (k != n) throw Error(ErrorCode::Usage, {}, "nValues " + std::to_string(n) + " is not the " + std::to_string(k) + " values of these variables");
    if (sim_) writeInputs();
  }

  // Returns false when the run stopped (a block's StopSimulation): terminateSimulation.
  bool doStep(double t, double h) {
    if (!stepping_) throw Error(ErrorCode::Usage, {}, "doStep before exiting initialization mode");
    const double now = sim_->time();
    if (std::abs(t - now) > 1e-9 * std::max(1.0, std::abs(now)))
      throw Error(ErrorCode::Usage, {}, "currentCommunicationPoint " + num(t) + " s is not the FMU's time " + num(now) + " s");
    const std::optional<double> k = detail::stepsOf(h, step_);
    if (!k || *k < 1.0)
      throw Error(ErrorCode::Usage, {}, "communication step " + num(h) + " s is not a positive integer multiple of the diagram's base step " +
                                            num(step_) + " s");
    const std::int64_t target = sim_->tick() + static_cast<std::int64_t>(*k);
    if (target > model_->finalTick())
      throw Error(ErrorCode::Usage, {}, "a step to " + num(static_cast<double>(target) * step_) +
                                            " s goes past the stop time " + num(static_cast<double>(model_->finalTick()) * step_) + " s");
    if (fresh_ && inputs_changed_ && !sim_->recomputeOutputs()) failed();
    inputs_changed_ = false;
    const bool on = sim_->advanceTo(target);
    fresh_ = false;
    if (!on) {
      if (sim_->error()) failed();
      return false;
    }
    return true;
  }

  void terminate() {
    if (!sim_) return;
    RunResult r = sim_->finish();
    sim_.reset();
    stepping_ = false;
    if (r.error) log(Status::Warning, r.error->what());
  }

  void reset() {
    sim_.reset();  // the compiled model is kept for the next initialization
    vars_ = start_values_;
    stepping_ = false;
    fresh_ = false;
    inputs_changed_ = false;
  }

  const std::string& name() const { return name_; }

 private:
  static std::string num(double x) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", x);
    return b;
  }
  Var& var(std::uint32_t vr) {
    if (vr >= vars_.size()) throw Error(ErrorCode::Usage, {}, "unknown value reference " + std::to_string(vr));
    return vars_[vr];
  }
  void writeInputs() {
    std::vector<double>& s = model_->signalBuffer();
    for (const Var& v : vars_)
      if (v.kind == Var::Kind::Input)
        for (int e = 0; e < v.width; ++e) s[v.offset + static_cast<std::size_t>(e)] = v.value[static_cast<std::size_t>(e)];
  }
  // The outputs at the present communication point: computed once, again after new inputs.
  void outputs() {
    if (!sim_) throw Error(ErrorCode::Usage, {}, "the FMU was terminated");
    if (!fresh_) {
      if (!sim_->outputs() && sim_->error()) failed();
      fresh_ = true;
      inputs_changed_ = false;
    } else if (inputs_changed_) {
      if (!sim_->recomputeOutputs()) failed();
      inputs_changed_ = false;
    }
  }
  [[noreturn]] void failed() {
    stepping_ = false;
    throw *sim_->error();
  }

  std::string name_;
  fs::path resources_;
  Log log_;
  nlohmann::json config_;
  double step_ = 0.0;
  std::vector<Var> vars_, start_values_;
  Registry registry_;
  std::unique_ptr<DiagramNode> diagram_;
  std::unique_ptr<Model> model_;
  std::map<std::string, std::string> compiled_set_;
  std::optional<double> compiled_t_final_;
  std::unique_ptr<Simulation> sim_;
  bool stepping_ = false;
  bool fresh_ = false;           // the outputs of the present communication point are computed
  bool inputs_changed_ = false;  // inputs set since
};

// Runs `f`, turning an exception into a log message and an error status.
template <class F>
Status guarded(Instance* inst, F&& f) {
  if (!inst) return Status::Error;
  try {
    f();
    return Status::Ok;
  } catch (const std::exception& e) {
    inst->log(Status::Error, e.what());
  } catch (...) {
    inst->log(Status::Error, "unknown exception");
  }
  return Status::Error;
}

// FMI 3 resourcePath is a folder path; FMI 2 fmuResourceLocation a file: URI.
fs::path resourcesFromUri(const std::string& uri) {
  std::string p = uri;
  if (p.rfind("file://", 0) == 0) {
    p = p.substr(7);
    if (p.rfind("localhost/", 0) == 0) p = p.substr(9);
  } else if (p.rfind("file:", 0) == 0) {
    p = p.substr(5);
  }
  std::string out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i] == '%' && i + 2 < p.size() && std::isxdigit(static_cast<unsigned char>(p[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(p[i + 2]))) {
      out += static_cast<char>(std::stoi(p.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += p[i];
    }
  }
  return fs::path(out);
}

fs::path withoutTrailingSlash(std::string p) {
  while (p.size() > 1 && p.back() == '/') p.pop_back();
  return fs::path(p);
}

struct Fmi3 {
  Instance* inst;
  fmi3InstanceEnvironment env;
  fmi3LogMessageCallback log;
};

struct Fmi2 {
  Instance* inst;
  fmi2CallbackFunctions cb;
  std::string name;
  // fmi2SetupExperiment's, until fmi2EnterInitializationMode.
  double start = 0.0, stop = 0.0;
  bool stop_defined = false;
  bool terminated = false;  // the last doStep ended the run (fmi2Terminated)
  double last_time = 0.0;   // fmi2LastSuccessfulTime
};

}  // namespace
}  // namespace superblock::fmu

using superblock::fmu::Fmi2;
using superblock::fmu::Fmi3;
using superblock::fmu::Instance;
using superblock::fmu::Status;

namespace {

Instance* inst3(fmi3Instance c) { return c ? static_cast<Fmi3*>(c)->inst : nullptr; }
Instance* inst2(fmi2Component c) { return c ? static_cast<Fmi2*>(c)->inst : nullptr; }
fmi3Status s3(Status s) { return static_cast<fmi3Status>(s); }
fmi2Status s2(Status s) { return static_cast<fmi2Status>(s); }

const char* category(Status s) {
  switch (s) {
    case Status::Ok: return "logStatusOK";
    case Status::Warning: return "logStatusWarning";
    case Status::Discard: return "logStatusDiscard";
    case Status::Error: return "logStatusError";
    case Status::Fatal: return "logStatusFatal";
  }
  return "logStatusError";
}

fmi3Status unsupported3(fmi3Instance c, const char* what) {
  if (Instance* i = inst3(c)) i->log(Status::Error, std::string(what) + " is not supported by a Superblock FMU");
  return fmi3Error;
}
fmi2Status unsupported2(fmi2Component c, const char* what) {
  if (Instance* i = inst2(c)) i->log(Status::Error, std::string(what) + " is not supported by a Superblock FMU");
  return fmi2Error;
}

}  // namespace

// ---------------- FMI 3 ----------------
extern "C" {

const char* fmi3GetVersion(void) { return fmi3Version; }

fmi3Status fmi3SetDebugLogging(fmi3Instance, fmi3Boolean, size_t, const fmi3String[]) { return fmi3OK; }

fmi3Instance fmi3InstantiateCoSimulation(fmi3String instanceName, fmi3String instantiationToken,
                                         fmi3String resourcePath, fmi3Boolean, fmi3Boolean, fmi3Boolean eventModeUsed,
                                         fmi3Boolean, const fmi3ValueReference[], size_t,
                                         fmi3InstanceEnvironment instanceEnvironment, fmi3LogMessageCallback logMessage,
                                         fmi3IntermediateUpdateCallback) {
  auto* box = new Fmi3{nullptr, instanceEnvironment, logMessage};
  const auto log = [box](Status s, const std::string& m) {
    if (box->log) box->log(box->env, s3(s), category(s), m.c_str());
  };
  try {
    if (eventModeUsed) throw superblock::Error(superblock::ErrorCode::Usage, {}, "event mode is not supported (eventModeUsed must be false)");
    if (!resourcePath) throw superblock::Error(superblock::ErrorCode::Usage, {}, "no resource path");
    box->inst = new Instance(instanceName ? instanceName : "", instantiationToken ? instantiationToken : "",
                             superblock::fmu::withoutTrailingSlash(resourcePath), 3, log);
    return box;
  } catch (const std::exception& e) {
    log(Status::Fatal, e.what());
  }
  delete box;
  return nullptr;
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean,
                                          fmi3InstanceEnvironment env, fmi3LogMessageCallback log) {
  if (log) log(env, fmi3Error, "logStatusError", "a Superblock FMU offers co-simulation only");
  return nullptr;
}

fmi3Instance fmi3InstantiateScheduledExecution(fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean,
                                               fmi3InstanceEnvironment env, fmi3LogMessageCallback log,
                                               fmi3ClockUpdateCallback, fmi3LockPreemptionCallback,
                                               fmi3UnlockPreemptionCallback) {
  if (log) log(env, fmi3Error, "logStatusError", "a Superblock FMU offers co-simulation only");
  return nullptr;
}

void fmi3FreeInstance(fmi3Instance c) {
  if (!c) return;
  auto* box = static_cast<Fmi3*>(c);
  delete box->inst;
  delete box;
}

fmi3Status fmi3EnterInitializationMode(fmi3Instance c, fmi3Boolean, fmi3Float64, fmi3Float64 start,
                                       fmi3Boolean stopDefined, fmi3Float64 stop) {
  Instance* i = inst3(c);
  return s3(guarded(i, [&] { i->enterInitialization(start, stopDefined, stop); }));
}
fmi3Status fmi3ExitInitializationMode(fmi3Instance c) {
  Instance* i = inst3(c);
  return s3(guarded(i, [&] { i->exitInitialization(); }));
}
fmi3Status fmi3EnterEventMode(fmi3Instance c) { return unsupported3(c, "event mode"); }
fmi3Status fmi3Terminate(fmi3Instance c) {
  Instance* i = inst3(c);
  return s3(guarded(i, [&] { i->terminate(); }));
}
fmi3Status fmi3Reset(fmi3Instance c) {
  Instance* i = inst3(c);
  return s3(guarded(i, [&] { i->reset(); }));
}

fmi3Status fmi3GetFloat64(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, fmi3Float64 v[], size_t nv) {
  Instance* i = inst3(c);
  return s3(guarded(i, [&] { i->get(vr, nvr, v, nv); }));
}
fmi3Status fmi3SetFloat64(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, const fmi3Float64 v[], size_t nv) {
  Instance* i = inst3(c);
  return s3(guarded(i, [&] { i->set(vr, nvr, v, nv); }));
}

// Every variable is a Float64: the other types have none (zero value references is no error).
#define NONE3(T)                                                                                          \
  fmi3Status fmi3Get##T(fmi3Instance c, const fmi3ValueReference[], size_t nvr, fmi3##T[], size_t) {      \
    return nvr == 0 ? fmi3OK : unsupported3(c, "fmi3Get" #T " (every variable is a Float64)");           \
  }                                                                                                       \
  fmi3Status fmi3Set##T(fmi3Instance c, const fmi3ValueReference[], size_t nvr, const fmi3##T[], size_t) { \
    return nvr == 0 ? fmi3OK : unsupported3(c, "fmi3Set" #T " (every variable is a Float64)");           \
  }
NONE3(Float32)
NONE3(Int8)
NONE3(UInt8)
NONE3(Int16)
NONE3(UInt16)
NONE3(Int32)
NONE3(UInt32)
NONE3(Int64)
NONE3(UInt64)
NONE3(Boolean)
NONE3(String)
#undef NONE3

fmi3Status fmi3GetBinary(fmi3Instance c, const fmi3ValueReference[], size_t nvr, size_t[], fmi3Binary[], size_t) {
  return nvr == 0 ? fmi3OK : unsupported3(c, "fmi3GetBinary");
}
fmi3Status fmi3SetBinary(fmi3Instance c, const fmi3ValueReference[], size_t nvr, const size_t[], const fmi3Binary[], size_t) {
  return nvr == 0 ? fmi3OK : unsupported3(c, "fmi3SetBinary");
}
fmi3Status fmi3GetClock(fmi3Instance c, const fmi3ValueReference[], size_t, fmi3Clock[]) { return unsupported3(c, "fmi3GetClock"); }
fmi3Status fmi3SetClock(fmi3Instance c, const fmi3ValueReference[], size_t, const fmi3Clock[]) { return unsupported3(c, "fmi3SetClock"); }
fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance c, fmi3ValueReference, size_t*) {
  return unsupported3(c, "fmi3GetNumberOfVariableDependencies");
}
fmi3Status fmi3GetVariableDependencies(fmi3Instance c, fmi3ValueReference, size_t[], fmi3ValueReference[], size_t[],
                                       fmi3DependencyKind[], size_t) {
  return unsupported3(c, "fmi3GetVariableDependencies");
}
fmi3Status fmi3GetFMUState(fmi3Instance c, fmi3FMUState*) { return unsupported3(c, "fmi3GetFMUState"); }
fmi3Status fmi3SetFMUState(fmi3Instance c, fmi3FMUState) { return unsupported3(c, "fmi3SetFMUState"); }
fmi3Status fmi3FreeFMUState(fmi3Instance c, fmi3FMUState*) { return unsupported3(c, "fmi3FreeFMUState"); }
fmi3Status fmi3SerializedFMUStateSize(fmi3Instance c, fmi3FMUState, size_t*) { return unsupported3(c, "fmi3SerializedFMUStateSize"); }
fmi3Status fmi3SerializeFMUState(fmi3Instance c, fmi3FMUState, fmi3Byte[], size_t) { return unsupported3(c, "fmi3SerializeFMUState"); }
fmi3Status fmi3DeserializeFMUState(fmi3Instance c, const fmi3Byte[], size_t, fmi3FMUState*) {
  return unsupported3(c, "fmi3DeserializeFMUState");
}
fmi3Status fmi3GetDirectionalDerivative(fmi3Instance c, const fmi3ValueReference[], size_t, const fmi3ValueReference[], size_t,
                                        const fmi3Float64[], size_t, fmi3Float64[], size_t) {
  return unsupported3(c, "fmi3GetDirectionalDerivative");
}
fmi3Status fmi3GetAdjointDerivative(fmi3Instance c, const fmi3ValueReference[], size_t, const fmi3ValueReference[], size_t,
                                    const fmi3Float64[], size_t, fmi3Float64[], size_t) {
  return unsupported3(c, "fmi3GetAdjointDerivative");
}
fmi3Status fmi3EnterConfigurationMode(fmi3Instance c) { return unsupported3(c, "configuration mode"); }
fmi3Status fmi3ExitConfigurationMode(fmi3Instance c) { return unsupported3(c, "configuration mode"); }
fmi3Status fmi3GetIntervalDecimal(fmi3Instance c, const fmi3ValueReference[], size_t, fmi3Float64[], fmi3IntervalQualifier[]) {
  return unsupported3(c, "clocks");
}
fmi3Status fmi3GetIntervalFraction(fmi3Instance c, const fmi3ValueReference[], size_t, fmi3UInt64[], fmi3UInt64[],
                                   fmi3IntervalQualifier[]) {
  return unsupported3(c, "clocks");
}
fmi3Status fmi3GetShiftDecimal(fmi3Instance c, const fmi3ValueReference[], size_t, fmi3Float64[]) { return unsupported3(c, "clocks"); }
fmi3Status fmi3GetShiftFraction(fmi3Instance c, const fmi3ValueReference[], size_t, fmi3UInt64[], fmi3UInt64[]) {
  return unsupported3(c, "clocks");
}
fmi3Status fmi3SetIntervalDecimal(fmi3Instance c, const fmi3ValueReference[], size_t, const fmi3Float64[]) {
  return unsupported3(c, "clocks");
}
fmi3Status fmi3SetIntervalFraction(fmi3Instance c, const fmi3ValueReference[], size_t, const fmi3UInt64[], const fmi3UInt64[]) {
  return unsupported3(c, "clocks");
}
fmi3Status fmi3SetShiftDecimal(fmi3Instance c, const fmi3ValueReference[], size_t, const fmi3Float64[]) {
  return unsupported3(c, "clocks");
}
fmi3Status fmi3SetShiftFraction(fmi3Instance c, const fmi3ValueReference[], size_t, const fmi3UInt64[], const fmi3UInt64[]) {
  return unsupported3(c, "clocks");
}
fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance c) { return unsupported3(c, "event mode"); }
fmi3Status fmi3UpdateDiscreteStates(fmi3Instance c, fmi3Boolean*, fmi3Boolean*, fmi3Boolean*, fmi3Boolean*, fmi3Boolean*,
                                    fmi3Float64*) {
  return unsupported3(c, "event mode");
}
fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance c) { return unsupported3(c, "model exchange"); }
fmi3Status fmi3CompletedIntegratorStep(fmi3Instance c, fmi3Boolean, fmi3Boolean*, fmi3Boolean*) {
  return unsupported3(c, "model exchange");
}
fmi3Status fmi3SetTime(fmi3Instance c, fmi3Float64) { return unsupported3(c, "model exchange"); }
fmi3Status fmi3SetContinuousStates(fmi3Instance c, const fmi3Float64[], size_t) { return unsupported3(c, "model exchange"); }
fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance c, fmi3Float64[], size_t) { return unsupported3(c, "model exchange"); }
fmi3Status fmi3GetEventIndicators(fmi3Instance c, fmi3Float64[], size_t) { return unsupported3(c, "model exchange"); }
fmi3Status fmi3GetContinuousStates(fmi3Instance c, fmi3Float64[], size_t) { return unsupported3(c, "model exchange"); }
fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance c, fmi3Float64[], size_t) { return unsupported3(c, "model exchange"); }
fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance c, size_t*) { return unsupported3(c, "model exchange"); }
fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance c, size_t*) { return unsupported3(c, "model exchange"); }
fmi3Status fmi3EnterStepMode(fmi3Instance c) { return unsupported3(c, "event mode"); }
fmi3Status fmi3GetOutputDerivatives(fmi3Instance c, const fmi3ValueReference[], size_t, const fmi3Int32[], fmi3Float64[], size_t) {
  return unsupported3(c, "fmi3GetOutputDerivatives");
}
fmi3Status fmi3DoStep(fmi3Instance c, fmi3Float64 t, fmi3Float64 h, fmi3Boolean, fmi3Boolean* eventHandlingNeeded,
                      fmi3Boolean* terminateSimulation, fmi3Boolean* earlyReturn, fmi3Float64* lastSuccessfulTime) {
  Instance* i = inst3(c);
  bool going = true;
  const Status s = guarded(i, [&] { going = i->doStep(t, h); });
  if (eventHandlingNeeded) *eventHandlingNeeded = false;
  if (terminateSimulation) *terminateSimulation = !going || s != Status::Ok;
  if (earlyReturn) *earlyReturn = false;
  if (lastSuccessfulTime) *lastSuccessfulTime = s == Status::Ok ? t + h : t;
  return s3(s);
}
fmi3Status fmi3ActivateModelPartition(fmi3Instance c, fmi3ValueReference, fmi3Float64) {
  return unsupported3(c, "scheduled execution");
}

// ---------------- FMI 2 ----------------

const char* fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char* fmi2GetVersion(void) { return fmi2Version; }
fmi2Status fmi2SetDebugLogging(fmi2Component, fmi2Boolean, size_t, const fmi2String[]) { return fmi2OK; }

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions* functions, fmi2Boolean,
                              fmi2Boolean) {
  auto* box = new Fmi2{nullptr, functions ? *functions : fmi2CallbackFunctions{}, instanceName ? instanceName : ""};
  const auto log = [box](Status s, const std::string& m) {
    if (box->cb.logger) box->cb.logger(box->cb.componentEnvironment, box->name.c_str(), s2(s), category(s), "%s", m.c_str());
  };
  try {
    if (fmuType != fmi2CoSimulation)
      throw superblock::Error(superblock::ErrorCode::Usage, {}, "a Superblock FMU offers co-simulation only");
    if (!fmuResourceLocation) throw superblock::Error(superblock::ErrorCode::Usage, {}, "no resource location");
    box->inst = new Instance(box->name, fmuGUID ? fmuGUID : "",
                             superblock::fmu::withoutTrailingSlash(superblock::fmu::resourcesFromUri(fmuResourceLocation).string()),
                             2, log);
    return box;
  } catch (const std::exception& e) {
    log(Status::Fatal, e.what());
  }
  delete box;
  return nullptr;
}

void fmi2FreeInstance(fmi2Component c) {
  if (!c) return;
  auto* box = static_cast<Fmi2*>(c);
  delete box->inst;
  delete box;
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean, fmi2Real, fmi2Real start, fmi2Boolean stopDefined,
                               fmi2Real stop) {
  if (!c) return fmi2Error;
  auto* box = static_cast<Fmi2*>(c);
  box->start = start;
  box->stop_defined = stopDefined != 0;
  box->stop = stop;
  box->last_time = start;
  return fmi2OK;
}
fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  Instance* i = inst2(c);
  if (!i) return fmi2Error;
  auto* box = static_cast<Fmi2*>(c);
  return s2(guarded(i, [&] { i->enterInitialization(box->start, box->stop_defined, box->stop); }));
}
fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  Instance* i = inst2(c);
  return s2(guarded(i, [&] { i->exitInitialization(); }));
}
fmi2Status fmi2Terminate(fmi2Component c) {
  Instance* i = inst2(c);
  return s2(guarded(i, [&] { i->terminate(); }));
}
fmi2Status fmi2Reset(fmi2Component c) {
  Instance* i = inst2(c);
  return s2(guarded(i, [&] { i->reset(); }));
}
fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real v[]) {
  Instance* i = inst2(c);
  return s2(guarded(i, [&] { i->get(vr, nvr, v, nvr); }));
}
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real v[]) {
  Instance* i = inst2(c);
  return s2(guarded(i, [&] { i->set(vr, nvr, v, nvr); }));
}
#define NONE2(T)                                                                                \
  fmi2Status fmi2Get##T(fmi2Component c, const fmi2ValueReference[], size_t nvr, fmi2##T[]) {    \
    return nvr == 0 ? fmi2OK : unsupported2(c, "fmi2Get" #T " (every variable is a Real)");     \
  }                                                                                             \
  fmi2Status fmi2Set##T(fmi2Component c, const fmi2ValueReference[], size_t nvr, const fmi2##T[]) { \
    return nvr == 0 ? fmi2OK : unsupported2(c, "fmi2Set" #T " (every variable is a Real)");     \
  }
NONE2(Integer)
NONE2(Boolean)
NONE2(String)
#undef NONE2
fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate*) { return unsupported2(c, "fmi2GetFMUstate"); }
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate) { return unsupported2(c, "fmi2SetFMUstate"); }
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate*) { return unsupported2(c, "fmi2FreeFMUstate"); }
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate, size_t*) { return unsupported2(c, "fmi2SerializedFMUstateSize"); }
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate, fmi2Byte[], size_t) { return unsupported2(c, "fmi2SerializeFMUstate"); }
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte[], size_t, fmi2FMUstate*) {
  return unsupported2(c, "fmi2DeSerializeFMUstate");
}
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2ValueReference[], size_t,
                                        const fmi2Real[], fmi2Real[]) {
  return unsupported2(c, "fmi2GetDirectionalDerivative");
}
fmi2Status fmi2EnterEventMode(fmi2Component c) { return unsupported2(c, "model exchange"); }
fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo*) { return unsupported2(c, "model exchange"); }
fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) { return unsupported2(c, "model exchange"); }
fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean, fmi2Boolean*, fmi2Boolean*) {
  return unsupported2(c, "model exchange");
}
fmi2Status fmi2SetTime(fmi2Component c, fmi2Real) { return unsupported2(c, "model exchange"); }
fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real[], size_t) { return unsupported2(c, "model exchange"); }
fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real[], size_t) { return unsupported2(c, "model exchange"); }
fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real[], size_t) { return unsupported2(c, "model exchange"); }
fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real[], size_t) { return unsupported2(c, "model exchange"); }
fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real[], size_t) { return unsupported2(c, "model exchange"); }
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2Integer[], const fmi2Real[]) {
  return unsupported2(c, "fmi2SetRealInputDerivatives");
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2Integer[], fmi2Real[]) {
  return unsupported2(c, "fmi2GetRealOutputDerivatives");
}
fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean) {
  Instance* i = inst2(c);
  if (!i) return fmi2Error;
  auto* box = static_cast<Fmi2*>(c);
  bool going = true;
  const Status s = guarded(i, [&] { going = i->doStep(t, h); });
  if (s != Status::Ok) return s2(s);
  box->last_time = t + h;
  box->terminated = !going;
  return going ? fmi2OK : fmi2Discard;  // a block stopped the run: fmi2Terminated tells why
}
fmi2Status fmi2CancelStep(fmi2Component c) { return unsupported2(c, "fmi2CancelStep"); }
fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind, fmi2Status*) { return unsupported2(c, "fmi2GetStatus"); }
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real* v) {
  if (!c || !v || s != fmi2LastSuccessfulTime) return unsupported2(c, "fmi2GetRealStatus of this kind");
  *v = static_cast<Fmi2*>(c)->last_time;
  return fmi2OK;
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind, fmi2Integer*) { return unsupported2(c, "fmi2GetIntegerStatus"); }
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean* v) {
  if (!c || !v || s != fmi2Terminated) return unsupported2(c, "fmi2GetBooleanStatus of this kind");
  *v = static_cast<Fmi2*>(c)->terminated ? fmi2True : fmi2False;
  return fmi2OK;
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind, fmi2String*) { return unsupported2(c, "fmi2GetStringStatus"); }

}  // extern "C"
