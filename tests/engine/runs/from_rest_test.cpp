// A case whose section starts at rest (every initial field 0): a free response has no motion to
// measure, so kind response gives no damping estimate (with a note) for every aerodynamic model,
// and an Euler flutter search starts its trials from the paper's 1 deg of pitch (with a note),
// the same search, to the bit, as the case with initial.alpha_deg 1. Before 24 December 2026 the
// Euler response from rest fitted the flow's round-off (peak pitch 2e-14 deg, "unstable", growth
// +0.09 per tbar), and the flutter search over such trials ended at a speed of noise (the 64A006
// at M 0.8 on the coarse mesh: 1.335, where from 1 deg it is 2.327).
#include <gtest/gtest.h>

#include <string>

#include "engine/case/case_fields.hpp"
#include "engine/case/presets.hpp"
#include "engine/runs/flutter.hpp"
#include "engine/runs/response.hpp"
#include "tests/support/notes.hpp"

namespace flutterlab::runs {
namespace {

simulation::Case at_rest_64a006(simulation::AeroModel model) {
  simulation::Case c = simulation::find_preset("open_loop_64a006")->value;
  c.initial = simulation::InitialSpec{};
  c.flow.aero_model = model;
  c.flow.mach = 0.8;
  c.mesh.preset = "coarse";
  return c;
}

}  // namespace

TEST(FromRest, AResponseFromRestGivesNoDampingEstimateForEveryAerodynamicModel) {
  for (simulation::AeroModel model : {simulation::AeroModel::theodorsen, simulation::AeroModel::euler}) {
    simulation::Case c = at_rest_64a006(model);
    c.kind = simulation::CaseKind::response;
    c.speed.ubar = 1.8;
    c.timeline.tbar_end = 3.0;
    const ResponseResult r = run_response(c, {});
    EXPECT_FALSE(r.damping.growth_rate_per_tbar.has_value()) << simulation::to_string(model);
    EXPECT_FALSE(r.damping.unstable.has_value()) << simulation::to_string(model);
    EXPECT_TRUE(test_support::has_note(r.notes, "starts at rest")) << simulation::to_string(model);
  }
  // Any one disturbance is a response to fit.
  simulation::Case c = at_rest_64a006(simulation::AeroModel::theodorsen);
  c.kind = simulation::CaseKind::response;
  c.speed.ubar = 1.8;
  c.initial.xi_rate = 0.01;
  const ResponseResult r = run_response(c, {});
  EXPECT_TRUE(r.damping.growth_rate_per_tbar.has_value());
  EXPECT_FALSE(test_support::has_note(r.notes, "starts at rest"));
}

TEST(FromRest, AnEulerFlutterSearchFromRestIsTheSearchFromOneDegreeOfPitch) {
  simulation::Case rest = at_rest_64a006(simulation::AeroModel::euler);
  rest.kind = simulation::CaseKind::flutter;
  rest.timeline.tbar_end = 3.0;  // short trials: the contract, not the converged speed
  simulation::Case pitched = rest;
  pitched.initial.alpha_deg = flutter_trial_alpha_deg;
  const FlutterResult a = run_flutter(rest, {});
  const FlutterResult b = run_flutter(pitched, {});
  ASSERT_TRUE(a.point.found);
  EXPECT_EQ(a.point.ubar, b.point.ubar);
  EXPECT_EQ(a.point.frequency_ratio, b.point.frequency_ratio);
  EXPECT_TRUE(test_support::has_note(a.notes, "initial is at rest"));
  EXPECT_FALSE(test_support::has_note(b.notes, "initial is at rest"));
  // The trials measured a mode, not round-off: the frequency of the pitch-plunge flutter.
  EXPECT_GT(a.point.frequency_ratio, 0.3);
  EXPECT_LT(a.point.frequency_ratio, 0.6);
}

}  // namespace flutterlab::runs
