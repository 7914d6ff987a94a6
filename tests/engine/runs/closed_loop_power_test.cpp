// The closed loop's flap power against the explicit scheme's (engine/simulation/coupled_run.cpp,
// centre_last_power; docs/engine.md, "The flap's power"). Over fig4's learning phase (tbar 0-5,
// the same random excitation in every run), the flap slews at its rate limit to each command:
// its rate jumps at the sample instants and where a slew arrives. The explicit scheme's thousands of
// steps per tbar are the reference; dual time at 40 and 80 steps per tbar converges to it. With the
// power of the step before's rate alone, the default 40 steps overstated the learning phase's
// power by a third (34 % on this mesh, 18 % at 80 steps: first order in the step).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/case/presets.hpp"
#include "engine/case/validate.hpp"
#include "engine/runs/run_case.hpp"
#include "equations/hinge_power.hpp"

namespace sim = flutterlab::simulation;

namespace {
double learning_phase_power(sim::TimeScheme scheme, int steps_per_tbar) {
  sim::Case c = sim::find_preset("fig4")->value;
  c.mesh.preset = "coarse";
  c.numerics.scheme = scheme;
  c.numerics.steps_per_tbar = steps_per_tbar;
  c.timeline.tbar_end = 5.2;
  const sim::RunResult r = flutterlab::runs::run_case(sim::ValidatedCase::validate(c));
  const double learning_end = r.number("learning_end_tbar");
  EXPECT_NEAR(learning_end, 4.8, 1e-12);
  return flutterlab::equations::time_average(r.history->tbar, r.history->power_coefficient, 0.0, 5.0);
}
}  // namespace

TEST(ClosedLoopPower, TheLearningPhasesPowerConvergesInTheStepToTheExplicitSchemes) {
  const double reference = learning_phase_power(sim::TimeScheme::explicit_rk, 40);
  const double p40 = learning_phase_power(sim::TimeScheme::dual_time, 40);
  const double p80 = learning_phase_power(sim::TimeScheme::dual_time, 80);
  ASSERT_LT(reference, 0.0) << "the flow does work on the flap while it learns";
  const double e40 = std::abs(p40 / reference - 1.0), e80 = std::abs(p80 / reference - 1.0);
  EXPECT_LT(e40, 0.08) << "40 steps per tbar: " << p40 << " against " << reference;
  EXPECT_LT(e80, 0.03) << "80 steps per tbar: " << p80 << " against " << reference;
  EXPECT_LT(e80, 0.5 * e40) << "converging in the step";
}
