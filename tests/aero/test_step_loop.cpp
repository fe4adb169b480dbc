// The aero blocks allocate nothing in the step loop: the A/C (schedulers with a Mach 0.9 -> 0.3
// step, time-varying airframe, actuators with R/CANC at their limits, monitors) driven through
// major steps and solver stages (states advanced by Euler steps), with the loop counted by an interposed malloc.
#include <gtest/gtest.h>

#include "aero_fixture.hpp"
#include "alloc_counter.hpp"
#include "superblock/host/model.hpp"

namespace {

using nlohmann::json;

TEST(StepLoop, AcAllocatesNothingPerStep) {
  const json d = {
      {"format", "superblock/1"},
      {"simulation", {{"t_final", 1.0}, {"step", 0.001}}},
      {"blocks",
       {{{"id", "cmd"}, {"type", "Table"},
         {"params", {{"points", json::parse("[[0, 30, -30], [0.35, -30, 30]]")}, {"interpolation", "hold"}}}},
        {{"id", "ac"}, {"type", "SuperBlock"}, {"diagram", "ac.json"}, {"params", {{"change_time", 0.1}, {"ramp_time", 0.05}}}}}},
      {"connections", aero_test::links({{"cmd.y", "ac.u"}})}};
  const superblock::DiagramNode node =
      superblock::loadDiagram(d, aero_test::thesisDir() / "aero_test.json", aero_test::registry());
  std::unique_ptr<superblock::Model> m = superblock::compile(node, aero_test::registry());
  m->initialize();
  const double h = m->baseStep();
  std::size_t allocations = 0;
  {
    testsupport::CountAllocations count;
    for (std::int64_t n = 0; n < 400; ++n) {
      const double t = n * h;
      m->outputs({t, true, n});
      m->updates({t, true, n});
      for (double c : {0.5, 1.0, 0.0}) {  // solver stages; the last one is an Euler step
        m->outputs({t + c * h, false, n});
        m->derivatives({t + c * h, false, n});
      }
      auto& x = m->continuousStates();
      const auto& dx = m->stateDerivatives();
      for (std::size_t i = 0; i < x.size(); ++i) x[i] += h * dx[i];
    }
    allocations = count.count();
  }
  EXPECT_EQ(allocations, 0u);
  // The loop did exercise the limits: R/CANC cancelled and the condition changed.
  const int rc = m->findBlock("ac/elevator/limint/rcanc");
  ASSERT_GE(rc, 0);
  EXPECT_GT(m->blocks()[rc].block->metrics().at("cancelling_steps").get<long>(), 0);
  const int cond = m->findSignal("ac.condition");
  ASSERT_GE(cond, 0);
  EXPECT_EQ(m->signalValue(cond)(0), 1.0);
}

}  // namespace
