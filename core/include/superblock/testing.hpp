// superblock::testing: the test kit for block plugins (library Superblock::testing). It runs one
// block type with given parameters and input signals and returns its outputs (Bench), loads and
// runs small diagrams written in a test (Diagram), and checks that the declarations of a plugin's
// block types are consistent (checkConsistency). It uses no test framework: the engine's errors
// are superblock::Error, with their code and location, and a misuse of the kit (a column that was
// not logged) is a superblock::Error too; any framework reports them.
//
//   namespace sbt = superblock::testing;
//   sbt::Bench bench("FirstOrderLag", {{"K", 2.0}, {"tau", 0.5}}, {.plugins = {dir}});
//   sbt::Result y = bench.run({{"u", sbt::constant(1.0)}}, /*t_final=*/1.0, /*step=*/0.01);
//   y.at("y", 1.0);  // the output y at t = 1: 2 (1 - e^-2)
//
// CMake: find_package(Superblock) and target_link_libraries(<test> PRIVATE Superblock::testing).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "superblock/host/block_type.hpp"
#include "superblock/host/diagram.hpp"
#include "superblock/host/engine.hpp"
#include "superblock/host/model.hpp"
#include "superblock/host/registry.hpp"
#include "superblock/sdk/error.hpp"

namespace superblock {
// An ErrorCode prints as its name ("param-value"), in test frameworks' messages too.
inline std::ostream& operator<<(std::ostream& os, ErrorCode code) { return os << toString(code); }
}  // namespace superblock

namespace superblock::testing {

// ---------------------------------------------------------------- block types

// The plugin folders a test loads when it names none: those of $SUPERBLOCK_PLUGIN_PATH, then the
// plugin folder of the libsuperblock the test runs with (<libdir>/superblock/plugins: the build
// tree's in the Superblock build, the install's for a plugin built against an install).
std::vector<std::filesystem::path> defaultPluginFolders();

// A new registry: the core's types and those of `plugins`, loaded in order (a folder: every plugin
// in it; a file: that plugin), or of the default folders when none is given. A path that is
// neither a folder nor a file is Error(Plugin), as is every failure of the plugin loader.
std::unique_ptr<Registry> makeRegistry(const std::vector<std::filesystem::path>& plugins = {});
// The same, made once per process for each list of paths and kept until exit.
const Registry& registry(const std::vector<std::filesystem::path>& plugins = {});

// How a Bench or a Diagram is set up. Fields a Diagram does not use say so.
struct Options {
  // Where the block types come from: plugin folders or files (makeRegistry); none: the default ones.
  std::vector<std::filesystem::path> plugins;
  // Instead of `plugins`: this registry (e.g. one with in-process types, registry.add<T>()). It must
  // outlive the Bench or Diagram.
  const Registry* registry = nullptr;
  // The file the diagram is taken to be: errors name it, and relative paths (Path parameters,
  // sub-diagrams) resolve from its folder.
  std::filesystem::path file = "test.json";
  // Overrides of the diagram: --set VAR=VALUE, t_final, seed (Diagram only).
  LoadOptions load;
  // Bench only: the block's sample_time as written in a diagram (0.01, [0.01, 0.005]); null: none.
  nlohmann::json sample_time;
  // Bench only: the solver ("rk4", "euler", "dopri5"), its tolerances and the run's seed; unset,
  // the diagram defaults.
  std::string solver = "rk4";
  std::optional<double> rtol, atol;
  std::optional<std::uint64_t> seed;
  // Accelerator mode: accelerate() the model before each run (the plan is compiled with the C++
  // compiler and cached; set SUPERBLOCK_CACHE_DIR to keep a test's cache apart).
  bool accelerate = false;
};

// ---------------------------------------------------------------- input signals

// An input of a Bench: a function of time of a fixed width, evaluated at every major step and, unless
// it is held, at every solver stage (it must not allocate if the test counts allocations). A held
// signal keeps its major-step value through the stages, as the std Step does: a jump at a time on
// the grid then happens exactly between two steps.
class Signal {
 public:
  Signal(int width, std::function<void(double t, double* y)> fn, bool held = false);
  int width() const { return width_; }
  bool held() const { return held_; }
  void operator()(double t, double* y) const { fn_(t, y); }

 private:
  int width_;
  std::function<void(double, double*)> fn_;
  bool held_;
};

Signal constant(double value);
Signal constant(std::vector<double> values);
// `before` until t = time, `after` from then on (t >= time); held.
Signal step(double time, double before, double after);
Signal step(double time, std::vector<double> before, std::vector<double> after);
// Linear between the points (t, value), held before the first and after the last; two points at
// one time make a jump (the second holds from that time on). Times must not decrease. Evaluated at
// the stages too: a jump inside a step is seen by that step's later stages.
Signal table(std::vector<std::pair<double, double>> points);
// y = f(t).
Signal function(std::function<double(double t)> f);
// Signals side by side: a signal of the sum of their widths, held when every part is.
Signal concat(std::vector<Signal> parts);

// ---------------------------------------------------------------- results

// One logged element over time.
struct Series {
  std::string name;
  std::vector<double> time, values;

  // The value logged at time t (within 1e-9 s); Error(Usage) when no row was logged then.
  double at(double t) const;
  // The value of the row logged nearest to t.
  double nearest(double t) const;
  // The rows with t0 <= t <= t1 (1e-9 s slack).
  Series window(double t0, double t1) const;
  // Over the rows (Error(Usage) when there are none).
  double min() const;
  double max() const;
  double maxAbs() const;
  double mean() const;
  double rms() const;
};

// A finished run: the logged columns by name ("time", then a name per element: "y" for a signal of
// width 1, "y[0]", "y[1]", ... for wider ones), the metrics, and how it ended.
class Result {
 public:
  explicit Result(RunResult run, std::string block = {});

  const RunResult& raw() const { return run_; }
  bool complete() const { return run_.complete; }
  // Why the run stopped before t_final.
  const std::optional<Error>& error() const { return run_.error; }
  double tEnd() const { return run_.t_end; }
  std::size_t rows() const { return run_.rows(); }
  const std::vector<std::string>& columns() const { return run_.columns; }
  bool has(const std::string& column) const;
  const std::vector<double>& time() const { return time_; }

  // The samples of column `name`; Error(UnknownPort) naming the columns when there is none.
  std::vector<double> column(const std::string& name) const;
  // Element `element` of the logged signal `name`: the column name, or name[element].
  Series series(const std::string& name, int element = 0) const;
  // Its value at time t (Series::at).
  double at(const std::string& name, double t, int element = 0) const;
  // The run.json metrics of the block at `path`; Error(UnknownPort) when it has none.
  const nlohmann::json& metrics(const std::string& path) const;
  // A Bench's run: the metrics of the block under test (null when it has none).
  const nlohmann::json& metrics() const;

  // When the run was accelerated: what accelerate() reported.
  std::optional<AccelerateReport> accelerated;

 private:
  int find(const std::string& name) const;

  RunResult run_;
  std::string block_;
  std::vector<double> time_;
};

// The first difference between two runs, bit for bit (columns, every sample, metrics, how they
// ended), as a sentence; "" when they are the same.
std::string difference(const Result& a, const Result& b);

// ---------------------------------------------------------------- one block

// One block type on a test bench: made with `params` (an object of name: value, as written in a
// diagram; null is none) and, in run(), fed by input signals; every output is logged. Each run
// compiles a new instance.
class Bench {
 public:
  // Loads the block as a diagram would and makes an instance: errors in its parameters (kind,
  // limits, setup()'s checks) are thrown here, located at the bench diagram's /blocks/0.
  Bench(std::string type, nlohmann::json params = nlohmann::json::object(), Options options = {});
  ~Bench();
  Bench(Bench&&) noexcept;
  Bench& operator=(Bench&&) noexcept;

  const BlockTypeInfo& info() const;
  // The instance made from the parameters (the members setup() derived, the declaration's
  // answers before widths are known: feedthrough, state counts, metrics); its ports.
  const Block& instance() const;
  const std::vector<PortSpec>& inputs() const;
  const std::vector<PortSpec>& outputs() const;
  // The block under test's id in the bench diagram (its path in errors and metrics).
  static constexpr const char* kBlock = "block";

  // The bench diagram of run(): the block as /blocks/0, each input fed by a source "in_<port>".
  nlohmann::json diagram(const std::map<std::string, Signal>& inputs, double t_final, double step) const;
  // Feeds each input from the signal of its name and simulates from 0 to t_final with base step
  // `step`; each output is logged under its port name. A missing or unknown input and width errors
  // are thrown (Error, as compile() reports them); a failure during the run ends it and is the
  // result's error(), with the rows before it.
  Result run(const std::map<std::string, Signal>& inputs, double t_final, double step) const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

// ---------------------------------------------------------------- diagrams

// A diagram written in a test or read from a file, loaded and compiled (Error when it does not).
class Diagram {
 public:
  static Diagram fromJson(const nlohmann::json& doc, Options options = {});
  static Diagram fromFile(const std::filesystem::path& file, Options options = {});

  const DiagramNode& node() const { return node_; }
  Model& model() { return *model_; }
  const Registry& registry() const { return *registry_; }
  // Simulates the compiled model (accelerated first when the options say so). A failure during the
  // run is the result's error(), never thrown.
  Result run();

 private:
  Diagram(DiagramNode node, const Registry& registry, Options options);
  DiagramNode node_;
  const Registry* registry_;
  std::unique_ptr<Model> model_;
  Options options_;
};

// Shortcuts: load, compile and run.
Result run(const nlohmann::json& doc, Options options = {});
Result runFile(const std::filesystem::path& file, Options options = {});
// Loads a diagram written in a test without compiling it.
DiagramNode load(const nlohmann::json& doc, const Options& options = {});

// ---------------------------------------------------------------- checks and helpers

// The declaration-consistency check of every block type of plugin `plugin` ("builtin": the core's
// types and those registered in-process) in `registry`: each is documented (category, doc, every
// parameter, port and metric), its derived feedthrough and states are stated, its example loads
// (as if written in `example_file`) and makes an instance whose ports are the declared ones, and
// the plugin's metadata lists exactly the types it registered. One line per problem, none when
// the plugin is consistent.
std::vector<std::string> checkConsistency(const Registry& registry, const std::string& plugin,
                                          const std::filesystem::path& example_file = "example.json");

// The superblock::Error that `fn` throws, which must have `code` when one is given. Nothing thrown,
// or another code, is a std::logic_error that says so (with the error's text).
Error errorOf(const std::function<void()>& fn, std::optional<ErrorCode> code = std::nullopt);

// A fresh folder under the system's temporary folder, removed with its content by the destructor.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "superblock-test");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  // Writes `text` to path()/relative (creating its folders) and returns that path.
  std::filesystem::path write(const std::string& relative, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

// A whole file's bytes; Error(Io) naming it when it cannot be read.
std::string readText(const std::filesystem::path& file);

}  // namespace superblock::testing
