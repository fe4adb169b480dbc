// The plugin's blocks and the thesis superblocks (ctrl.json, adapt2.json, pindx.json) through the
// real loader, compiler and simulator, checked against the kernels run directly.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "adaptive/performance_index.hpp"
#include "adaptive_loop.hpp"
#include "alloc_counter.hpp"
#include "superblock/host/diagram.hpp"
#include "superblock/host/engine.hpp"
#include "superblock/host/model.hpp"
#include "superblock/sdk/error.hpp"
#include "superblock/host/analysis/lti.hpp"
#include "superblock/host/plugin_loader.hpp"
#include "superblock/host/registry.hpp"

namespace {

using nlohmann::json;

const superblock::Registry& registry() {
  static superblock::Registry* r = [] {
    auto* reg = new superblock::Registry;
    superblock::loadPlugin(*reg, SUPERBLOCK_PLUGIN_DIR "/libsuperblock_std.so");
    superblock::loadPlugin(*reg, SUPERBLOCK_PLUGIN_DIR "/libsuperblock_adaptive.so");
    return reg;
  }();
  return *r;
}

// A diagram placed (virtually) in diagrams/thesis/, so "ctrl.json" etc. resolve to the real files.
std::filesystem::path thesisFile(const char* name) {
  return std::filesystem::path(SUPERBLOCK_SOURCE_DIR) / "diagrams" / "thesis" / name;
}

// ["from", "to"] pairs (a braced list of string pairs would become a JSON object).
json connections(std::initializer_list<std::pair<const char*, const char*>> pairs) {
  json a = json::array();
  for (const auto& [from, to] : pairs) a.push_back(json::array({from, to}));
  return a;
}

json flat(const Eigen::MatrixXd& m) {
  json a = json::array();
  for (int r = 0; r < m.rows(); ++r)
    for (int c = 0; c < m.cols(); ++c) a.push_back(m(r, c));
  return a;
}
json rows(const Eigen::MatrixXd& m) {
  json a = json::array();
  for (int r = 0; r < m.rows(); ++r) {
    json row = json::array();
    for (int c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    a.push_back(row);
  }
  return a;
}

// Mach 0.9 airframe (ZOH DiscreteStateSpace) under CTRL with ADAPT2's estimate, started from the
// wrong (Mach 0.3) H0 so that the estimator must adapt; P INDX on reference and response.
json adaptiveLoopDiagram(double t_final, double sf) {
  const auto af = thesis_tables::airframe(thesis_tables::kMach09Derivatives);
  const auto d = superblock::lti::c2d(af.A, af.B, 0.01);
  json points = json::array();
  for (int k = 0; k <= static_cast<int>(std::lround(t_final / 0.01)) + 1; ++k) {
    const double t = k * 0.01;
    const Eigen::Vector2d r = adaptive_test::AdaptiveLoop::reference(t);
    points.push_back({t, r(0), r(1)});
  }
  return {
      {"format", "superblock/1"},
      {"name", "adaptive loop test"},
      {"simulation", {{"t_final", t_final}, {"step", 0.01}, {"solver", "euler"}}},
      {"blocks",
       {{{"id", "ref"}, {"type", "Table"}, {"params", {{"points", points}}}},
        {{"id", "plant"}, {"type", "DiscreteStateSpace"}, {"sample_time", 0.01},
         {"params", {{"A", rows(d.Phi)}, {"B", rows(d.Psi)}, {"C", rows(af.C)}}}},
        {{"id", "A"}, {"type", "Constant"}, {"params", {{"value", flat(af.A)}}}},
        {{"id", "B"}, {"type", "Constant"}, {"params", {{"value", flat(af.B)}}}},
        {{"id", "up"}, {"type", "Constant"}, {"params", {{"value", {1e9, 1e9}}}}},
        {{"id", "lo"}, {"type", "Constant"}, {"params", {{"value", {-1e9, -1e9}}}}},
        {{"id", "ctrl"}, {"type", "SuperBlock"}, {"diagram", "ctrl.json"}, {"sample_time", 0.01}},
        {{"id", "adapt2"}, {"type", "SuperBlock"}, {"diagram", "adapt2.json"}, {"sample_time", 0.01},
         {"params", {{"scale_factor", sf}, {"H0", json(thesis_tables::kMach03B1)}}}},
        {{"id", "pindx"}, {"type", "SuperBlock"}, {"diagram", "pindx.json"}}}},
      {"connections",
       connections({{"ref.y", "ctrl.r"}, {"plant.y", "ctrl.y"}, {"adapt2.H", "ctrl.H"}, {"up.y", "ctrl.pos_upper"},
                    {"lo.y", "ctrl.pos_lower"}, {"ctrl.u", "plant.u"}, {"ctrl.u", "adapt2.u"}, {"plant.y", "adapt2.y"},
                    {"A.y", "adapt2.A"}, {"B.y", "adapt2.B"}, {"ref.y", "pindx.y_model"}, {"plant.y", "pindx.y_host"}})},
      {"log",
       {{{"signal", "adapt2.H"}, {"name", "H"}},
        {{"signal", "adapt2.fault_r"}, {"name", "r"}},
        {{"signal", "ref.y"}, {"name", "ref"}},
        {{"signal", "plant.y"}, {"name", "y"}}}}};
}

superblock::RunResult run(const json& doc, const char* name = "test_loop.json") {
  const superblock::DiagramNode d = superblock::loadDiagram(doc, thesisFile(name), registry());
  auto model = superblock::compile(d, registry());
  return superblock::simulate(*model);
}

int column(const superblock::RunResult& r, const std::string& name) {
  for (std::size_t i = 0; i < r.columns.size(); ++i)
    if (r.columns[i] == name) return static_cast<int>(i);
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST(AdaptiveBlocks, ThesisSuperblocksReproduceTheKernelLoop) {
  // The diagram (DEL U / DEL Y delay chains, feedthrough order CTRL after ADAPT) must give what
  // the kernels give when called directly in the same order.
  const double t_final = 8.0;
  const auto res = run(adaptiveLoopDiagram(t_final, 100.0));
  ASSERT_TRUE(res.complete) << (res.error ? res.error->what() : "");

  adaptive_test::AdaptiveLoop loop;
  loop.change_time = 1e9;
  loop.t_final = t_final;
  loop.id.scale_factor = 100.0;
  loop.id.H0 = thesis_tables::b1Matrix(thesis_tables::kMach03B1);
  const auto kernel = loop.run();

  const json& m = res.metrics.at("adapt2/adapt");
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c)
      EXPECT_NEAR(m["H"][r][c].get<double>(), kernel.H_final(r, c), 1e-9 * std::abs(kernel.H_final(r, c)));
  // It adapted from the Mach 0.3 start to the Mach 0.9 plant, through the fault detector.
  for (int k = 0; k < 4; ++k)
    EXPECT_NEAR(m["H"][k / 2][k % 2].get<double>(), thesis_tables::kMach09B1[k], 1e-3 * std::abs(thesis_tables::kMach09B1[k]));
  EXPECT_NEAR(m["first_fault_time"].get<double>(), kernel.first_fault_time, 1e-9);
  EXPECT_EQ(m["health"]["skipped_updates"].get<int>(), 0);

  // H is H0 until switch-on (2 s), in the logged signal.
  const int h0 = column(res, "H[0]"), t = column(res, "time");
  const std::size_t ncol = res.columns.size();
  for (std::size_t row = 0; row < res.rows(); ++row) {
    if (res.samples[row * ncol + t] > 1.995) break;
    ASSERT_EQ(res.samples[row * ncol + h0], thesis_tables::kMach03B1[0]);
  }
  // CTRL accepted every estimate.
  EXPECT_EQ(res.metrics.at("ctrl/law")["gain_rejections"].get<int>(), 0);

  // P INDX against the kernel on the logged reference and response.
  adaptive::PerformanceIndex p(2);
  const int ref = column(res, "ref[0]"), y = column(res, "y[0]");
  for (std::size_t row = 0; row < res.rows(); ++row) {
    const double* s = &res.samples[row * ncol];
    p.step(s[t], Eigen::Vector2d(s[ref], s[ref + 1]), Eigen::Vector2d(s[y], s[y + 1]));
  }
  const json& pm = res.metrics.at("pindx/pindx");
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(pm["error"][i].get<double>(), p.error()(i), 1e-12);
    EXPECT_NEAR(pm["limit"][i].get<double>(), p.limit()(i), 1e-12);
    EXPECT_EQ(pm["met"][i].get<bool>(), p.met(i));
  }
}

TEST(AdaptiveBlocks, StepLoopDoesNotAllocate) {
  // The compiled adaptive loop, driven pass by pass as simulate() does, with heap allocations
  // counted (malloc interposed: operator new and Eigen both go through it). A and B switch to the
  // Mach 0.3 airframe at 1 s, so ADAPT recomputes its fixed part inside the loop.
  json doc = adaptiveLoopDiagram(3.0, 1.0);
  const auto a3 = thesis_tables::airframe(thesis_tables::kMach03Derivatives);
  doc["blocks"].push_back({{"id", "A3"}, {"type", "Constant"}, {"params", {{"value", flat(a3.A)}}}});
  doc["blocks"].push_back({{"id", "B3"}, {"type", "Constant"}, {"params", {{"value", flat(a3.B)}}}});
  doc["blocks"].push_back({{"id", "chg"}, {"type", "Step"}, {"params", {{"time", 1.0}, {"after", 1.0}}}});
  doc["blocks"].push_back({{"id", "selA"}, {"type", "Switch"}, {"params", {{"threshold", 0.5}}}});
  doc["blocks"].push_back({{"id", "selB"}, {"type", "Switch"}, {"params", {{"threshold", 0.5}}}});
  json conns = json::array();
  for (const auto& c : doc["connections"])
    if (c[1] != "adapt2.A" && c[1] != "adapt2.B") conns.push_back(c);
  for (const auto& c : connections({{"A3.y", "selA.u1"}, {"chg.y", "selA.control"}, {"A.y", "selA.u2"},
                                    {"B3.y", "selB.u1"}, {"chg.y", "selB.control"}, {"B.y", "selB.u2"},
                                    {"selA.y", "adapt2.A"}, {"selB.y", "adapt2.B"}}))
    conns.push_back(c);
  doc["connections"] = conns;
  const superblock::DiagramNode d = superblock::loadDiagram(doc, thesisFile("alloc.json"), registry());
  std::unique_ptr<superblock::Model> m = superblock::compile(d, registry());
  m->initialize();
  const double h = m->baseStep();
  std::size_t allocations = 0;
  {
    testsupport::CountAllocations count;
    for (std::int64_t n = 0; n <= m->finalTick(); ++n) {
      const double t = static_cast<double>(n) * h;
      m->outputs({t, true, n});
      m->updates({t, true, n});
    }
    allocations = count.count();
  }
  EXPECT_EQ(allocations, 0u);
  // The loop ran: the estimator adapted after switch-on, and saw the new plant.
  const int sig = m->findSignal("adapt2/adapt.fault_r");
  ASSERT_GE(sig, 0);
  EXPECT_NE(m->signalValue(sig)(0), 0.0);
}

json adaptWithDelays(int delays, json hagglund_params) {
  json blocks = {{{"id", "u"}, {"type", "Constant"}, {"params", {{"value", {0.1, 0.2}}}}},
                 {{"id", "y"}, {"type", "Constant"}, {"params", {{"value", {0.0, 0.0}}}}},
                 {{"id", "A"}, {"type", "Constant"}, {"params", {{"value", json(std::vector<double>(16, 0.0))}}}},
                 {{"id", "B"}, {"type", "Constant"}, {"params", {{"value", json(std::vector<double>(8, 1.0))}}}},
                 {{"id", "ud"}, {"type", "Mux"}, {"params", {{"widths", json(std::vector<int>(delays, 2))}}}},
                 {{"id", "yd"}, {"type", "Mux"}, {"params", {{"widths", json(std::vector<int>(delays, 2))}}}},
                 {{"id", "adapt"}, {"type", "Hagglund"}, {"sample_time", 0.01}, {"params", hagglund_params}}};
  json conns = connections({{"u.y", "adapt.y"}, {"ud.y", "adapt.u_del"}, {"yd.y", "adapt.y_del"}, {"A.y", "adapt.A"}, {"B.y", "adapt.B"}});
  for (int j = 1; j <= delays; ++j) {
    conns.push_back(json::array({"u.y", "ud.u" + std::to_string(j)}));
    conns.push_back(json::array({"y.y", "yd.u" + std::to_string(j)}));
  }
  return {{"format", "superblock/1"}, {"name", "adapt"}, {"simulation", {{"t_final", 0.05}, {"step", 0.01}}},
          {"blocks", blocks}, {"connections", conns}};
}

std::string failure(const json& doc, superblock::ErrorCode* code = nullptr) {
  try {
    run(doc, "bad.json");
  } catch (const superblock::Error& e) {
    if (code) *code = e.code();
    return e.what();
  }
  return "";
}

TEST(AdaptiveBlocks, ErrorsNameTheParameterOrPort) {
  superblock::ErrorCode code{};
  // Too few delayed samples for order 4.
  std::string msg = failure(adaptWithDelays(3, json::object()), &code);
  EXPECT_EQ(code, superblock::ErrorCode::Width) << msg;
  EXPECT_NE(msg.find("u_del"), std::string::npos) << msg;
  EXPECT_NE(msg.find("adapt"), std::string::npos) << msg;
  // A kernel-side check lands on the parameter's JSON pointer.
  msg = failure(adaptWithDelays(5, {{"a", -1.0}}), &code);
  EXPECT_EQ(code, superblock::ErrorCode::ParamValue) << msg;
  EXPECT_NE(msg.find("/params/a"), std::string::npos) << msg;
  msg = failure(adaptWithDelays(5, {{"order", 3}}), &code);
  EXPECT_NE(msg.find("/params/order"), std::string::npos) << msg;
  EXPECT_NE(msg.find("full-order"), std::string::npos) << msg;
  msg = failure(adaptWithDelays(5, {{"mode", "partial"}}), &code);
  EXPECT_NE(msg.find("mode"), std::string::npos) << msg;
  msg = failure(adaptWithDelays(5, {{"H0", {1.0, 2.0, 3.0}}}), &code);
  EXPECT_NE(msg.find("/params/H0"), std::string::npos) << msg;
  // The same diagram with five delays runs, and the metrics are there.
  const auto ok = run(adaptWithDelays(5, json::object()), "ok.json");
  EXPECT_TRUE(ok.complete);
  EXPECT_TRUE(ok.metrics.at("adapt")["first_fault_time"].is_null());
  // A singular initial H on PorterPI.
  json pi = {{"format", "superblock/1"},
             {"name", "pi"},
             {"simulation", {{"t_final", 0.02}, {"step", 0.01}}},
             {"blocks",
              {{{"id", "c2"}, {"type", "Constant"}, {"params", {{"value", {0.0, 0.0}}}}},
               {{"id", "c4"}, {"type", "Constant"}, {"params", {{"value", {1.0, 2.0, 2.0, 4.0}}}}},
               {{"id", "law"}, {"type", "PorterPI"}, {"sample_time", 0.01}, {"params", {{"H0", {1.0, 2.0, 2.0, 4.0}}}}}}},
             {"connections", connections({{"c2.y", "law.e"}, {"c4.y", "law.H"}, {"c2.y", "law.pos_upper"}, {"c2.y", "law.pos_lower"}})}};
  msg = failure(pi, &code);
  EXPECT_EQ(code, superblock::ErrorCode::ParamValue) << msg;
  EXPECT_NE(msg.find("/params/H0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("singular"), std::string::npos) << msg;
}

// ADAPT's y has one width rule, declared once: m = the rows of C (3 here), in the docs and on the
// instance; a y of another width is an error that gives the rule.
TEST(AdaptiveBlocks, HagglundOutputWidthRuleIsTheRowsOfC) {
  const superblock::BlockTypeInfo* info = registry().find("Hagglund");
  ASSERT_NE(info, nullptr);
  ASSERT_EQ(info->inputs.at(1).name, "y");
  EXPECT_EQ(info->inputs[1].width_rule, "m, the outputs (rows of C)");
  auto doc = [](int y_width) {
    json d = adaptWithDelays(5, {{"C", json::parse("[[1, 0, -1, 0], [0, 0, 0, 1], [0, 1, 0, 0]]")},
                                 {"H0", {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0}}});
    json& b = d["blocks"];  // u, y, A, B, ud, yd, adapt
    b[0]["params"]["value"] = {0.1, 0.2, 0.3};
    b[1]["params"]["value"] = {0.0, 0.0, 0.0};
    b[3]["params"]["value"] = json(std::vector<double>(12, 1.0));  // B: 4 x 3
    b[4]["params"]["widths"] = b[5]["params"]["widths"] = json(std::vector<int>(5, 3));
    b.push_back({{"id", "yk"}, {"type", "Constant"}, {"params", {{"value", json(std::vector<double>(y_width, 0.0))}}}});
    for (auto& c : d["connections"])
      if (c[1] == "adapt.y") c[0] = "yk.y";
    return d;
  };
  const superblock::DiagramNode d = superblock::loadDiagram(doc(3), thesisFile("widths.json"), registry());
  const auto model = superblock::compile(d, registry());
  const superblock::Block& adapt = *model->blocks().at(model->findBlock("adapt")).block;
  EXPECT_EQ(adapt.inputWidth(1), 3);
  EXPECT_EQ(adapt.outputWidth(0), 9);  // H, m x m
  EXPECT_EQ(adapt.outputWidth(3), 9);  // P_diag, b1 mode: m x m parameters
  const std::string msg = failure(doc(2));
  EXPECT_NE(msg.find("input 'y' is fed a signal of width 2 but needs width 3: the width of 'y' is m, the outputs (rows of C) (3)"),
            std::string::npos)
      << msg;
}

TEST(AdaptiveBlocks, MetadataIsComplete) {
  for (const char* type : {"PorterPI", "Hagglund", "PerformanceIndex"}) {
    const superblock::BlockTypeInfo* info = registry().find(type);
    ASSERT_NE(info, nullptr) << type;
    EXPECT_EQ(registry().pluginOf(type), "adaptive");
    EXPECT_EQ(info->sample_time, superblock::SampleTimeRule::Discrete);
    EXPECT_FALSE(info->doc.empty());
    EXPECT_FALSE(info->metrics.empty());
    EXPECT_FALSE(info->example.is_null());
    for (const auto& p : info->params) EXPECT_FALSE(p.doc.empty()) << type << "." << p.name;
    for (const auto& p : info->inputs) EXPECT_FALSE(p.doc.empty()) << type << "." << p.name;
    // The example loads as written.
    json doc = {{"format", "superblock/1"}, {"name", "example"}, {"blocks", {info->example}}};
    EXPECT_NO_THROW(superblock::loadDiagram(doc, thesisFile("example.json"), registry())) << type;
  }
}

}  // namespace
