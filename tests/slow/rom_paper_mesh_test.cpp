// Label slow: the reduced-order Euler loads (flow.aero_model euler_rom) against the full Euler solver
// on the paper mesh (issue 17's checks; tens of minutes). Each test runs the full solver itself;
// nothing is compared with the model's own output. Small motions (0.1 deg) where the transonic flow
// is linear, converged dual time for the full solver (80 steps per tbar, inner drop 3); Isogai's
// case A and the closed loops at their presets' amplitudes.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

#include "engine/analysis/first_harmonic.hpp"
#include "engine/case/presets.hpp"
#include "engine/core/types.hpp"
#include "engine/runs/run_case.hpp"
#include "engine/simulation/aero_rom_run.hpp"
#include "engine/simulation/model_store.hpp"

namespace flutterlab::simulation {
namespace {

Case converged_full_euler(Case c) {
  c.flow.aero_model = AeroModel::euler;
  c.numerics.steps_per_tbar = 80;
  c.numerics.subiteration_drop_orders = 3.0;
  c.numerics.subiterations = 80;
  return c;
}

void expect_flutter_agrees(double mach, double tolerance_ubar) {
  Case c = find_preset("open_loop_64a006")->value;
  c.kind = CaseKind::flutter;
  c.flow.mach = mach;
  c.flow.aero_model = AeroModel::euler_rom;
  const RunResult rom = runs::run_case(simulation::ValidatedCase::validate(c));
  Case e = converged_full_euler(c);
  e.initial.alpha_deg = 0.1;
  e.timeline.tbar_end = 6.0;
  e.speed.ubar = mach < 0.5 ? 3.5 : 3.0;
  const RunResult euler = runs::run_case(simulation::ValidatedCase::validate(e));
  std::printf("64A006 M %.2f: euler_rom Ubar_F %.4f (frequency %.4f), full Euler %.4f (%.4f)\n", mach,
              rom.number("flutter_ubar"), rom.number("flutter_frequency_ratio"), euler.number("flutter_ubar"),
              euler.number("flutter_frequency_ratio"));
  EXPECT_NEAR(rom.number("flutter_ubar") / euler.number("flutter_ubar"), 1.0, tolerance_ubar);
  EXPECT_NEAR(rom.number("flutter_frequency_ratio") / euler.number("flutter_frequency_ratio"), 1.0, 0.03);
}

TEST(RomPaperMesh, Naca64A006FlutterAtMach085WithinTwoPerCentOfFullEuler) {
  expect_flutter_agrees(0.85, 0.02);
}
TEST(RomPaperMesh, Naca64A006FlutterAtMach03WithinOnePerCentOfFullEuler) { expect_flutter_agrees(0.3, 0.01); }

TEST(RomPaperMesh, ForcedPitchAndFlapHarmonicsWithinThreePerCentAndThreeDegrees) {
  const Case base = find_preset("open_loop_64a006")->value;
  const rom::AeroRom m = rom_from_result(run_aero_rom(rom_identification_case(base)));
  for (double k : {0.1, 0.2, 0.3, 0.4})
    for (int input : {1, 2}) {
      Case f = converged_full_euler(base);
      f.kind = CaseKind::forced;
      f.motion = {};
      f.motion.pitch_axis_x_over_c = 0.5 * (1.0 + base.structure.a_h);
      f.motion.reduced_frequency = k;
      f.motion.cycles = 3.0;
      (input == 1 ? f.motion.pitch_amplitude_deg : f.motion.flap_amplitude_deg) = 0.1;
      const RunResult r = runs::run_case(simulation::ValidatedCase::validate(f));
      const Eigen::Matrix3cd H = rom::frequency_response(m, 2.0 * k * base.flow.mach);
      const std::vector<double>* loads[3] = {&r.history->cl, &r.history->cm, &r.history->ch};
      for (int y = 0; y < 3; ++y) {
        const std::complex<double> euler =
            analysis::first_harmonic(r.history->tbar, *loads[y]) / (0.1 * deg_to_rad);
        const std::complex<double> model = H(y, input);
        const double phase = std::remainder((std::arg(model) - std::arg(euler)) * rad_to_deg, 360.0);
        std::printf("k %.2f %s load %d: amplitude ratio %.4f, phase %+.2f deg\n", k,
                    input == 1 ? "pitch" : "flap", y, std::abs(model) / std::abs(euler), phase);
        EXPECT_NEAR(std::abs(model) / std::abs(euler), 1.0, 0.03);
        EXPECT_NEAR(phase, 0.0, 3.0);
      }
    }
}

TEST(RomPaperMesh, IsogaiCaseAFlutterSpeedIndexWithinFivePerCentOfFullEuler) {
  for (double mach : {0.75, 0.85}) {
    Case c = find_preset("isogai_case_a")->value;
    c.kind = CaseKind::flutter;
    c.flow.mach = mach;
    c.flow.aero_model = AeroModel::euler_rom;
    const RunResult rom = runs::run_case(simulation::ValidatedCase::validate(c));
    c.flow.aero_model = AeroModel::euler;
    const RunResult euler = runs::run_case(simulation::ValidatedCase::validate(c));
    const double vr = rom.number("flutter_speed_index"), ve = euler.number("flutter_speed_index");
    std::printf("Isogai case A M %.2f: euler_rom V_f %.4f, full Euler %.4f\n", mach, vr, ve);
    EXPECT_NEAR(vr / ve, 1.0, 0.05) << "M " << mach;
  }
}

// Measured 2026-12-24 (the extrapolated start on 2 dual-time levels): fig4 5 of 5 seeds agree
// (tbar_half within 27 %); fig5 only 1 of 5: full Euler suppresses slowly (tbar_half 4.7-7.7) in
// seeds 1, 2, 3 and 5 where the model does not (2026-12-18, from U_n on 4 levels: 2 of 5). Fig. 5's flap
// moves up to 4 deg (beta_max 4, Te 0.8 pi), eight times the 0.5 deg the model is checked for, with the shock
// crossing the hinge: outside the linear model's range. Measured (seed 1, docs/engine.md "Reduced-order
// aerodynamics", Limits): the model and full Euler agree until the flap sits at its limit with the pitch at
// 3-7 deg; there full Euler's loads keep the oscillation bounded and the model's grow past 15 deg (seeds 1,
// 2, 3, 5, before the perturbation). This test fails until the model handles the loads' amplitude dependence;
// issue 17 stays open on it.
TEST(RomPaperMesh, ClosedLoopsFig4AndFig5HaveFullEulersOutcomeInFourOfFiveSeeds) {
  MemoryModelStore models;  // one identification for the ten runs at the condition
  RunControl control;
  control.models = &models;
  for (const char* preset : {"fig4", "fig5"}) {
    int same = 0;
    for (long long seed = 1; seed <= 5; ++seed) {
      Case c = find_preset(preset)->value;
      c.controller.seed = seed;
      c.flow.aero_model = AeroModel::euler_rom;
      const RunResult rom = runs::run_case(simulation::ValidatedCase::validate(c), control);
      c.flow.aero_model = AeroModel::euler;
      const RunResult euler = runs::run_case(simulation::ValidatedCase::validate(c));
      const bool rs = rom.number("suppressed") == 1.0, es = euler.number("suppressed") == 1.0;
      std::printf("%s seed %lld: euler_rom %s (tbar_half %.2f), full Euler %s (%.2f)\n", preset, seed,
                  rs ? "suppressed" : "not suppressed", rom.number("tbar_half"),
                  es ? "suppressed" : "not suppressed", euler.number("tbar_half"));
      same += rs == es ? 1 : 0;
      if (rs && es) {
        EXPECT_NEAR(rom.number("tbar_half") / euler.number("tbar_half"), 1.0, 0.3) << preset << " " << seed;
      }
    }
    EXPECT_GE(same, 4) << preset;
  }
}

}  // namespace
}  // namespace flutterlab::simulation
