// Label slow: closed-loop Euler runs on the paper mesh (about 25 s each on two cores; the ensembles
// over 20 learning seeds of Figs. 4, 5 and 6 are about 60 runs).
// The paper's closed-loop runs, Figs. 3-8, with its Euler aerodynamics on the paper mesh (issue 4's
// validation table). The paper's outcomes: Fig. 3 fails; 4 and 5 suppress; 6 suppresses with the
// shock moving about the hinge; 7 suppresses more slowly than 6; 8 more slowly than 4. Figs. 9-10:
// the Fig. 4 case at sea level with a 10-ft chord needs 0.20 hp/ft at tbar 21 and 0.164 hp/ft on
// average over 16.6-28.
//
// The learning period's random flap motion decides some of these runs (the paper's sequence is not
// known), so Figs. 4, 5 and 6 are judged over learning seeds 1-20: at least k of them, k from the
// rate measured over those seeds with the margin stated in tests/validation/closed_loop_ensemble.hpp.
// Four of the paper's claims are not reproduced
// by flutterlab's calibrated plant (README, "Against the paper"; issue 4's closing note): they stay
// here as DISABLED_ tests, runnable with --gtest_also_run_disabled_tests, so that gtest reports them
// on every run and a change that reproduces them shows at once.
// Each run prints its line of the table (suppressed, time to halve, peaks, shock excursion).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "engine/case/presets.hpp"
#include "engine/core/types.hpp"
#include "engine/runs/run_case.hpp"
#include "tests/validation/closed_loop_ensemble.hpp"

namespace flutterlab {
namespace {

double number(const simulation::RunResult& r, const char* name) { return r.number(name); }

/// The preset's run (once per process).
/// The preset's run with learning seed `seed` and, for `spring`, the spring drive (once per process).
const simulation::RunResult& euler_run(const std::string& name, int seed = 1, bool spring = false) {
  static std::map<std::string, simulation::RunResult> done;
  const std::string key = name + " seed " + std::to_string(seed) + (spring ? " spring drive" : "");
  if (auto it = done.find(key); it != done.end()) return it->second;
  simulation::Case c = simulation::find_preset(name)->value;
  c.controller.seed = seed;
  if (spring) c.actuator.drive = simulation::ActuatorDrive::spring;
  simulation::RunResult r = runs::run_case(simulation::ValidatedCase::validate(c), {});
  std::printf(
      "%s: suppressed %g, tbar_half %.3f over [%.3f, %.3f], peak alpha %.3f deg (after the perturbation "
      "%.3f), peak beta %.3f deg, at the position limit %.3f, rate limited %.3f; shock upper %.3f-%.3f, "
      "lower %.3f-%.3f (hinge %.3f)\n",
      key.c_str(), number(r, "suppressed"), number(r, "tbar_half"), number(r, "tbar_half_start"),
      number(r, "tbar_half_end"), number(r, "peak_alpha_deg"), number(r, "alpha_peak_after_perturbation_deg"),
      number(r, "peak_beta_deg"), number(r, "fraction_at_position_limit"), number(r, "fraction_rate_limited"),
      number(r, "shock_upper_min_x_over_c"), number(r, "shock_upper_max_x_over_c"),
      number(r, "shock_lower_min_x_over_c"), number(r, "shock_lower_max_x_over_c"),
      number(r, "hinge_x_over_c"));
  return done[key] = std::move(r);
}

int suppressed_of_twenty(const char* preset) {
  int n = 0;
  for (int seed = 1; seed <= 20; ++seed) n += number(euler_run(preset, seed), "suppressed") == 1.0;
  std::printf("%s, Euler, paper mesh: suppressed in %d of learning seeds 1-20\n", preset, n);
  return n;
}

TEST(PaperClosedLoopEuler, Fig4And5SuppressInAtLeastKOfTwentyLearningSeeds) {
  EXPECT_GE(suppressed_of_twenty("fig4"), closed_loop_ensemble::fig4_euler_k20);
  EXPECT_GE(suppressed_of_twenty("fig5"), closed_loop_ensemble::fig5_euler_k20);
}

// Regression: the paper's claim, that Fig. 6 suppresses, holds in only 5 of learning seeds 1-20 on
// the converged engine (DISABLED_Fig6SuppressesInMostOfTwentyLearningSeeds below), so this checks
// the measured rate (k from it, tests/validation/closed_loop_ensemble.hpp), not the paper. Seeds
// 2, 6, 13, 16 and 18 suppress (time to halve 0.45, 8.59, 7.60, 0.38, 1.39 tbar) and in each the
// upper shock moves across the hinge at 0.75 (seed 2: 0.719-0.771 x/c); the others grow to the
// 15-deg stop. Recorded with build/server/flutterlab run --preset fig6 --set controller.seed=S --quiet.
TEST(PaperClosedLoopEuler,
     RegressionFig6SuppressesInAtLeastKOfTwentyLearningSeedsWithTheShockCrossingTheHinge) {
  bool crossing = false;
  for (int seed = 1; seed <= 20; ++seed) {
    const simulation::RunResult& r = euler_run("fig6", seed);
    if (number(r, "suppressed") == 1.0) crossing = crossing || number(r, "shock_crosses_hinge") == 1.0;
  }
  EXPECT_GE(suppressed_of_twenty("fig6"), closed_loop_ensemble::fig6_euler_k20);
  EXPECT_TRUE(crossing);
}

// Not reproduced: Fig. 6 (suppressed) holds in 5 of learning seeds 1-20 with Euler on the paper mesh
// (2, 6, 13, 16, 18), not in most; it was 11 of 20 before dual time converged each step (30
// single-grid iterations, the residual down as little as 0.4 orders), and those settings give the old
// outcomes of seeds 1-5 again (docs/control.md, "The Euler ensembles on the converged engine").
TEST(PaperClosedLoopEuler, DISABLED_Fig6SuppressesInMostOfTwentyLearningSeeds) {
  EXPECT_GE(suppressed_of_twenty("fig6"), 10);
}

// Not reproduced: the 64A006 flutter at Ubar 3.0 grows 0.061 per tbar with Euler (about 0.11 with
// the flap held), the law's commands stay within about one Te of flap travel, and Fig. 3 is suppressed
// in seeds 1-5 (time to halve 0.62, 3.20, 0.65, 0.64, 0.54 tbar; these measured before dual time
// converged each step, and on the converged engine seed 1 halves in 0.60: docs/validation.md). The
// paper's mechanism appears with Theodorsen's stronger flutter (validation RateLimitMechanism).
TEST(PaperClosedLoopEuler, DISABLED_Fig3FailsWithFourDegreesAtTe1) {
  EXPECT_EQ(number(euler_run("fig3"), "suppressed"), 0.0);
}

// Not reproduced: over seeds 1-5 on the converged engine Fig. 7 is suppressed in 1, seed 2, and not
// more slowly than Fig. 6 (which also wins seed 2 only, in 0.45 tbar; docs/validation.md). Before dual time
// converged each step: Fig. 7 in seeds 2, 4 (Fig. 6: 2, 4, 5), seed 2 in 0.41 tbar (Fig. 6: 0.45),
// seed 4 in 10.53 (Fig. 6: 1.31).
TEST(PaperClosedLoopEuler, DISABLED_Fig7SuppressesMoreSlowlyThanFig6) {
  for (int seed = 1; seed <= 5; ++seed) {
    const simulation::RunResult &r6 = euler_run("fig6", seed), &r7 = euler_run("fig7", seed);
    EXPECT_EQ(number(r7, "suppressed"), 1.0) << "seed " << seed;
    if (number(r6, "suppressed") == 1.0 && number(r7, "suppressed") == 1.0) {
      EXPECT_GT(number(r7, "tbar_half"), number(r6, "tbar_half")) << "seed " << seed;
    }
  }
}

// Not reproduced: with the angle drive delta_n cannot change the motion (fig8 moves exactly as fig4;
// validation ClosedLoopTheodorsen.HingeCorrectionWithAnAngleDrive...), so the claim is tested with
// the spring drive, where the hinge moment loads the flap: there Fig. 8 halves faster (seed 1: 0.55
// tbar against Fig. 4's 1.77 on the converged engine, docs/validation.md; before dual time converged
// each step, seeds 1 / 2: 0.58 / 0.54 against 1.78 / 2.43).
TEST(PaperClosedLoopEuler, DISABLED_Fig8SuppressesMoreSlowlyThanFig4WithTheSpringDrive) {
  for (int seed = 1; seed <= 2; ++seed) {
    const simulation::RunResult &r4 = euler_run("fig4", seed, true), &r8 = euler_run("fig8", seed, true);
    ASSERT_EQ(number(r8, "suppressed"), 1.0) << "seed " << seed;
    ASSERT_EQ(number(r4, "suppressed"), 1.0) << "seed " << seed;
    EXPECT_GT(number(r8, "tbar_half"), number(r4, "tbar_half")) << "seed " << seed;
  }
}

// Not reproduced: the loop halves the response in 0.60 tbar (the paper's in 11.4) and then barely
// moves the flap, so the power at tbar 21 is 0.0002 hp/ft (the paper: 0.20 hp/ft), and the average
// over flutterlab's half-decay interval [17.00, 17.60] is 0.0285 hp/ft (ratio 0.17, inside the
// factor 10; docs/validation.md, seed 1; it was 0.0153 before dual time converged each step, and
// 0.0166 before the power took the mean of the flap's rates either side of an instant: docs/engine.md,
// "The flap's power"). Both of the paper's numbers are checked.
TEST(PaperClosedLoopEuler, DISABLED_Fig4PowerAgainstThePaper) {
  const simulation::RunResult& r = euler_run("fig4");
  // P = 2 rho V^2 b^2 (omega_alpha / 2 pi) x Ch dbeta/dtbar: 1874.05 hp/ft per unit at the paper's numbers.
  const double hp_per_unit = 1874.05;
  const double p21 = hp_per_unit * number(r, "power_coefficient_at_tbar");
  const double pav = hp_per_unit * number(r, "average_power_coefficient");
  std::printf(
      "fig4 power: %.4f hp/ft at tbar 21 (paper 0.20, ratio %.3f); average %.4f hp/ft (paper 0.164, "
      "ratio %.3f) over [%.2f, %.2f] (paper 16.6-28)\n",
      p21, p21 / 0.20, pav, pav / 0.164, number(r, "tbar_half_start"), number(r, "tbar_half_end"));
  // Same order of magnitude as the paper (the interval and the flow differ in detail; the ratio is reported).
  EXPECT_GT(std::abs(pav), 0.164 / 10.0);
  EXPECT_LT(std::abs(pav), 0.164 * 10.0);
  EXPECT_GT(std::abs(p21), 0.20 / 10.0);
  EXPECT_LT(std::abs(p21), 0.20 * 10.0);
}

}  // namespace
}  // namespace flutterlab
