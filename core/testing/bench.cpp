// One block on a test bench, and diagrams written in tests (superblock/testing.hpp).
#include "superblock/testing.hpp"

#include "superblock/sdk/declare.hpp"
#include "superblock/sdk/step_hints.hpp"

namespace superblock::testing {

namespace {

// The type of the Bench's sources: the output is the test's Signal, bound after compile().
constexpr const char* kSignalType = "superblock.testing.Signal";

class SignalSource final : public Block, public NoUpdate {
 public:
  static auto declare() {
    return Declaration<SignalSource>(kSignalType, "testing", "An input of a test bench: the test's Signal, a function of time.")
        .param("width", &SignalSource::width_, 1, "the signal's width")
        .output("y", "the signal").width("the width parameter", [](const SignalSource& b) { return b.width_; })
        .feedthrough(none)
        .sampleTime(SampleTimeRule::Source);
  }
  void output(const StepContext& ctx) override {
    if (ctx.major || !signal_->held()) (*signal_)(ctx.t, outData(0));
  }
  const Signal* signal_ = nullptr;

 private:
  long width_ = 1;
};

const Registry& baseRegistry(const Options& o) { return o.registry ? *o.registry : registry(o.plugins); }

Result simulateWith(Model& model, const Options& o, std::string block) {
  std::optional<AccelerateReport> report;
  if (o.accelerate) report = accelerate(model);
  Result r(simulate(model), std::move(block));
  r.accelerated = report;
  return r;
}

}  // namespace

// ---------------------------------------------------------------- one block

struct Bench::State {
  Options options;
  std::string type;
  nlohmann::json params;
  Registry registry;  // the plugins' types and the Bench's sources
  const BlockTypeInfo* info = nullptr;
  std::unique_ptr<Block> instance;
};

Bench::Bench(std::string type, nlohmann::json params, Options options)
    : s_(std::make_unique<State>(State{std::move(options), std::move(type), std::move(params), {}, nullptr, nullptr})) {
  if (s_->params.is_null()) s_->params = nlohmann::json::object();
  s_->registry = baseRegistry(s_->options);
  s_->registry.add<SignalSource>();
  nlohmann::json block = {{"id", kBlock}, {"type", s_->type}, {"params", s_->params}};
  if (!s_->options.sample_time.is_null()) block["sample_time"] = s_->options.sample_time;
  const DiagramNode d = loadDiagram(nlohmann::json{{"format", "superblock/1"}, {"blocks", {block}}}, s_->options.file, s_->registry);
  const BlockNode& node = d.blocks.at(0);
  s_->info = &s_->registry.get(s_->type, node.where);
  s_->instance = s_->registry.instantiate(*s_->info, node.params, node.where);
}

Bench::~Bench() = default;
Bench::Bench(Bench&&) noexcept = default;
Bench& Bench::operator=(Bench&&) noexcept = default;

const BlockTypeInfo& Bench::info() const { return *s_->info; }
const Block& Bench::instance() const { return *s_->instance; }
const std::vector<PortSpec>& Bench::inputs() const { return s_->instance->inputs(); }
const std::vector<PortSpec>& Bench::outputs() const { return s_->instance->outputs(); }

nlohmann::json Bench::diagram(const std::map<std::string, Signal>& inputs, double t_final, double step) const {
  using nlohmann::json;
  const Options& o = s_->options;
  json sim = {{"t_final", t_final}, {"step", step}, {"solver", o.solver}};
  if (o.rtol) sim["rtol"] = *o.rtol;
  if (o.atol) sim["atol"] = *o.atol;
  if (o.seed) sim["seed"] = *o.seed;
  json block = {{"id", kBlock}, {"type", s_->type}, {"params", s_->params}};
  if (!o.sample_time.is_null()) block["sample_time"] = o.sample_time;
  json blocks = json::array({block}), connections = json::array(), log = json::array();
  for (const auto& [port, signal] : inputs) {
    blocks.push_back({{"id", "in_" + port}, {"type", kSignalType}, {"params", {{"width", signal.width()}}}});
    connections.push_back({"in_" + port + ".y", std::string(kBlock) + "." + port});
  }
  for (const PortSpec& p : outputs()) log.push_back({{"signal", std::string(kBlock) + "." + p.name}, {"name", p.name}});
  return {{"format", "superblock/1"}, {"name", "bench_" + s_->type}, {"simulation", sim},
          {"blocks", blocks},         {"connections", connections},    {"log", log}};
}

Result Bench::run(const std::map<std::string, Signal>& inputs, double t_final, double step) const {
  const DiagramNode d = loadDiagram(diagram(inputs, t_final, step), s_->options.file, s_->registry);
  std::unique_ptr<Model> m = compile(d, s_->registry);
  for (const auto& [port, signal] : inputs)
    static_cast<SignalSource&>(*m->block(m->findBlock("in_" + port)).block).signal_ = &signal;
  return simulateWith(*m, s_->options, kBlock);
}

// ---------------------------------------------------------------- diagrams

Diagram::Diagram(DiagramNode node, const Registry& registry, Options options)
    : node_(std::move(node)), registry_(&registry), model_(compile(node_, registry)), options_(std::move(options)) {}

Diagram Diagram::fromJson(const nlohmann::json& doc, Options options) {
  const Registry& r = baseRegistry(options);
  DiagramNode d = loadDiagram(doc, options.file, r, options.load);
  return Diagram(std::move(d), r, std::move(options));
}

Diagram Diagram::fromFile(const std::filesystem::path& file, Options options) {
  const Registry& r = baseRegistry(options);
  DiagramNode d = loadDiagram(file, r, options.load);
  return Diagram(std::move(d), r, std::move(options));
}

Result Diagram::run() { return simulateWith(*model_, options_, {}); }

Result run(const nlohmann::json& doc, Options options) { return Diagram::fromJson(doc, std::move(options)).run(); }
Result runFile(const std::filesystem::path& file, Options options) {
  return Diagram::fromFile(file, std::move(options)).run();
}

DiagramNode load(const nlohmann::json& doc, const Options& options) {
  return loadDiagram(doc, options.file, baseRegistry(options), options.load);
}

}  // namespace superblock::testing
