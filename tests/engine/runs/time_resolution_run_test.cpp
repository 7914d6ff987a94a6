// numerics.min_steps_per_cycle (engine/runs/response.cpp): an Euler dual-time response whose first
// 2 tbar leave fewer steps per cycle than the minimum runs again at enough, and says so; one that was
// resolved runs as before, to the bit. Coarse mesh, Isogai's case A at M 0.90, where the pitch mode
// runs at 3-5 omega_alpha (9-13 steps per cycle at 40 per tbar), and the 64A006 near flutter (about
// 75 steps per cycle).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/case/presets.hpp"
#include "engine/runs/response.hpp"
#include "tests/support/notes.hpp"

namespace flutterlab::runs {
namespace {

simulation::Case isogai_at(double ubar) {
  simulation::Case c = simulation::find_preset("isogai_case_a")->value;
  c.kind = simulation::CaseKind::response;
  c.mesh.preset = "coarse";
  c.flow.mach = 0.9;
  c.speed.ubar = ubar;
  c.timeline.tbar_end = 3.0;
  return c;
}

TEST(TimeResolutionRun, AnUnresolvedResponseRunsAgainWithAtLeastTheMinimumPerCycle) {
  for (double ubar : {12.0, 22.9}) {
    simulation::Case c = isogai_at(ubar);
    std::vector<Progress> seen;
    RunControl control;
    control.on_progress = [&](const Progress& p) { seen.push_back(p); };
    const ResponseResult r = run_response(c, control);
    const double f = r.damping.frequency_ratio.value();
    EXPECT_GT(r.steps_per_tbar, c.numerics.steps_per_tbar) << "Ubar " << ubar;
    EXPECT_NEAR(r.steps_per_tbar, 2.0 * 3.14159265358979323846 / r.dtau, 1e-9);
    EXPECT_GE(r.steps_per_tbar / f, c.numerics.min_steps_per_cycle) << "Ubar " << ubar << ", f " << f;
    EXPECT_LE(r.steps_per_tbar / f, 1.3 * c.numerics.min_steps_per_cycle) << "Ubar " << ubar << ", f " << f;
    EXPECT_TRUE(test_support::has_note(r.notes, "run again from the start at")) << "Ubar " << ubar;
    EXPECT_FALSE(test_support::has_note(r.notes, "raise numerics.steps_per_tbar")) << "Ubar " << ubar;
    EXPECT_NEAR(r.history->tbar.back(), c.timeline.tbar_end, 1e-6) << "the whole record, at the finer step";
    ASSERT_FALSE(seen.empty());
    for (std::size_t i = 1; i < seen.size(); ++i)
      ASSERT_GE(seen[i].fraction, seen[i - 1].fraction - 1e-12) << "progress only grows: " << seen[i].stage;

    // The same response at the case's step: fewer per cycle, and BDF2's frequency low by about
    // what it puts it low by there.
    c.numerics.min_steps_per_cycle = 0;
    const ResponseResult coarse = run_response(c, RunControl{});
    EXPECT_EQ(coarse.steps_per_tbar, c.numerics.steps_per_tbar);
    const double f_coarse = coarse.damping.frequency_ratio.value();
    EXPECT_LT(c.numerics.steps_per_tbar / f_coarse, 36.0) << "Ubar " << ubar;
    EXPECT_LT(f_coarse, f) << "Ubar " << ubar;
    EXPECT_FALSE(test_support::has_note(coarse.notes, "run again"));
  }
}

TEST(TimeResolutionRun, AResolvedResponseIsTheSameToTheBit) {
  simulation::Case c = simulation::find_preset("open_loop_64a006")->value;
  c.flow.aero_model = simulation::AeroModel::euler;
  c.mesh.preset = "coarse";
  c.speed.ubar = 2.5;
  c.timeline.tbar_end = 3.0;
  const ResponseResult checked = run_response(c, RunControl{});
  c.numerics.min_steps_per_cycle = 0;
  const ResponseResult unchecked = run_response(c, RunControl{});
  EXPECT_EQ(checked.steps_per_tbar, 40.0);
  EXPECT_GT(checked.steps_per_tbar / checked.damping.frequency_ratio.value(), 36.0);
  EXPECT_EQ(checked.history->alpha_deg, unchecked.history->alpha_deg);
  EXPECT_EQ(checked.history->cl, unchecked.history->cl);
  EXPECT_EQ(checked.notes, unchecked.notes);
}

TEST(TimeResolutionRun, Bdf3PutsTheCoupledFrequencyWhereBdf2NeedsTwiceTheSteps) {
  // numerics.time_order 3 in the coupled run (flow and structure): the 64A006 above flutter on the
  // coarse mesh (Ubar 3, 8 tbar from the preset's 1 deg), its fitted frequency at 20 steps per tbar
  // (38 per cycle) against the run at 160 with either scheme. Measured: BDF2 -0.85 % at 20 and
  // -0.17 % at 40, BDF3 +0.03 % at 20 (the scheme's own error at 38 per cycle: BDF2 0.9 %, BDF3
  // 0.02 %).
  simulation::Case c = simulation::find_preset("open_loop_64a006")->value;
  c.flow.aero_model = simulation::AeroModel::euler;
  c.mesh.preset = "coarse";
  c.speed.ubar = 3.0;
  c.timeline.tbar_end = 8.0;
  c.numerics.min_steps_per_cycle = 0;
  auto frequency = [&](int order, int steps) {
    simulation::Case k = c;
    k.numerics.time_order = order;
    k.numerics.steps_per_tbar = steps;
    const ResponseResult r = run_response(k, RunControl{});
    EXPECT_EQ(r.steps_per_tbar, steps);
    EXPECT_NEAR(r.history->tbar.back(), c.timeline.tbar_end, 1e-6) << "the whole record";
    return r.damping.frequency_ratio.value();
  };
  const double f3 = frequency(3, 160), f2 = frequency(2, 160);
  EXPECT_NEAR(f2 / f3, 1.0, 2e-4) << "both schemes resolved at 160";
  const double e2_20 = frequency(2, 20) / f3 - 1.0, e2_40 = frequency(2, 40) / f3 - 1.0;
  const double e3_20 = frequency(3, 20) / f3 - 1.0;
  EXPECT_LT(e2_20, -0.005) << "BDF2 puts it low by about its scheme's error";
  EXPECT_LT(std::abs(e3_20), 0.5 * std::abs(e2_40));
}

}  // namespace
}  // namespace flutterlab::runs
