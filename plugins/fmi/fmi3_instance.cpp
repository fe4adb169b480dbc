// The Instance of an FMI 3.0 binary (model exchange or co-simulation without event mode).
#include <vector>

#include "instance_common.hpp"
#include "superblock/fmi/archive.hpp"
#include "superblock/fmi/fmi3.h"

namespace superblock::fmi {
namespace {

using detail::callFailed;

#define SB_FMI3_FUNCTIONS(X)                                                                                  \
  X(fmi3FreeInstance) X(fmi3EnterInitializationMode) X(fmi3ExitInitializationMode) X(fmi3Terminate) X(fmi3Reset) \
  X(fmi3GetFloat32) X(fmi3SetFloat32) X(fmi3GetFloat64) X(fmi3SetFloat64) X(fmi3GetInt8) X(fmi3SetInt8)         \
  X(fmi3GetUInt8) X(fmi3SetUInt8) X(fmi3GetInt16) X(fmi3SetInt16) X(fmi3GetUInt16) X(fmi3SetUInt16)             \
  X(fmi3GetInt32) X(fmi3SetInt32) X(fmi3GetUInt32) X(fmi3SetUInt32) X(fmi3GetInt64) X(fmi3SetInt64)             \
  X(fmi3GetUInt64) X(fmi3SetUInt64) X(fmi3GetBoolean) X(fmi3SetBoolean) X(fmi3SetString) X(fmi3EnterEventMode)  \
  X(fmi3UpdateDiscreteStates)
#define SB_FMI3_ME_FUNCTIONS(X)                                                                                \
  X(fmi3InstantiateModelExchange) X(fmi3EnterContinuousTimeMode) X(fmi3CompletedIntegratorStep) X(fmi3SetTime) \
  X(fmi3SetContinuousStates) X(fmi3GetContinuousStateDerivatives) X(fmi3GetEventIndicators)                   \
  X(fmi3GetContinuousStates)
#define SB_FMI3_CS_FUNCTIONS(X) X(fmi3InstantiateCoSimulation) X(fmi3DoStep)

class Fmi3Instance final : public Instance {
 public:
  Fmi3Instance(const UnpackedFmu& fmu, const std::string& fmu_name, Kind kind, const InstanceOptions& o, LogSink& sink)
      : Instance(kind, fmu.binary(kind == Kind::ModelExchange ? fmu.description.model_exchange : fmu.description.co_simulation).string()),
        lib_(binary(), fmu_name),
        sink_(sink),
        name_(o.instance_name),
        token_(fmu.description.instantiation_token),
        logging_(o.logging_on) {
#define SB_LOAD(f) f = reinterpret_cast<f##TYPE*>(lib_.symbol(#f));
#define SB_NULL(f) f = nullptr;
    SB_FMI3_FUNCTIONS(SB_LOAD)
    if (kind == Kind::ModelExchange) {
      SB_FMI3_ME_FUNCTIONS(SB_LOAD)
      SB_FMI3_CS_FUNCTIONS(SB_NULL)
    } else {
      SB_FMI3_CS_FUNCTIONS(SB_LOAD)
      SB_FMI3_ME_FUNCTIONS(SB_NULL)
    }
#undef SB_LOAD
#undef SB_NULL
    const std::filesystem::path res = fmu.resources();
    std::error_code ec;
    if (std::filesystem::is_directory(res, ec)) resources_ = std::filesystem::absolute(res).string() + "/";
  }

  ~Fmi3Instance() override {
    if (inst_) fmi3FreeInstance(inst_);
  }

  void instantiate() override {
    if (inst_) return;
    const char* res = resources_.empty() ? nullptr : resources_.c_str();
    if (kind() == Kind::ModelExchange)
      inst_ = fmi3InstantiateModelExchange(name_.c_str(), token_.c_str(), res, false, logging_, this, &log);
    else
      inst_ = fmi3InstantiateCoSimulation(name_.c_str(), token_.c_str(), res, false, logging_, false, false, nullptr, 0,
                                          this, &log, nullptr);
    if (!inst_)
      throw Error(ErrorCode::Fmu, {},
                  std::string(kind() == Kind::ModelExchange ? "fmi3InstantiateModelExchange" : "fmi3InstantiateCoSimulation") +
                      " returned no instance (its messages, if any, are above)");
    running_ = false;
  }
  void reset() override {
    running_ = false;
    check(fmi3Reset(inst_), "fmi3Reset");
  }
  void enterInitialization(double t0, std::optional<double> tol, std::optional<double> stop) override {
    check(fmi3EnterInitializationMode(inst_, tol.has_value(), tol.value_or(0.0), t0, stop.has_value(), stop.value_or(0.0)),
          "fmi3EnterInitializationMode");
  }
  void exitInitialization() override {
    check(fmi3ExitInitializationMode(inst_), "fmi3ExitInitializationMode");
    running_ = true;
  }
  void terminate() override {
    if (!inst_ || !running_) return;
    running_ = false;
    check(fmi3Terminate(inst_), "fmi3Terminate");
  }

  void get(ValueSet& set, double* out) override {
    for (ValueSet::Group& g : set.groups()) {
      const fmi3ValueReference* vr = g.vrs.data();
      const std::size_t n = g.vrs.size(), m = g.elements;
      switch (g.type) {
        case Type::Float64: check(fmi3GetFloat64(inst_, vr, n, detail::rawData<double>(g), m), "fmi3GetFloat64"); detail::toDoubles<double>(g, out); break;
        case Type::Float32: check(fmi3GetFloat32(inst_, vr, n, detail::rawData<float>(g), m), "fmi3GetFloat32"); detail::toDoubles<float>(g, out); break;
        case Type::Int8: check(fmi3GetInt8(inst_, vr, n, detail::rawData<std::int8_t>(g), m), "fmi3GetInt8"); detail::toDoubles<std::int8_t>(g, out); break;
        case Type::UInt8: check(fmi3GetUInt8(inst_, vr, n, detail::rawData<std::uint8_t>(g), m), "fmi3GetUInt8"); detail::toDoubles<std::uint8_t>(g, out); break;
        case Type::Int16: check(fmi3GetInt16(inst_, vr, n, detail::rawData<std::int16_t>(g), m), "fmi3GetInt16"); detail::toDoubles<std::int16_t>(g, out); break;
        case Type::UInt16: check(fmi3GetUInt16(inst_, vr, n, detail::rawData<std::uint16_t>(g), m), "fmi3GetUInt16"); detail::toDoubles<std::uint16_t>(g, out); break;
        case Type::Int32: check(fmi3GetInt32(inst_, vr, n, detail::rawData<std::int32_t>(g), m), "fmi3GetInt32"); detail::toDoubles<std::int32_t>(g, out); break;
        case Type::UInt32: check(fmi3GetUInt32(inst_, vr, n, detail::rawData<std::uint32_t>(g), m), "fmi3GetUInt32"); detail::toDoubles<std::uint32_t>(g, out); break;
        case Type::Int64:
        case Type::Enumeration: check(fmi3GetInt64(inst_, vr, n, detail::rawData<std::int64_t>(g), m), "fmi3GetInt64"); detail::toDoubles<std::int64_t>(g, out); break;
        case Type::UInt64: check(fmi3GetUInt64(inst_, vr, n, detail::rawData<std::uint64_t>(g), m), "fmi3GetUInt64"); detail::toDoubles<std::uint64_t>(g, out); break;
        case Type::Boolean: check(fmi3GetBoolean(inst_, vr, n, detail::rawData<bool>(g), m), "fmi3GetBoolean"); detail::toDoubles<bool>(g, out); break;
        default: break;  // not carried (ValueSet::add takes none)
      }
    }
  }
  void set(ValueSet& set, const double* in) override {
    for (ValueSet::Group& g : set.groups()) {
      const fmi3ValueReference* vr = g.vrs.data();
      const std::size_t n = g.vrs.size(), m = g.elements;
      switch (g.type) {
        case Type::Float64: convert<double>(g, in); check(fmi3SetFloat64(inst_, vr, n, detail::rawData<double>(g), m), "fmi3SetFloat64"); break;
        case Type::Float32: convert<float>(g, in); check(fmi3SetFloat32(inst_, vr, n, detail::rawData<float>(g), m), "fmi3SetFloat32"); break;
        case Type::Int8: convert<std::int8_t>(g, in); check(fmi3SetInt8(inst_, vr, n, detail::rawData<std::int8_t>(g), m), "fmi3SetInt8"); break;
        case Type::UInt8: convert<std::uint8_t>(g, in); check(fmi3SetUInt8(inst_, vr, n, detail::rawData<std::uint8_t>(g), m), "fmi3SetUInt8"); break;
        case Type::Int16: convert<std::int16_t>(g, in); check(fmi3SetInt16(inst_, vr, n, detail::rawData<std::int16_t>(g), m), "fmi3SetInt16"); break;
        case Type::UInt16: convert<std::uint16_t>(g, in); check(fmi3SetUInt16(inst_, vr, n, detail::rawData<std::uint16_t>(g), m), "fmi3SetUInt16"); break;
        case Type::Int32: convert<std::int32_t>(g, in); check(fmi3SetInt32(inst_, vr, n, detail::rawData<std::int32_t>(g), m), "fmi3SetInt32"); break;
        case Type::UInt32: convert<std::uint32_t>(g, in); check(fmi3SetUInt32(inst_, vr, n, detail::rawData<std::uint32_t>(g), m), "fmi3SetUInt32"); break;
        case Type::Int64:
        case Type::Enumeration: convert<std::int64_t>(g, in); check(fmi3SetInt64(inst_, vr, n, detail::rawData<std::int64_t>(g), m), "fmi3SetInt64"); break;
        case Type::UInt64: convert<std::uint64_t>(g, in); check(fmi3SetUInt64(inst_, vr, n, detail::rawData<std::uint64_t>(g), m), "fmi3SetUInt64"); break;
        case Type::Boolean: convert<bool>(g, in); check(fmi3SetBoolean(inst_, vr, n, detail::rawData<bool>(g), m), "fmi3SetBoolean"); break;
        default: break;
      }
    }
  }
  void setString(std::uint32_t vr, const std::string& value) override {
    const fmi3String s = value.c_str();
    check(fmi3SetString(inst_, &vr, 1, &s, 1), "fmi3SetString");
  }

  void setTime(double t) override { check(fmi3SetTime(inst_, t), "fmi3SetTime"); }
  void setContinuousStates(const double* x, std::size_t n) override {
    check(fmi3SetContinuousStates(inst_, x, n), "fmi3SetContinuousStates");
  }
  void getContinuousStates(double* x, std::size_t n) override {
    check(fmi3GetContinuousStates(inst_, x, n), "fmi3GetContinuousStates");
  }
  void getDerivatives(double* dx, std::size_t n) override {
    check(fmi3GetContinuousStateDerivatives(inst_, dx, n), "fmi3GetContinuousStateDerivatives");
  }
  void getEventIndicators(double* z, std::size_t n) override {
    check(fmi3GetEventIndicators(inst_, z, n), "fmi3GetEventIndicators");
  }
  bool completedIntegratorStep(bool& terminate) override {
    fmi3Boolean enter = false, stop = false;
    check(fmi3CompletedIntegratorStep(inst_, true, &enter, &stop), "fmi3CompletedIntegratorStep");
    terminate = stop;
    return enter;
  }
  void enterEventMode() override { check(fmi3EnterEventMode(inst_), "fmi3EnterEventMode"); }
  EventInfo updateDiscreteStates() override {
    fmi3Boolean need = false, stop = false, nominals = false, values = false, defined = false;
    fmi3Float64 next = 0.0;
    check(fmi3UpdateDiscreteStates(inst_, &need, &stop, &nominals, &values, &defined, &next), "fmi3UpdateDiscreteStates");
    return {need, stop, values, defined, next};
  }
  void enterContinuousTimeMode() override { check(fmi3EnterContinuousTimeMode(inst_), "fmi3EnterContinuousTimeMode"); }

  bool doStep(double t, double h) override {
    fmi3Boolean event = false, stop = false, early = false;
    fmi3Float64 last = t;
    const fmi3Status s = fmi3DoStep(inst_, t, h, true, &event, &stop, &early, &last);
    if (s == fmi3Discard) {
      if (stop) return true;
      callFailed("fmi3DoStep", s, true);
    }
    check(s, "fmi3DoStep");
    return stop;
  }

 private:
  static void log(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category, fmi3String message) {
    static_cast<Fmi3Instance*>(env)->sink_.message(detail::statusWord(status), category ? category : "",
                                                   message ? message : "");
  }
  void check(fmi3Status s, const char* function) const {
    if (s == fmi3OK || s == fmi3Warning) return;
    callFailed(function, s, running_);
  }
  template <class T>
  void convert(ValueSet::Group& g, const double* in) {
    if (const long bad = detail::fromDoubles<T>(g, in); bad >= 0)
      throw Error(running_ ? ErrorCode::BlockFailure : ErrorCode::ParamValue, {},
                  "value " + std::to_string(in[bad]) + " does not fit the FMU variable's type " + toString(g.type));
  }

  detail::Library lib_;
  LogSink& sink_;
  std::string name_, token_, resources_;
  bool logging_ = false;
  fmi3Instance inst_ = nullptr;
  bool running_ = false;
#define SB_MEMBER(f) f##TYPE* f = nullptr;
  SB_FMI3_FUNCTIONS(SB_MEMBER)
  SB_FMI3_ME_FUNCTIONS(SB_MEMBER)
  SB_FMI3_CS_FUNCTIONS(SB_MEMBER)
#undef SB_MEMBER
};

}  // namespace

std::unique_ptr<Instance> openFmi3Instance(const UnpackedFmu& fmu, const std::string& fmu_name, Kind kind,
                                           const InstanceOptions& options, LogSink& sink) {
  return std::make_unique<Fmi3Instance>(fmu, fmu_name, kind, options, sink);
}

}  // namespace superblock::fmi
