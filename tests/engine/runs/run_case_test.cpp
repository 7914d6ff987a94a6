// run_case's promise about the numbers of a result: histories finite (or not recorded), no infinite
// summary, a NaN summary only where the quantity does not exist for the run (or with a note); a run
// whose state stops being numbers fails with the reason instead of succeeding with nulls.
#include "engine/runs/run_case.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "engine/case/presets.hpp"
#include "engine/core/errors.hpp"

namespace flutterlab::runs {
namespace {

using simulation::RunResult;

// The 64A006 section far above its flutter speed with Theodorsen's aerodynamics grows by e every
// 0.62 tbar (Ubar 4: exact growth 1.606 per tbar); a response has no stop angle, so the state passes
// the largest double near tbar 440. Before, the run "succeeded" with nulls from there on.
TEST(RunCase, TheodorsenResponseThatOverflowsFailsSayingWhatBecameNonFiniteAndWhen) {
  simulation::Case c = simulation::find_preset("open_loop_64a006")->value;
  c.speed.ubar = 4.0;
  c.timeline.tbar_end = 600.0;
  try {
    run_case(simulation::ValidatedCase::validate(c));
    FAIL() << "expected a DivergenceError";
  } catch (const DivergenceError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("became non-finite in the step from tbar 4"), std::string::npos) << m;  // tbar 4xx
  }
  c.timeline.tbar_end = 100.0;  // the same run, shorter: finite, and it succeeds
  const RunResult r = run_case(simulation::ValidatedCase::validate(c));
  EXPECT_GT(r.number("peak_alpha_deg"), 1e30);
}

// The sample of the hardening issue: a Theodorsen closed loop with forgetting factor 0.5 loses the
// flutter. It used to run to tbar 30 and 11,808 deg; it stops at the stop angle like an Euler loop.
TEST(RunCase, LostTheodorsenClosedLoopStopsAtTheStopAngle) {
  simulation::Case c = simulation::find_preset("fig4")->value;
  c.flow.aero_model = simulation::AeroModel::theodorsen;
  c.controller.forgetting_factor = 0.5;
  const RunResult r = run_case(simulation::ValidatedCase::validate(c));
  EXPECT_EQ(r.number("suppressed"), 0.0);
  EXPECT_EQ(r.number("stopped_by_amplitude"), 1.0);
  EXPECT_EQ(r.number("stopped_by_divergence"), 0.0);
  EXPECT_GT(r.number("peak_alpha_deg"), 15.0);
  EXPECT_LT(r.number("peak_alpha_deg"), 16.0);
  EXPECT_LT(r.history->tbar.back(), 30.0);
  bool noted = false;
  for (const std::string& n : r.notes)
    noted = noted || n.find("timeline.stop_alpha_deg") != std::string::npos;
  EXPECT_TRUE(noted);
}

RunResult result_with_history() {
  RunResult r;
  r.history.emplace();
  for (int i = 0; i < 4; ++i) {
    for (auto* column : {&r.history->tbar, &r.history->xi, &r.history->alpha_deg, &r.history->beta_deg,
                         &r.history->cl, &r.history->cm, &r.history->ch})
      column->push_back(0.1 * i);
    for (auto* column : {&r.history->beta_cmd_deg, &r.history->sensor, &r.history->power_coefficient})
      column->push_back(std::numeric_limits<double>::quiet_NaN());  // not recorded (a forced run's)
  }
  return r;
}

// output.history_stride counts time steps: of a history whose rows are every third step (a run
// beyond its memory bound), stride 7 keeps every second row, and the last.
TEST(RunCase, ThinHistoryCountsTheStrideInTimeSteps) {
  RunResult r;
  r.history.emplace();
  r.history->step_stride = 3;
  for (int i = 0; i < 11; ++i)
    for (const auto& [name, column] : r.history->columns()) column->push_back(3.0 * i);
  thin_history(r, 7);
  EXPECT_EQ(r.history->tbar, (std::vector<double>{0, 6, 12, 18, 24, 30}));
  for (const auto& [name, column] : r.history->columns()) EXPECT_EQ(column->size(), 6u) << name;
  thin_history(r, 2);  // less than a row: nothing more
  EXPECT_EQ(r.history->size(), 6u);
}

TEST(RunCase, ResultNumbersAreFiniteOrNotAvailableByDesign) {
  RunResult ok = result_with_history();
  ok.set("cl_max", 0.3);
  ok.set("periodicity", std::numeric_limits<double>::quiet_NaN());  // by design: too few cycles
  ok.set("suppressed", false);
  EXPECT_NO_THROW(check_result_numbers(ok));
  EXPECT_TRUE(ok.notes.empty());

  RunResult partly = result_with_history();
  partly.history->alpha_deg[2] = std::numeric_limits<double>::infinity();
  try {
    check_result_numbers(partly);
    FAIL() << "expected a DivergenceError";
  } catch (const DivergenceError& e) {
    EXPECT_NE(std::string(e.what()).find("alpha_deg is not finite from tbar 0.2"), std::string::npos)
        << e.what();
  }

  RunResult infinite = result_with_history();
  infinite.set("peak_alpha_deg", std::numeric_limits<double>::infinity());
  EXPECT_THROW(check_result_numbers(infinite), DivergenceError);

  RunResult failed = result_with_history();
  failed.set("growth_rate_per_tbar", std::numeric_limits<double>::quiet_NaN());  // not by design
  check_result_numbers(failed);
  ASSERT_EQ(failed.notes.size(), 1u);
  EXPECT_NE(failed.notes[0].find("growth_rate_per_tbar"), std::string::npos) << failed.notes[0];
}

// A dual-time step whose flow fails says where its iterations first left a node unphysical, before
// the multigrid's corrections spread it to every node: for the class of pitching airfoils driven
// past what the flow can carry (the coarse mesh, 15 deg at k 0.0814, M 0.75 to 0.85), the final
// state has every node bad and the place it began a few nodes at or next to the airfoil.
TEST(RunCase, AFailedDualTimeStepSaysWhereItsIterationsFirstLostANode) {
  for (double mach : {0.75, 0.8, 0.85}) {
    simulation::Case c = simulation::find_preset("agard_ct5")->value;
    c.mesh.preset = "coarse";
    c.flow.mach = mach;
    c.motion.pitch_amplitude_deg = 15.0;
    c.motion.cycles = 1.0;
    try {
      run_case(simulation::ValidatedCase::validate(c));
      ADD_FAILURE() << "M " << mach << ": the run was expected to fail";
    } catch (const DivergenceError& e) {
      const std::string m = e.what();
      const std::size_t began = m.find("it began in its iteration ");
      ASSERT_NE(began, std::string::npos) << m;
      int iteration = 0, bad = 0, nodes = 0, i = 0, j = 0;
      ASSERT_EQ(std::sscanf(m.c_str() + began,
                            "it began in its iteration %d, at %d of %d nodes, the first node %*d (i %d, j %d",
                            &iteration, &bad, &nodes, &i, &j),
                5)
          << m;
      EXPECT_EQ(nodes, 64 * 16) << m;
      EXPECT_LE(bad, nodes / 50) << m;  // local: a few nodes
      EXPECT_LE(j, 2) << m;             // at the airfoil, where the shock stands
    }
  }
}

}  // namespace
}  // namespace flutterlab::runs
