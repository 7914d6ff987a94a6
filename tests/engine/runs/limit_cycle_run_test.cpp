// Kind response reports a limit cycle where the pitch grows into one, says so where its growth slows
// on the way, and does neither where the aerodynamics are linear. The paper's NACA 0012 section
// (open_loop_0012) at M 0.85 with Euler aerodynamics, Ubar 4, grows from 1 deg of pitch into a transonic
// limit-cycle oscillation of about 10 deg (coarse mesh; docs/engine.md, Limit cycles); the same section and
// the 64A006 with Theodorsen's theory, at every speed of a sweep through their flutter speeds, are linear: a
// response that grows grows on, one that decays decays, and none is a limit cycle.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/case/presets.hpp"
#include "engine/case/validate.hpp"
#include "engine/runs/run_case.hpp"

namespace sim = flutterlab::simulation;

namespace {
// The paper's NACA 0012 section with Euler aerodynamics on the coarse mesh, M 0.85, at `ubar`.
sim::Case transonic_0012(double ubar) {
  sim::Case c = sim::find_preset("open_loop_0012")->value;
  c.flow.aero_model = sim::AeroModel::euler;
  c.mesh.preset = "coarse";
  c.speed.ubar = ubar;
  return c;
}
}  // namespace

TEST(LimitCycleRun, TheTransonic0012GrowsIntoALimitCycle) {
  sim::Case c = transonic_0012(4.0);
  c.numerics.steps_per_tbar = 20;
  c.numerics.min_steps_per_cycle = 0;
  const sim::RunResult r = flutterlab::runs::run_case(sim::ValidatedCase::validate(c));
  EXPECT_EQ(r.number("limit_cycle"), 1.0);
  EXPECT_EQ(r.number("unstable"), 1.0) << "it grew from its disturbance";
  const double amplitude = r.number("limit_cycle_alpha_amplitude_deg");
  EXPECT_GT(amplitude, 5.0 * c.initial.alpha_deg) << "grown well beyond the disturbance";
  EXPECT_LE(amplitude, r.number("peak_alpha_deg"));
  const double f = r.number("limit_cycle_frequency_ratio");
  EXPECT_NEAR(f, r.number("log_decrement_frequency_ratio"), 0.02 * f) << "the pitch's own frequency";
  bool noted = false;
  for (const std::string& n : r.notes) noted = noted || n.find("limit cycle of") != std::string::npos;
  EXPECT_TRUE(noted);
}

// Below the limit cycle's speed the same section grows from 1 deg toward a smaller limit cycle, ever
// more slowly (about 20 % a cycle at first, 2 % over the last half of 20 tbar): not yet one, and the
// damped-sinusoid fit of the record's end (growth 0.003 per tbar) is not the small motion's growth.
TEST(LimitCycleRun, AResponseThatGrowsEverMoreSlowlySaysSo) {
  sim::Case c = transonic_0012(2.86);
  c.timeline.stop_alpha_deg = 20.0;
  const sim::RunResult r = flutterlab::runs::run_case(sim::ValidatedCase::validate(c));
  EXPECT_EQ(r.number("limit_cycle"), 0.0);
  bool noted = false;
  for (const std::string& n : r.notes) noted = noted || n.find("grows ever more slowly") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(LimitCycleRun, ATheodorsenResponseIsNeverALimitCycle) {
  for (const char* preset : {"open_loop_0012", "open_loop_64a006"})
    for (double ubar : {1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 5.0}) {
      sim::Case c = sim::find_preset(preset)->value;
      c.flow.aero_model = sim::AeroModel::theodorsen;
      c.speed.ubar = ubar;
      c.timeline.tbar_end = 30.0;
      const sim::RunResult r = flutterlab::runs::run_case(sim::ValidatedCase::validate(c));
      EXPECT_NE(r.number("limit_cycle"), 1.0) << preset << " at Ubar " << ubar;
      EXPECT_TRUE(std::isnan(r.number("limit_cycle_alpha_amplitude_deg"))) << "absent unless there is one";
      for (const std::string& n : r.notes)
        EXPECT_EQ(n.find("ever more slowly"), std::string::npos)
            << preset << " at Ubar " << ubar << ": " << n;
    }
}

// A flutter search whose trial far above flutter grows into the limit cycle: that trial's growth
// rate is the onset's (the fit of the settled cycle gave 0.002 per tbar), and the result says so.
TEST(LimitCycleRun, AFlutterTrialThatGrowsIntoALimitCycleTakesItsOnsetsGrowth) {
  sim::Case c = transonic_0012(4.0);
  c.kind = sim::CaseKind::flutter;
  c.timeline.stop_alpha_deg = 20.0;
  const sim::RunResult r = flutterlab::runs::run_case(sim::ValidatedCase::validate(c));
  const sim::ResultTable* trials = r.table("trials");
  ASSERT_NE(trials, nullptr);
  ASSERT_EQ(trials->columns.back(), "limit_cycle_alpha_amplitude_deg");
  bool found = false;
  for (const auto& row : trials->rows)
    if (row[0] == 4.0) {
      found = true;
      EXPECT_GT(row[1], 0.1) << "the onset's growth, not the settled cycle's";
      // The trial's limit cycle: the response's at Ubar 4 (10.26 deg, TheTransonic0012GrowsIntoALimitCycle).
      EXPECT_GT(row.back(), 9.0);
      EXPECT_LT(row.back(), 11.5);
    } else if (row[1] < 0.0) {
      EXPECT_TRUE(std::isnan(row.back())) << "a decaying trial has no limit cycle, Ubar " << row[0];
    }
  EXPECT_TRUE(found);
  bool plotted = false;
  for (const sim::TableView& v : trials->views)
    plotted = plotted || v.title.find("Limit-cycle amplitude") != std::string::npos;
  EXPECT_TRUE(plotted);
  bool noted = false;
  for (const std::string& n : r.notes)
    noted = noted || n.find("grew into a limit cycle") != std::string::npos;
  EXPECT_TRUE(noted);
  EXPECT_EQ(r.number("flutter_found"), 1.0);
  EXPECT_LT(r.number("flutter_ubar"), 4.0);
}
