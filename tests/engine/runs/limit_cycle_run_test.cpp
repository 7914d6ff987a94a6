// Kind response reports a limit cycle where the pitch grows into one and never where the
// aerodynamics are linear. The paper's NACA 0012 section (open_loop_0012) at M 0.8 with Euler
// aerodynamics, Ubar 4, grows from 1 deg of pitch into a transonic limit-cycle oscillation of about
// 10 deg (coarse mesh; docs/engine.md, Limit cycles); the same section and the 64A006 with
// Theodorsen's theory, at every speed of a sweep through their flutter speeds, are linear: a
// response that grows grows on, one that decays decays, and none is a limit cycle.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/case/presets.hpp"
#include "engine/case/validate.hpp"
#include "engine/runs/run_case.hpp"

namespace sim = flutterlab::simulation;

TEST(LimitCycleRun, TheTransonic0012GrowsIntoALimitCycle) {
  sim::Case c = sim::find_preset("open_loop_0012")->value;
  c.flow.aero_model = sim::AeroModel::euler;
  c.mesh.preset = "coarse";
  c.speed.ubar = 4.0;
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
    }
}
