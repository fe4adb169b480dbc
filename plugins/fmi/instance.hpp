// One instance of an FMU's binary, FMI 2 or FMI 3, model exchange or co-simulation, behind one
// interface (fmi2_instance.cpp, fmi3_instance.cpp). The FMU block talks only to this.
//
// Call order (the standards' state machines, as the FMU block drives them):
//   1. openInstance(...)          dlopen the binary, resolve every function the interface needs
//                                 (Error(Fmu) naming the binary and the missing function)
//   2. instantiate()              a new instance (again after terminate(): reset() is used then)
//   3. set(...) of parameters and start values, setString(...)
//   4. enterInitialization(t0, tolerance, stop), set(...) of inputs, exitInitialization()
//      model exchange: the FMU is then in event mode: updateDiscreteStates() until no new
//      discrete states are needed, enterContinuousTimeMode()
//   5. model exchange, in continuous-time mode: setTime, setContinuousStates, set(inputs),
//      getDerivatives / getEventIndicators / get(outputs); after an accepted step
//      completedIntegratorStep(); at an event enterEventMode(), updateDiscreteStates() until
//      done, enterContinuousTimeMode()
//      co-simulation: set(inputs), get(outputs), doStep(t, h)
//   6. terminate(); then reset() and back to 3 for another run; the destructor frees the
//      instance and unloads the binary.
// Step-loop calls (5) allocate nothing: ValueSet holds the buffers the typed calls need. A call
// that returns Error or Fatal throws Error(BlockFailure) naming the function; before t=0 (2-4)
// Error(Fmu). The FMU's messages go to the LogSink.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "superblock/fmi/archive.hpp"
#include "superblock/fmi/model_description.hpp"

namespace superblock::fmi {

enum class Kind { ModelExchange, CoSimulation };

// Where the FMU's log messages go (the block: stderr and its metrics). Called from inside FMU
// calls, possibly many times: must not throw.
class LogSink {
 public:
  virtual ~LogSink() = default;
  // status: "ok", "warning", "discard", "error", "fatal", "pending"
  virtual void message(const char* status, const char* category, const char* text) noexcept = 0;
};

// Variables read or written together (the inputs, the outputs, the parameters), resolved before
// t=0: their value references grouped by type with a scratch buffer each. The values travel as
// doubles, one per element (FMI 3 arrays: `count` elements, row-major), in the order added.
class ValueSet {
 public:
  struct Group {
    Type type = Type::Float64;
    std::vector<std::uint32_t> vrs;
    std::vector<std::size_t> first;  // index of each variable's first element in the doubles
    std::vector<std::size_t> count;  // elements of each variable
    std::size_t elements = 0;        // sum of count
    std::vector<unsigned char> raw;  // elements * size of the type
  };
  // Adds a variable of a numeric or Boolean type (Float*, Int*, UInt*, Boolean, Enumeration)
  // whose `elements` doubles start at index `first`.
  void add(const Variable& v, std::size_t first, std::size_t elements);
  bool empty() const { return groups_.empty(); }
  std::size_t size() const { return size_; }  // doubles
  std::vector<Group>& groups() { return groups_; }

 private:
  std::vector<Group> groups_;
  std::size_t size_ = 0;
};

// Whether values of type t travel through ValueSet (numbers, Boolean, Enumeration).
bool carriedAsDouble(Type t);

struct EventInfo {
  bool new_discrete_states_needed = false;
  bool terminate_simulation = false;
  bool values_of_continuous_states_changed = false;
  bool next_event_time_defined = false;
  double next_event_time = 0.0;
};

struct InstanceOptions {
  std::string instance_name;   // the block path
  bool logging_on = false;     // the FMU's debug logging (errors are always passed on)
};

class Instance {
 public:
  virtual ~Instance() = default;
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  Kind kind() const { return kind_; }
  const std::string& binary() const { return binary_; }

  virtual void instantiate() = 0;
  virtual void reset() = 0;
  virtual void enterInitialization(double t0, std::optional<double> tolerance, std::optional<double> stop) = 0;
  virtual void exitInitialization() = 0;
  virtual void terminate() = 0;

  // The doubles of `set` (size() of them) from / into the FMU, converted at the boundary
  // (integers rounded to nearest and range-checked on set: Error(BlockFailure) outside).
  virtual void get(ValueSet& set, double* out) = 0;
  virtual void set(ValueSet& set, const double* in) = 0;
  virtual void setString(std::uint32_t vr, const std::string& value) = 0;

  // Model exchange.
  virtual void setTime(double t) = 0;
  virtual void setContinuousStates(const double* x, std::size_t n) = 0;
  virtual void getContinuousStates(double* x, std::size_t n) = 0;
  virtual void getDerivatives(double* dx, std::size_t n) = 0;
  virtual void getEventIndicators(double* z, std::size_t n) = 0;
  // After an accepted step: whether the FMU asks for event mode; `terminate` when it asks to stop.
  virtual bool completedIntegratorStep(bool& terminate) = 0;
  virtual void enterEventMode() = 0;
  virtual EventInfo updateDiscreteStates() = 0;
  virtual void enterContinuousTimeMode() = 0;

  // Co-simulation: one communication step from t to t + h; true when the FMU asks to stop.
  virtual bool doStep(double t, double h) = 0;

 protected:
  Instance(Kind kind, std::string binary) : kind_(kind), binary_(std::move(binary)) {}

 private:
  Kind kind_;
  std::string binary_;
};

// Loads the binary of `interface` (kind) of the unpacked FMU (step 1 above). `fmu_name` is the
// .fmu as the diagram wrote it, for messages; `sink` outlives the instance.
std::unique_ptr<Instance> openInstance(const UnpackedFmu& fmu, const std::string& fmu_name, Kind kind,
                                       const InstanceOptions& options, LogSink& sink);

}  // namespace superblock::fmi
