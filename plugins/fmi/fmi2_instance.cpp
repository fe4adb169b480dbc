// The Instance of an FMI 2.0 binary (model exchange or co-simulation).
#include <cstdarg>
#include <cstdio>
#include <cstdlib>

#include "instance_common.hpp"
#include "superblock/fmi/archive.hpp"
#include "superblock/fmi/fmi2.h"

namespace superblock::fmi {
namespace {

using detail::callFailed;

#define SB_FMI2_FUNCTIONS(X)                                                                              \
  X(fmi2Instantiate) X(fmi2FreeInstance) X(fmi2SetupExperiment) X(fmi2EnterInitializationMode)             \
  X(fmi2ExitInitializationMode) X(fmi2Terminate) X(fmi2Reset) X(fmi2GetReal) X(fmi2GetInteger)             \
  X(fmi2GetBoolean) X(fmi2SetReal) X(fmi2SetInteger) X(fmi2SetBoolean) X(fmi2SetString)
#define SB_FMI2_ME_FUNCTIONS(X)                                                                           \
  X(fmi2EnterEventMode) X(fmi2NewDiscreteStates) X(fmi2EnterContinuousTimeMode) X(fmi2CompletedIntegratorStep) \
  X(fmi2SetTime) X(fmi2SetContinuousStates) X(fmi2GetDerivatives) X(fmi2GetEventIndicators) X(fmi2GetContinuousStates)
#define SB_FMI2_CS_FUNCTIONS(X) X(fmi2DoStep) X(fmi2GetBooleanStatus)

class Fmi2Instance final : public Instance {
 public:
  Fmi2Instance(const UnpackedFmu& fmu, const std::string& fmu_name, Kind kind, const InstanceOptions& o, LogSink& sink)
      : Instance(kind, fmu.binary(kind == Kind::ModelExchange ? fmu.description.model_exchange : fmu.description.co_simulation).string()),
        lib_(binary(), fmu_name),
        sink_(sink),
        name_(o.instance_name),
        guid_(fmu.description.instantiation_token),
        resources_(detail::fileUri(fmu.resources())),
        logging_(o.logging_on) {
#define SB_LOAD(f) f = reinterpret_cast<f##TYPE*>(lib_.symbol(#f));
    SB_FMI2_FUNCTIONS(SB_LOAD)
    if (kind == Kind::ModelExchange) {
      SB_FMI2_ME_FUNCTIONS(SB_LOAD)
    } else {
      SB_FMI2_CS_FUNCTIONS(SB_LOAD)
    }
#undef SB_LOAD
    callbacks_.logger = &log;
    callbacks_.allocateMemory = &std::calloc;
    callbacks_.freeMemory = &std::free;
    callbacks_.stepFinished = nullptr;
    callbacks_.componentEnvironment = this;
  }

  ~Fmi2Instance() override {
    if (c_) fmi2FreeInstance(c_);
  }

  void instantiate() override {
    if (c_) return;
    c_ = fmi2Instantiate(name_.c_str(), kind() == Kind::ModelExchange ? fmi2ModelExchange : fmi2CoSimulation,
                         guid_.c_str(), resources_.c_str(), &callbacks_, fmi2False, logging_ ? fmi2True : fmi2False);
    if (!c_) throw Error(ErrorCode::Fmu, {}, "fmi2Instantiate returned no instance (its messages, if any, are above)");
    running_ = false;
  }
  void reset() override {
    running_ = false;
    check(fmi2Reset(c_), "fmi2Reset");
  }
  void enterInitialization(double t0, std::optional<double> tol, std::optional<double> stop) override {
    check(fmi2SetupExperiment(c_, tol ? fmi2True : fmi2False, tol.value_or(0.0), t0, stop ? fmi2True : fmi2False,
                              stop.value_or(0.0)),
          "fmi2SetupExperiment");
    check(fmi2EnterInitializationMode(c_), "fmi2EnterInitializationMode");
  }
  void exitInitialization() override {
    check(fmi2ExitInitializationMode(c_), "fmi2ExitInitializationMode");
    running_ = true;
  }
  void terminate() override {
    if (!c_ || !running_) return;
    running_ = false;
    check(fmi2Terminate(c_), "fmi2Terminate");
  }

  void get(ValueSet& set, double* out) override {
    for (ValueSet::Group& g : set.groups()) {
      const fmi2ValueReference* vr = g.vrs.data();
      const std::size_t n = g.vrs.size();
      switch (g.type) {
        case Type::Float64: check(fmi2GetReal(c_, vr, n, detail::rawData<fmi2Real>(g)), "fmi2GetReal"); detail::toDoubles<fmi2Real>(g, out); break;
        case Type::Int32:
        case Type::Enumeration: check(fmi2GetInteger(c_, vr, n, detail::rawData<fmi2Integer>(g)), "fmi2GetInteger"); detail::toDoubles<fmi2Integer>(g, out); break;
        case Type::Boolean:
          check(fmi2GetBoolean(c_, vr, n, detail::rawData<fmi2Boolean>(g)), "fmi2GetBoolean");
          for (std::size_t k = 0; k < n; ++k) out[g.first[k]] = detail::rawAt<fmi2Boolean>(g, k) ? 1.0 : 0.0;
          break;
        default: break;
      }
    }
  }
  void set(ValueSet& set, const double* in) override {
    for (ValueSet::Group& g : set.groups()) {
      const fmi2ValueReference* vr = g.vrs.data();
      const std::size_t n = g.vrs.size();
      switch (g.type) {
        case Type::Float64: convert<fmi2Real>(g, in); check(fmi2SetReal(c_, vr, n, detail::rawData<fmi2Real>(g)), "fmi2SetReal"); break;
        case Type::Int32:
        case Type::Enumeration: convert<fmi2Integer>(g, in); check(fmi2SetInteger(c_, vr, n, detail::rawData<fmi2Integer>(g)), "fmi2SetInteger"); break;
        case Type::Boolean:
          for (std::size_t k = 0; k < n; ++k) {
            const double v = in[g.first[k]];
            if (std::isnan(v)) badValue(v, g.type);
            detail::setRaw<fmi2Boolean>(g, k, v != 0.0 ? fmi2True : fmi2False);
          }
          check(fmi2SetBoolean(c_, vr, n, detail::rawData<fmi2Boolean>(g)), "fmi2SetBoolean");
          break;
        default: break;
      }
    }
  }
  void setString(std::uint32_t vr, const std::string& value) override {
    const fmi2ValueReference r = vr;
    const fmi2String s = value.c_str();
    check(fmi2SetString(c_, &r, 1, &s), "fmi2SetString");
  }

  void setTime(double t) override { check(fmi2SetTime(c_, t), "fmi2SetTime"); }
  void setContinuousStates(const double* x, std::size_t n) override { check(fmi2SetContinuousStates(c_, x, n), "fmi2SetContinuousStates"); }
  void getContinuousStates(double* x, std::size_t n) override { check(fmi2GetContinuousStates(c_, x, n), "fmi2GetContinuousStates"); }
  void getDerivatives(double* dx, std::size_t n) override { check(fmi2GetDerivatives(c_, dx, n), "fmi2GetDerivatives"); }
  void getEventIndicators(double* z, std::size_t n) override { check(fmi2GetEventIndicators(c_, z, n), "fmi2GetEventIndicators"); }
  bool completedIntegratorStep(bool& terminate) override {
    fmi2Boolean enter = fmi2False, stop = fmi2False;
    check(fmi2CompletedIntegratorStep(c_, fmi2True, &enter, &stop), "fmi2CompletedIntegratorStep");
    terminate = stop != fmi2False;
    return enter != fmi2False;
  }
  void enterEventMode() override { check(fmi2EnterEventMode(c_), "fmi2EnterEventMode"); }
  EventInfo updateDiscreteStates() override {
    fmi2EventInfo e{};
    check(fmi2NewDiscreteStates(c_, &e), "fmi2NewDiscreteStates");
    return {e.newDiscreteStatesNeeded != fmi2False, e.terminateSimulation != fmi2False,
            e.valuesOfContinuousStatesChanged != fmi2False, e.nextEventTimeDefined != fmi2False, e.nextEventTime};
  }
  void enterContinuousTimeMode() override { check(fmi2EnterContinuousTimeMode(c_), "fmi2EnterContinuousTimeMode"); }

  bool doStep(double t, double h) override {
    const fmi2Status s = fmi2DoStep(c_, t, h, fmi2True);
    if (s == fmi2Discard) {
      fmi2Boolean terminated = fmi2False;
      if (fmi2GetBooleanStatus(c_, fmi2Terminated, &terminated) == fmi2OK && terminated) return true;
    }
    check(s, "fmi2DoStep");
    return false;
  }

 private:
  static void log(fmi2ComponentEnvironment env, fmi2String, fmi2Status status, fmi2String category, fmi2String message, ...) {
    char text[1024];
    text[0] = '\0';
    if (message) {
      va_list args;
      va_start(args, message);
      std::vsnprintf(text, sizeof text, message, args);
      va_end(args);
    }
    static_cast<Fmi2Instance*>(env)->sink_.message(detail::statusWord(status), category ? category : "", text);
  }
  void check(fmi2Status s, const char* function) const {
    if (s == fmi2OK || s == fmi2Warning) return;
    callFailed(function, s, running_);
  }
  [[noreturn]] void badValue(double v, Type t) const {
    throw Error(running_ ? ErrorCode::BlockFailure : ErrorCode::ParamValue, {},
                "value " + std::to_string(v) + " does not fit the FMU variable's type " + toString(t));
  }
  template <class T>
  void convert(ValueSet::Group& g, const double* in) {
    if (const long bad = detail::fromDoubles<T>(g, in); bad >= 0) badValue(in[bad], g.type);
  }

  detail::Library lib_;
  LogSink& sink_;
  std::string name_, guid_, resources_;
  bool logging_ = false;
  fmi2CallbackFunctions callbacks_{};
  fmi2Component c_ = nullptr;
  bool running_ = false;
#define SB_MEMBER(f) f##TYPE* f = nullptr;
  SB_FMI2_FUNCTIONS(SB_MEMBER)
  SB_FMI2_ME_FUNCTIONS(SB_MEMBER)
  SB_FMI2_CS_FUNCTIONS(SB_MEMBER)
#undef SB_MEMBER
};

}  // namespace

std::unique_ptr<Instance> openFmi2Instance(const UnpackedFmu& fmu, const std::string& fmu_name, Kind kind,
                                           const InstanceOptions& options, LogSink& sink) {
  return std::make_unique<Fmi2Instance>(fmu, fmu_name, kind, options, sink);
}

}  // namespace superblock::fmi
