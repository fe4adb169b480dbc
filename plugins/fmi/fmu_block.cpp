// FMU: a Functional Mock-up Unit (FMI 2.0 or 3.0) as a block, by model exchange or co-simulation.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <mutex>

#include "instance.hpp"
#include "superblock/fmi/archive.hpp"
#include "superblock/sdk.hpp"
#include "superblock/sdk/instance_rate.hpp"
#include "superblock/sdk/process_bound.hpp"

namespace superblock::fmiblock {
namespace {

using namespace superblock::fmi;

constexpr int kMaxEventIterations = 100;  // updateDiscreteStates calls at one event
constexpr std::size_t kKeptMessages = 50;  // log messages kept for run.json (all are counted)
constexpr std::size_t kMessageBytes = 512;  // of each kept message (longer ones are cut)
constexpr long kPrintedMessages = 1000;      // messages written to stderr per run

// The FMU opened for one block: archive, interface, ports. Shared by the block and its rules.
struct Opened {
  std::string fmu_name;  // the .fmu as resolved from the diagram, for messages
  UnpackedFmu fmu;
  Kind kind = Kind::CoSimulation;
  const Interface* iface = nullptr;
  std::vector<std::size_t> inputs, outputs;  // indices into variables
  std::vector<PortSpec> in_ports, out_ports;
  std::size_t states = 0, indicators = 0;
};

// Binaries that may be instantiated once per process, with the block that holds each.
std::mutex g_once_mutex;
std::map<std::string, std::string>& onceHolders() {
  static std::map<std::string, std::string> m;
  return m;
}

// An error of the FMU (openFmu and UnpackedFmu name the .fmu as its file) located at the block's
// `path` parameter, the .fmu kept at the head of the message.
Error atPath(const Error& e, const Params& p) {
  Location w = p.value("path").where;
  if (w.block_path.empty()) w.block_path = p.blockLocation().block_path;
  if (w.file.empty()) w.file = p.blockLocation().file;
  const std::string& fmu = e.where().file;
  return Error(e.code(), w, fmu.empty() || e.message().starts_with(fmu) ? e.message() : fmu + ": " + e.message());
}

std::string kindWord(Kind k) { return k == Kind::ModelExchange ? "me" : "cs"; }

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

class FmuBlock : public Block, public ChoosesSampleTime, public OncePerProcess, public LogSink {
 public:
  static auto declare() {
    return Declaration<FmuBlock>(
               "FMU", "fmi",
               "A Functional Mock-up Unit (FMI 2.0 or 3.0, the .fmu archive) as a block. Its inputs and outputs "
               "(causality input/output of a numeric, Boolean or enumeration type) are the ports, by name with "
               "every character that is not [A-Za-z0-9_] replaced by '_' (`superblock fmu info` lists them); an "
               "FMI 3 array is a vector port; integers and Booleans are carried as doubles (rounded to nearest "
               "and range-checked going in, nonzero is true). Feedthrough comes from the model description's "
               "ModelStructure. Model exchange: the FMU's continuous states are the block's, integrated by the "
               "run's solver; its event indicators are zero crossings, its next event time a time event, and "
               "events (state, time, step) are handled at major steps (the solver restarts when the FMU changes "
               "its states). Co-simulation: doStep at the block's rate (`step`), outputs held between. String, "
               "Binary and Clock variables are not ports. The FMU's log messages go to stderr and run.json.")
        .param("path", &FmuBlock::path_, required, "the .fmu file, relative to the diagram").file()
        .param("interface", &FmuBlock::interface_, "auto",
               "\"cs\" (co-simulation), \"me\" (model exchange), or \"auto\": co-simulation when the FMU has it")
        .choices({"auto", "cs", "me"})
        .param("parameters", &FmuBlock::parameters_, nlohmann::json::object(),
               "values of the FMU's parameters (causality parameter, fixed or tunable) by variable name, set "
               "before initialization; arrays for FMI 3 array variables, {\"text\": ...} for strings")
        .param("step", &FmuBlock::step_, 0.0,
               "co-simulation communication step; default: the block's sample time, else the FMU's "
               "DefaultExperiment stepSize, else the base step")
        .unit("s")
        .atLeast(0)
        .param("logging", &FmuBlock::logging_, false, "the FMU's debug logging (its errors and warnings are always shown)")
        .inputsFrom("<one per FMU input>", "an FMU variable of causality input",
                    [](const FmuBlock& b) { return b.opened_->in_ports; })
        .outputsFrom("<one per FMU output>", "an FMU variable of causality output",
                     [](const FmuBlock& b) { return b.opened_->out_ports; })
        .continuousStates("model exchange: the FMU's continuous states",
                          [](const FmuBlock& b) { return static_cast<int>(b.opened_->states); })
        .zeroCrossings("model exchange: the FMU's event indicators",
                       [](const FmuBlock& b) { return static_cast<int>(b.opened_->indicators); })
        .timeEvents("model exchange: the FMU's next event time (from its event updates)")
        .metric("fmu", "the model name, FMI version and interface used", [](const FmuBlock& b) { return b.identity(); })
        .metric("log_messages", &FmuBlock::log_count_, "messages the FMU logged")
        .metric("log", "the first 50 of the FMU's messages, as {status, category, message}",
                [](const FmuBlock& b) { return b.keptMessages(); })
        .when("it logged any", [](const FmuBlock& b) { return b.log_count_ > 0; })
        .metric("fmu_events", &FmuBlock::events_, "model exchange: events handled (state, time and step events)")
        .when("model exchange", [](const FmuBlock& b) { return b.opened_->kind == Kind::ModelExchange; })
        .metric("steps", &FmuBlock::steps_, "co-simulation: doStep calls")
        .when("co-simulation", [](const FmuBlock& b) { return b.opened_->kind == Kind::CoSimulation; })
        .sampleTime(SampleTimeRule::Source)
        .example(R"({"id": "lag", "params": {"path": "Lag.fmu", "interface": "me", "parameters": {"tau": 0.5, "k": 3}}})");
  }

  ~FmuBlock() override {
    instance_.reset();
    if (holds_once_) {
      std::lock_guard<std::mutex> lock(g_once_mutex);
      onceHolders().erase(once_key_);
    }
  }

  void adopt(std::shared_ptr<const Opened> o) { opened_ = std::move(o); }

  void setup(const Params& p) {
    const Opened& o = *opened_;
    const ModelDescription& md = o.fmu.description;
    block_path_ = p.blockLocation().block_path;
    if (o.kind == Kind::ModelExchange && p.given("step"))
      p.fail("step", "step is the co-simulation communication step, but the block uses model exchange (interface \"" +
                         interface_ + "\"); remove it or use interface \"cs\"");
    if (o.kind == Kind::CoSimulation && p.given("step") && !(step_ > 0.0 && std::isfinite(step_)))
      p.fail("step", "step is " + num(step_) + "; expected a communication step > 0 s");
    checkParameters(p, md);
    step_where_ = p.value("step").where;
    if (step_where_.block_path.empty()) step_where_.block_path = block_path_;
    if (step_where_.file.empty()) step_where_.file = p.blockLocation().file;

    try {
      openBinary(p);
    } catch (const Error& e) {
      throw atPath(e, p);
    }
    z_.assign(o.indicators, 0.0);
    z_prev_.assign(o.indicators, 0.0);
    messages_.resize(kKeptMessages);
  }

  // The once-per-process claim, the binary loaded and the value sets laid out.
  void openBinary(const Params& p) {
    const Opened& o = *opened_;
    const ModelDescription& md = o.fmu.description;
    if (o.iface->can_be_instantiated_only_once_per_process) {
      std::error_code ec;
      std::filesystem::path bin = std::filesystem::weakly_canonical(o.fmu.binary(*o.iface), ec);
      once_key_ = (ec ? o.fmu.binary(*o.iface) : bin).string();
      std::lock_guard<std::mutex> lock(g_once_mutex);
      auto [it, fresh] = onceHolders().emplace(once_key_, block_path_);
      if (!fresh)
        throw Error(ErrorCode::Fmu, {},
                    o.fmu_name + ": the FMU can be instantiated only once per process "
                                 "(canBeInstantiatedOnlyOncePerProcess) and block '" + it->second +
                        "' already holds an instance; use one FMU block per process (sweep runs such cases in "
                        "separate processes)");
      holds_once_ = true;
    }

    InstanceOptions io;
    io.instance_name = block_path_.empty() ? md.model_name : block_path_;
    io.logging_on = logging_;
    instance_ = openInstance(o.fmu, o.fmu_name, o.kind, io, *this);

    // The ports' values side by side, in port order.
    auto lay = [&](const std::vector<std::size_t>& vars, ValueSet& set, std::vector<std::size_t>& first,
                   std::vector<double>& values) {
      std::size_t at = 0;
      for (std::size_t v : vars) {
        const std::size_t n = md.variables[v].size();
        set.add(md.variables[v], at, n);
        first.push_back(at);
        at += n;
      }
      values.assign(at, 0.0);
    };
    lay(o.inputs, in_set_, in_first_, in_values_);
    lay(o.outputs, out_set_, out_first_, out_values_);
    // Model exchange sets discrete inputs in event mode only (the standards forbid it in
    // continuous-time mode): a change of one at a major step is an event.
    if (o.kind == Kind::ModelExchange) {
      for (std::size_t i = 0; i < o.inputs.size(); ++i) {
        const Variable& v = md.variables[o.inputs[i]];
        const bool continuous = v.variability == Variability::Continuous && (v.type == Type::Float64 || v.type == Type::Float32);
        (continuous ? in_cont_set_ : in_disc_set_).add(v, in_first_[i], v.size());
        if (!continuous)
          for (std::size_t k = 0; k < v.size(); ++k) disc_index_.push_back(in_first_[i] + k);
      }
      disc_last_.assign(disc_index_.size(), 0.0);
    }
  }

  // ---- ChoosesSampleTime / OncePerProcess ----
  std::optional<SampleTime> chooseSampleTime(const std::optional<SampleTime>& given, double base_step) const override {
    if (opened_->kind == Kind::ModelExchange) return std::nullopt;  // Source: continuous (states need it)
    // Off the base-step grid: said here, where the step came from (compile would name the rate).
    auto onGrid = [&](double v) {
      const double k = v / base_step;
      return k >= 1.0 - 1e-9 && std::abs(k - std::nearbyint(k)) <= 1e-9 * k;
    };
    if (step_ > 0.0) {
      if (!onGrid(step_))
        throw Error(ErrorCode::ParamValue, step_where_,
                    "parameter 'step': the communication step " + num(step_) + " s is not a multiple of the base step " +
                        num(base_step) + " s");
      return SampleTime::discrete(step_);
    }
    if (given) return given;  // a continuous one is refused by initialize()
    if (const auto& de = opened_->fmu.description.default_experiment.step_size) {
      if (!onGrid(*de))
        throw Error(ErrorCode::SampleTime, where(),
                    "the communication step " + num(*de) + " s (the DefaultExperiment stepSize of FMU '" +
                        opened_->fmu_name + "') is not a multiple of the base step " + num(base_step) +
                        " s; give the block a `step` or a sample_time");
      return SampleTime::discrete(*de);
    }
    return SampleTime::discrete(base_step);
  }
  bool oncePerProcess() const override { return opened_->iface->can_be_instantiated_only_once_per_process; }
  std::string oncePerProcessReason() const override {
    return "FMU '" + opened_->fmu_name + "' (canBeInstantiatedOnlyOncePerProcess)";
  }

  bool feedthrough(int input, int output) const override {
    const ModelDescription& md = opened_->fmu.description;
    const std::size_t in = opened_->inputs[input], out = opened_->outputs[output];
    for (const Unknown& u : md.outputs) {
      if (u.variable != out) continue;
      if (!u.dependencies) return true;
      for (std::size_t d : *u.dependencies)
        if (d == in) return true;
      return false;
    }
    return true;  // not in ModelStructure: assume it depends on everything
  }

  void initialize(const InitContext& ctx) override {
    const Opened& o = *opened_;
    if (o.kind == Kind::CoSimulation) {
      if (!rate().isDiscrete())
        throw Error(ErrorCode::SampleTime, where(),
                    "a co-simulation FMU runs at a discrete rate (its communication step), but the block's sample time is " +
                        rate().toString());
      comm_step_ = rate().period;
    }
    log_count_ = 0, events_ = 0, steps_ = 0;
    t_final_ = ctx.t_final;
    if (started_) {
      instance_->terminate();
      instance_->reset();
    } else {
      instance_->instantiate();
      started_ = true;
    }
    // One at a time, so that a value the FMU refuses is located at its entry.
    for (Param& q : params_) {
      try {
        if (q.is_string) instance_->setString(q.vr, q.text);
        else instance_->set(q.set, q.values.data());
      } catch (const Error& e) {
        throw Error(ErrorCode::ParamValue, q.where, "the FMU refused the value: " + e.message());
      }
    }
    instance_->enterInitialization(0.0, std::nullopt, ctx.t_final);
    instance_->exitInitialization();
    next_event_ = std::numeric_limits<double>::infinity();
    last_major_ = -1.0;
    disc_set_once_ = false;
    if (o.kind == Kind::ModelExchange) {
      eventIteration();
      instance_->enterContinuousTimeMode();
      if (o.states > 0) instance_->getContinuousStates(xData(), o.states);
      if (o.indicators > 0) instance_->getEventIndicators(z_prev_.data(), o.indicators);
    }
  }

  void output(const StepContext& ctx) override {
    const Opened& o = *opened_;
    readInputs();
    if (o.kind == Kind::CoSimulation) {
      if (!in_set_.empty()) instance_->set(in_set_, in_values_.data());
    } else {
      setContinuous(ctx.t);
      if (ctx.major && ctx.t > last_major_) majorStep(ctx);
    }
    if (!out_set_.empty()) instance_->get(out_set_, out_values_.data());
    for (std::size_t j = 0; j < o.outputs.size(); ++j) {
      double* y = outData(static_cast<int>(j));
      const int w = outputWidth(static_cast<int>(j));
      for (int k = 0; k < w; ++k) y[k] = out_values_[out_first_[j] + k];
    }
  }

  void update(const StepContext& ctx) override {
    if (opened_->kind != Kind::CoSimulation) return;
    // A step past the end is never seen (and an FMU may refuse to pass its stop time).
    if (ctx.t + comm_step_ > t_final_ + 1e-9 * std::max(1.0, std::abs(t_final_))) return;
    // The inputs at t as they are now: output() may have run before the blocks that feed an input
    // no output depends on (no feedthrough), and the step from t must see their values at t.
    readInputs();
    if (!in_set_.empty()) instance_->set(in_set_, in_values_.data());
    ++steps_;
    if (instance_->doStep(ctx.t, comm_step_)) requestStop();
  }

  void derivatives(const StepContext& ctx) override {
    const Opened& o = *opened_;
    if (o.states == 0) return;
    readInputs();
    setContinuous(ctx.t);
    instance_->getDerivatives(dxData(), o.states);
  }

  void crossings(const StepContext& ctx, double* g) override {
    const Opened& o = *opened_;
    readInputs();
    setContinuous(ctx.t);
    instance_->getEventIndicators(g, o.indicators);
  }

  double nextTimeEvent(const StepContext& ctx) override {
    return next_event_ > ctx.t ? next_event_ : std::numeric_limits<double>::infinity();
  }

  void finish(const StepContext&) override {
    if (instance_) instance_->terminate();
  }

  // ---- LogSink ----
  void message(const char* status, const char* category, const char* text) noexcept override {
    if (log_count_ < kPrintedMessages)
      std::fprintf(stderr, "%s: FMU %s [%s%s%s]: %s\n", block_path_.c_str(), opened_->fmu_name.c_str(), status,
                   category[0] ? ", " : "", category, text);
    else if (log_count_ == kPrintedMessages)
      std::fprintf(stderr, "%s: FMU %s: further messages are counted in run.json, not shown\n", block_path_.c_str(),
                   opened_->fmu_name.c_str());
    if (log_count_ < static_cast<long>(messages_.size())) {
      Message& m = messages_[static_cast<std::size_t>(log_count_)];
      std::snprintf(m.status.data(), m.status.size(), "%s", status);
      std::snprintf(m.category.data(), m.category.size(), "%s", category);
      std::snprintf(m.text.data(), m.text.size(), "%s", text);
    }
    ++log_count_;
  }

 protected:
  std::shared_ptr<const Opened> opened_;

 private:
  struct Message {
    std::array<char, 16> status{};
    std::array<char, 64> category{};
    std::array<char, kMessageBytes> text{};
  };

  nlohmann::json identity() const {
    const ModelDescription& md = opened_->fmu.description;
    return {{"model", md.model_name}, {"fmi_version", md.fmi_version}, {"interface", kindWord(opened_->kind)}};
  }
  nlohmann::json keptMessages() const {
    nlohmann::json a = nlohmann::json::array();
    for (long i = 0; i < log_count_ && i < static_cast<long>(messages_.size()); ++i) {
      const Message& m = messages_[static_cast<std::size_t>(i)];
      a.push_back({{"status", m.status.data()}, {"category", m.category.data()}, {"message", m.text.data()}});
    }
    return a;
  }

  void readInputs() {
    const std::size_t n = opened_->inputs.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double* u = inData(static_cast<int>(i));
      const int w = inputWidth(static_cast<int>(i));
      for (int k = 0; k < w; ++k) in_values_[in_first_[i] + k] = u[k];
    }
  }
  // Model exchange: time, states and inputs into the FMU.
  void setContinuous(double t) {
    const Opened& o = *opened_;
    instance_->setTime(t);
    if (o.states > 0) instance_->setContinuousStates(xData(), o.states);
    if (!in_cont_set_.empty()) instance_->set(in_cont_set_, in_values_.data());
  }

  // At a major step of model exchange: the step is complete; a step, time or state event is
  // handled here (the FMU's event mode), so the outputs of this step are those after it.
  void majorStep(const StepContext& ctx) {
    const Opened& o = *opened_;
    bool event = false, stop = false;
    if (last_major_ >= 0.0) event = instance_->completedIntegratorStep(stop);
    last_major_ = ctx.t;
    if (stop) return requestStop();
    if (ctx.t >= next_event_) event = true;
    bool inputs_changed = !disc_set_once_ && !disc_index_.empty();
    for (std::size_t k = 0; k < disc_index_.size(); ++k)
      if (in_values_[disc_index_[k]] != disc_last_[k]) inputs_changed = true;
    event = event || inputs_changed;
    if (o.indicators > 0) {
      instance_->getEventIndicators(z_.data(), o.indicators);
      for (std::size_t i = 0; i < o.indicators; ++i)
        if ((z_prev_[i] > 0.0) != (z_[i] > 0.0)) event = true;
    }
    if (event) {
      ++events_;
      instance_->enterEventMode();
      if (inputs_changed) {
        instance_->set(in_disc_set_, in_values_.data());
        for (std::size_t k = 0; k < disc_index_.size(); ++k) disc_last_[k] = in_values_[disc_index_[k]];
        disc_set_once_ = true;
      }
      const bool changed = eventIteration();
      instance_->enterContinuousTimeMode();
      if (changed && o.states > 0) {
        instance_->getContinuousStates(xData(), o.states);
        reportReset();
      }
      if (stop_requested_) requestStop();
      if (o.indicators > 0) instance_->getEventIndicators(z_.data(), o.indicators);
    }
    if (o.indicators > 0) std::copy(z_.begin(), z_.end(), z_prev_.begin());
  }

  // updateDiscreteStates until the FMU needs no more; whether it changed its continuous states.
  bool eventIteration() {
    bool changed = false;
    stop_requested_ = false;
    for (int i = 0;; ++i) {
      if (i == kMaxEventIterations)
        throw Error(ErrorCode::BlockFailure, {},
                    "the FMU still needs new discrete states after " + std::to_string(kMaxEventIterations) +
                        " event iterations");
      const EventInfo e = instance_->updateDiscreteStates();
      changed = changed || e.values_of_continuous_states_changed;
      next_event_ = e.next_event_time_defined ? e.next_event_time : std::numeric_limits<double>::infinity();
      if (e.terminate_simulation) {
        stop_requested_ = true;
        break;
      }
      if (!e.new_discrete_states_needed) break;
    }
    return changed;
  }

  void checkParameters(const Params& p, const ModelDescription& md);

  std::string path_, interface_ = "auto";
  ParamObject parameters_;
  double step_ = 0.0, comm_step_ = 0.0, t_final_ = 0.0;
  Location step_where_;
  bool logging_ = false;
  std::string block_path_, once_key_;
  bool holds_once_ = false, started_ = false, stop_requested_ = false;
  std::unique_ptr<Instance> instance_;
  struct Param {
    ValueSet set;
    std::vector<double> values;
    bool is_string = false;
    std::uint32_t vr = 0;
    std::string text;
    Location where;
  };
  std::vector<Param> params_;
  ValueSet in_set_, out_set_;
  ValueSet in_cont_set_, in_disc_set_;  // model exchange: the inputs by variability
  std::vector<std::size_t> disc_index_;  // model exchange: the discrete inputs' elements in in_values_
  std::vector<double> disc_last_;        // their values as last set
  bool disc_set_once_ = false;
  std::vector<double> in_values_, out_values_, z_, z_prev_;
  std::vector<std::size_t> in_first_, out_first_;
  double next_event_ = std::numeric_limits<double>::infinity();
  double last_major_ = -1.0;
  long log_count_ = 0, events_ = 0, steps_ = 0;
  std::vector<Message> messages_;
};

// A co-simulation FMU keeps its state inside the binary: linearize holds it frozen and names it.
class FmuCsBlock final : public FmuBlock, public InternalState {};

void FmuBlock::checkParameters(const Params& p, const ModelDescription& md) {
  std::vector<std::string> settable;
  for (const Variable& v : md.variables)
    if (v.causality == Causality::Parameter && v.variability != Variability::Constant) settable.push_back(v.name);
  for (const auto& [name, value] : parameters_) {
    Location w = value.where;
    if (w.block_path.empty()) w.block_path = p.blockLocation().block_path;
    if (w.file.empty()) w.file = p.blockLocation().file;
    const std::string fmu = "FMU '" + opened_->fmu_name + "'";
    const int i = md.find(name);
    if (i < 0) throw Error(ErrorCode::ParamValue, w, fmu + " has no variable '" + name + "'" + didYouMean(name, settable));
    const Variable& v = md.variables[static_cast<std::size_t>(i)];
    if (v.causality != Causality::Parameter || v.variability == Variability::Constant)
      throw Error(ErrorCode::ParamValue, w,
                  "variable '" + name + "' of " + fmu + " has causality " + toString(v.causality) + " and variability " +
                      toString(v.variability) +
                      "; only parameters (causality parameter, fixed or tunable) can be set before initialization" +
                      didYouMean(name, settable));
    const std::string what = "parameter '" + name + "' of " + fmu + " (" + toString(v.type) +
                             (v.dimensions.empty() ? "" : ", " + std::to_string(v.size()) + " elements") + ")";
    Param q;
    q.where = w;
    if (v.type == Type::String) {
      if (value.kind != ParamKind::String)
        throw Error(ErrorCode::ParamValue, w, what + " expects a string, written {\"text\": \"...\"}");
      q.is_string = true, q.vr = v.vr, q.text = value.text;
      params_.push_back(std::move(q));
      continue;
    }
    if (!carriedAsDouble(v.type))
      throw Error(ErrorCode::ParamValue, w, what + ": variables of type " + toString(v.type) + " cannot be set by the FMU block");
    if (value.kind == ParamKind::String)
      throw Error(ErrorCode::ParamValue, w, what + " expects a number, not a string");
    const Eigen::MatrixXd& m = value.number;
    if (static_cast<std::size_t>(m.size()) != v.size())
      throw Error(ErrorCode::ParamValue, w,
                  what + " expects " + (v.size() == 1 ? std::string("one number") : std::to_string(v.size()) + " numbers") +
                      ", got " + std::to_string(m.size()));
    const bool integral = v.type != Type::Float64 && v.type != Type::Float32;
    // Row-major for FMI 3 arrays (the standard's order); a matrix written as rows keeps it.
    for (Eigen::Index r = 0; r < m.rows(); ++r)
      for (Eigen::Index c = 0; c < m.cols(); ++c) {
        const double x = m(r, c);
        if (integral && !std::isfinite(x)) throw Error(ErrorCode::ParamValue, w, what + " expects finite values, got " + num(x));
        if (integral && x != std::nearbyint(x))
          throw Error(ErrorCode::ParamValue, w,
                      what + " expects an integer" + (v.type == Type::Boolean ? " (0 or 1) or a boolean" : "") + ", got " + num(x));
        if (v.type == Type::Boolean && x != 0.0 && x != 1.0)
          throw Error(ErrorCode::ParamValue, w, what + " expects true/false (or 0/1), got " + num(x));
        q.values.push_back(x);
      }
    q.set.add(v, 0, v.size());
    params_.push_back(std::move(q));
  }
}

// Opens the FMU of the block's `path` and decides the interface (before the block is made: the
// interface decides its class).
std::shared_ptr<const Opened> openFor(const Params& p) {
  auto o = std::make_shared<Opened>();
  o->fmu_name = p.string("path");
  try {
    o->fmu = openFmu(o->fmu_name);
  } catch (const Error& e) {
    throw atPath(e, p);
  }
  if (!o->fmu.cache_warning.empty()) std::fprintf(stderr, "%s: %s\n", o->fmu_name.c_str(), o->fmu.cache_warning.c_str());
  const ModelDescription& md = o->fmu.description;
  const std::string want = p.string("interface");
  const bool cs = md.co_simulation.present, me = md.model_exchange.present;
  if (!cs && !me)
    throw Error(ErrorCode::Fmu, p.value("path").where,
                o->fmu_name + ": the FMU has neither a model-exchange nor a co-simulation interface (scheduled "
                              "execution is not supported)");
  if (want == "cs" && !cs) p.fail("interface", "FMU '" + o->fmu_name + "' has no co-simulation interface; use \"me\" or \"auto\"");
  if (want == "me" && !me) p.fail("interface", "FMU '" + o->fmu_name + "' has no model-exchange interface; use \"cs\" or \"auto\"");
  o->kind = want == "me" || (want == "auto" && !cs) ? Kind::ModelExchange : Kind::CoSimulation;
  o->iface = o->kind == Kind::ModelExchange ? &o->fmu.description.model_exchange : &o->fmu.description.co_simulation;

  std::map<std::string, std::string> in_names, out_names;
  for (std::size_t i = 0; i < md.variables.size(); ++i) {
    const Variable& v = md.variables[i];
    if ((v.causality != Causality::Input && v.causality != Causality::Output) || !carriedAsDouble(v.type)) continue;
    const bool input = v.causality == Causality::Input;
    const std::string port = portName(v.name);
    auto& seen = input ? in_names : out_names;
    if (auto [it, fresh] = seen.emplace(port, v.name); !fresh)
      throw Error(ErrorCode::Fmu, {},
                  o->fmu_name + ": the " + (input ? "inputs '" : "outputs '") + it->second + "' and '" + v.name +
                      "' have the same port name '" + port + "'");
    if (v.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
      throw Error(ErrorCode::Fmu, {}, o->fmu_name + ": variable '" + v.name + "' has too many elements for a port");
    PortSpec ps{port, static_cast<int>(v.size()), v.description.empty() ? v.name : v.name + ": " + v.description};
    (input ? o->in_ports : o->out_ports).push_back(std::move(ps));
    (input ? o->inputs : o->outputs).push_back(i);
  }
  if (o->kind == Kind::ModelExchange) {
    for (const Unknown& u : md.continuous_state_derivatives) o->states += md.variables[u.variable].size();
    o->indicators = md.number_of_event_indicators;
  }
  return o;
}

superblock::detail::DeclaredType declareFmu() {
  superblock::detail::DeclaredType t = FmuBlock::declare().done();
  std::shared_ptr<const superblock::detail::TypeRules> rules = t.rules;
  t.create = [rules](const Params& p) -> std::unique_ptr<Block> {
    std::shared_ptr<const Opened> o = openFor(p);
    std::unique_ptr<FmuBlock> b = o->kind == Kind::CoSimulation ? std::make_unique<FmuCsBlock>() : std::make_unique<FmuBlock>();
    b->adopt(std::move(o));
    superblock::detail::configure(*b, rules, p);
    b->setup(p);
    superblock::detail::makePorts(*b);
    return b;
  };
  return t;
}

[[maybe_unused]] const bool registered = (superblock::detail::pluginTypes().push_back(&declareFmu), true);

}  // namespace
}  // namespace superblock::fmiblock
