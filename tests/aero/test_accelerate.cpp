// Accelerator mode on the aero blocks: the A/C's fixed-size kernels, R/CANC and the monitor
// inlined, the schedulers called through their guard, give the interpreted run's samples and
// metrics bit for bit, with every solver; an airframe of another size is called, still bit for bit.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "aero_fixture.hpp"
#include "superblock/host/model.hpp"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// Two surfaces, vectorised: rate = 44 (cmd - position), R/CANC at the summing junction before the
// integrator, limits and airframe scheduled from the data file with a ramp of the flight condition.
json actuatorLoop(const std::string& solver, int states) {
  json d = json::parse(R"({
    "format": "superblock/1",
    "simulation": {"t_final": 1.0, "step": 0.001},
    "blocks": [
      {"id": "cmd", "type": "GainScheduler",
       "params": {"values": [[0, 0], [30, -30], [-30, 30], [5, 2]], "schedule": [[0.05, 0.05, 0, 1], [0.4, 0.6, 1, 2], [0.8, 0.8, 2, 3]]}},
      {"id": "up", "type": "GainScheduler", "params": {"file": "data/afti_f16.json", "quantity": "pos_upper", "schedule": [[0.3, 0.5, 0, 1]]}},
      {"id": "lo", "type": "GainScheduler", "params": {"file": "data/afti_f16.json", "quantity": "pos_lower", "schedule": [[0.3, 0.5, 0, 1]]}},
      {"id": "A", "type": "GainScheduler", "params": {"file": "data/afti_f16.json", "quantity": "A", "schedule": [[0.3, 0.5, 0, 1]]}},
      {"id": "B", "type": "GainScheduler", "params": {"file": "data/afti_f16.json", "quantity": "B", "schedule": [[0.3, 0.5, 0, 1]]}},
      {"id": "err", "type": "Sum", "params": {"signs": "+-"}},
      {"id": "bw", "type": "Gain", "params": {"K": 44.0}},
      {"id": "junction", "type": "Sum", "params": {"signs": "++"}},
      {"id": "integ", "type": "Integrator", "params": {"x0": [0.0, 0.0]}},
      {"id": "rcanc", "type": "RateCanceller"},
      {"id": "mon", "type": "ActuatorMonitor", "params": {"rate_limit": [90, 78]}},
      {"id": "airframe", "type": "TimeVaryingStateSpace", "params": {"C": [[1, 0, -1, 0], [0, 0, 0, 1]], "x0": [0.1, 0, 0.2, 0]}}
    ],
    "connections": [
      ["cmd.y", "err.u1"], ["integ.y", "err.u2"], ["err.y", "bw.u"], ["bw.y", "junction.u1"], ["rcanc.cancel", "junction.u2"],
      ["junction.y", "integ.u"], ["bw.y", "rcanc.rate"], ["integ.y", "rcanc.position"], ["up.y", "rcanc.upper"],
      ["lo.y", "rcanc.lower"], ["integ.y", "mon.position"], ["junction.y", "mon.rate"], ["up.y", "mon.upper"],
      ["lo.y", "mon.lower"], ["integ.y", "airframe.u"], ["A.y", "airframe.A"], ["B.y", "airframe.B"]
    ],
    "log": [{"signal": "integ.y"}, {"signal": "junction.y"}, {"signal": "rcanc.cancel"}, {"signal": "up.y"},
            {"signal": "airframe.y"}, {"signal": "airframe.x"}, {"signal": "A.condition"}]
  })");
  d["simulation"]["solver"] = solver;
  if (states == 3) {  // a 3-state airframe with constant matrices
    json& b = d["blocks"];
    b[3] = {{"id", "A"}, {"type", "GainScheduler"}, {"params", {{"values", {{-1, 0.5, 0, 0, -2, 1, 0.2, 0, -0.5}}}}}};
    b[4] = {{"id", "B"}, {"type", "GainScheduler"}, {"params", {{"values", {{1, 0, 0, 1, 0.5, -0.5}}}}}};
    b[11]["params"] = {{"C", {{1, 0, -1}, {0, 1, 0}}}};
  }
  return d;
}

class AeroAccelerated : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    const fs::path cache = fs::path(SUPERBLOCK_BINARY_DIR) / "test-scratch" / "accelerator-aero";
    ::setenv("SUPERBLOCK_CACHE_DIR", cache.c_str(), 1);
  }
  void TearDown() override { ::unsetenv("SUPERBLOCK_CACHE_DIR"); }

  // The interpreted run, and the accelerated one twice (initialize() again, the plan kept).
  superblock::AccelerateReport expectSame(const json& doc) {
    auto load = [&] {
      return superblock::compile(superblock::loadDiagram(doc, aero_test::thesisDir() / "aero_accelerated.json", aero_test::registry()),
                                 aero_test::registry());
    };
    auto ref = load(), fast = load();
    const superblock::AccelerateReport rep = superblock::accelerate(*fast);
    const superblock::RunResult a = superblock::simulate(*ref);
    for (int run = 0; run < 2; ++run) {
      const superblock::RunResult b = superblock::simulate(*fast);
      EXPECT_TRUE(a.complete && b.complete);
      EXPECT_EQ(b.columns, a.columns);
      EXPECT_EQ(b.samples.size(), a.samples.size());
      std::size_t differ = 0;
      for (std::size_t i = 0; i < a.samples.size() && i < b.samples.size(); ++i)
        differ += std::memcmp(&a.samples[i], &b.samples[i], sizeof(double)) != 0;
      EXPECT_EQ(differ, 0u) << "run " << run;
      EXPECT_EQ(b.metrics, a.metrics) << "run " << run;
    }
    // The limits were reached: R/CANC cancelled and the monitor saw time at both limits.
    EXPECT_GT(a.metrics.at("rcanc").at("cancelling_steps").get<long>(), 100);
    for (int k = 0; k < 2; ++k) EXPECT_GT(a.metrics.at("mon").at("time_at_position_limit")[k].get<double>(), 0.05);
    return rep;
  }
};

TEST_P(AeroAccelerated, ActuatorLoopAndAirframeBitForBit) {
  const superblock::AccelerateReport rep = expectSame(actuatorLoop(GetParam(), 4));
  // Only the five schedulers are called: in the major pass through their guard, and at the solver
  // stages (their ramps follow the stage time). Every other method is inlined: the A/C's output
  // and derivatives, R/CANC's output and update, the monitor's output and update.
  EXPECT_EQ(rep.called, 10);
  EXPECT_GE(rep.inlined, 6);
}

TEST_P(AeroAccelerated, OtherAirframeSizeIsCalledStillBitForBit) {
  const superblock::AccelerateReport rep = expectSame(actuatorLoop(GetParam(), 3));
  EXPECT_GT(rep.called, 10);  // the airframe's output and derivatives too
}

INSTANTIATE_TEST_SUITE_P(Solvers, AeroAccelerated, ::testing::Values("rk4", "euler", "dopri5"));

}  // namespace
