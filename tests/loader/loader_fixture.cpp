#include "loader_fixture.hpp"

#include <atomic>
#include <fstream>
#include <random>

namespace loader_test {

using namespace superblock;

namespace {

class NullBlock final : public Block {
 public:
  void output(const StepContext&) override {}
};

void addFake(Registry& r, const std::string& type, std::vector<ParamSpec> params) {
  BlockTypeInfo info;
  info.type = type;
  info.category = "test";
  info.params = std::move(params);
  info.create = [](const Params&) { return std::make_unique<NullBlock>(); };
  r.add(std::move(info));
}

ParamSpec spec(std::string name, ParamKind kind, nlohmann::json def,
               std::vector<std::string> choices = {}) {
  ParamSpec s;
  s.name = std::move(name);
  s.kind = kind;
  s.default_value = std::move(def);
  s.choices = std::move(choices);
  return s;
}

ParamSpec withUnit(ParamSpec s, std::string unit) {
  s.unit = std::move(unit);
  return s;
}

}  // namespace

Registry& testRegistry() {
  static Registry* registry = [] {
    auto* r = new Registry();
    addFake(*r, "Gain", {spec("K", ParamKind::Scalar, nullptr)});
    addFake(*r, "Step", {withUnit(spec("time", ParamKind::Scalar, 1.0), "s"), spec("before", ParamKind::Scalar, 0.0),
                         spec("after", ParamKind::Scalar, 1.0)});
    addFake(*r, "TF", {spec("num", ParamKind::Vector, nullptr), spec("den", ParamKind::Vector, nullptr)});
    addFake(*r, "SS", {spec("A", ParamKind::Matrix, nullptr),
                       spec("x0", ParamKind::Vector, nlohmann::json::array({0.0}))});
    addFake(*r, "Table", {spec("file", ParamKind::Path, nullptr),
                          spec("method", ParamKind::String, "linear", {"linear", "nearest", "cubic"})});
    addFake(*r, "Kinds",
            {spec("s", ParamKind::Scalar, 1.5), spec("n", ParamKind::Integer, 3),
             spec("b", ParamKind::Boolean, false), spec("v", ParamKind::Vector, {1, 2}),
             spec("m", ParamKind::Matrix, nlohmann::json::parse("[[1, 0], [0, 1]]")),
             spec("str", ParamKind::String, "abc"), spec("p", ParamKind::Path, "default.csv")});
    addFake(*r, "Sink", {});
    addFake(*r, "Sine", {withUnit(spec("frequency", ParamKind::Scalar, 1.0), "rad/s"),
                         withUnit(spec("phase", ParamKind::Scalar, 0.0), "rad")});
    addFake(*r, "Limit", {withUnit(spec("angle", ParamKind::Scalar, 0.0), "deg")});
    addFake(*r, "Schedule",
            {withUnit(spec("rows", ParamKind::Matrix, nlohmann::json::parse("[[0, 0, 0, 1]]")), "s, s, -, -")});
    return r;
  }();
  return *registry;
}

DiagramNode loadText(const std::string& json, const LoadOptions& options, const std::string& file) {
  return loadDiagram(nlohmann::json::parse(json), file, testRegistry(), options);
}

Error expectError(const std::function<void()>& f, ErrorCode code) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(toString(e.code()), std::string(toString(code))) << e.what();
    return e;
  }
  ADD_FAILURE() << "expected superblock::Error(" << toString(code) << "), nothing was thrown";
  return Error(ErrorCode::Internal, {}, "nothing thrown");
}

std::filesystem::path dataDir() { return LOADER_DATA_DIR; }

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  std::random_device rd;
  path_ = std::filesystem::temp_directory_path() /
          ("superblock_loader_" + std::to_string(rd()) + "_" + std::to_string(counter++));
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

void TempDir::write(const std::string& relative, const std::string& text) const {
  const auto p = path_ / relative;
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

const BlockNode& blockById(const DiagramNode& d, const std::string& id) {
  for (const auto& b : d.blocks)
    if (b.id == id) return b;
  throw std::runtime_error("no block " + id);
}

}  // namespace loader_test
