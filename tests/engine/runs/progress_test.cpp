// Progress a person can follow (issue 18): every kind reports a named stage and an overall fraction
// that only grows, whatever parts the run is made of (a map's runs, a sweep's points, an Euler
// closed loop's steady start, learning, control and perturbation).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/case/presets.hpp"
#include "engine/runs/run_case.hpp"

using flutterlab::Progress;
using flutterlab::RunControl;
using flutterlab::runs::run_case;
using flutterlab::simulation::AeroModel;
using flutterlab::simulation::Case;
using flutterlab::simulation::CaseKind;

namespace {

std::vector<Progress> reports_of(const Case& c) {
  std::vector<Progress> seen;
  RunControl control;
  control.on_progress = [&](const Progress& p) { seen.push_back(p); };
  run_case(flutterlab::simulation::ValidatedCase::validate(c), control);
  return seen;
}

void expect_growing(const std::vector<Progress>& seen, const std::string& what) {
  ASSERT_FALSE(seen.empty()) << what;
  for (std::size_t i = 1; i < seen.size(); ++i)
    ASSERT_GE(seen[i].fraction, seen[i - 1].fraction - 1e-12)
        << what << ": report " << i << " '" << seen[i].stage << "' after '" << seen[i - 1].stage << "'";
  for (const Progress& p : seen) {
    EXPECT_GE(p.fraction, 0.0);
    EXPECT_LE(p.fraction, 1.0);
    EXPECT_FALSE(p.stage.empty()) << what;
  }
}

bool has_stage(const std::vector<Progress>& seen, const std::string& part) {
  for (const Progress& p : seen)
    if (p.stage.find(part) != std::string::npos) return true;
  return false;
}

Case fig4(AeroModel aero) {
  Case c = flutterlab::simulation::find_preset("fig4")->value;
  c.flow.aero_model = aero;
  return c;
}

}  // namespace

TEST(Progress, AClosedLoopNamesLearningControlAndPerturbationInOrder) {
  const std::vector<Progress> seen = reports_of(fig4(AeroModel::theodorsen));
  expect_growing(seen, "fig4");
  std::vector<std::string> order;
  for (const Progress& p : seen)
    if (order.empty() || order.back() != p.stage) order.push_back(p.stage);
  EXPECT_EQ(order, (std::vector<std::string>{"learning", "control", "perturbation"}));
}

TEST(Progress, AnEulerClosedLoopStartsWithItsSteadyStartAtTheBeginning) {
  Case c = fig4(AeroModel::euler);
  c.mesh.preset = "coarse";
  c.timeline.tbar_end = 6.0;
  const std::vector<Progress> seen = reports_of(c);
  expect_growing(seen, "fig4 Euler coarse");
  ASSERT_TRUE(has_stage(seen, "steady start"));
  EXPECT_EQ(seen.front().stage, "steady start");
  EXPECT_EQ(seen.front().fraction, 0.0);
  EXPECT_TRUE(has_stage(seen, "learning")) << [&] {
    std::string all;
    for (const Progress& p : seen) all += p.stage + "@" + std::to_string(p.fraction) + " ";
    return all.substr(0, 2000);
  }();
}

TEST(Progress, AMapsRunsAndASweepsPointsAddUpToOneFractionThatOnlyGrows) {
  Case map = fig4(AeroModel::theodorsen);
  map.kind = CaseKind::suppression_map;
  map.map.aero_model = AeroModel::theodorsen;
  map.map.beta_max_deg = {1.0, 2.0, 3.0};
  map.map.seeds = 2;
  const std::vector<Progress> runs = reports_of(map);
  expect_growing(runs, "map");
  EXPECT_TRUE(has_stage(runs, "run 1 of 12"));
  EXPECT_TRUE(has_stage(runs, "run 12 of 12"));
  EXPECT_TRUE(has_stage(runs, ": learning"));  // the runs' own stages come through, inside theirs
  EXPECT_EQ(runs.back().fraction, 1.0);

  Case sweep;
  sweep.kind = CaseKind::flutter_sweep;
  sweep.flow.aero_model = AeroModel::theodorsen;
  sweep.sweep.mach = {0.3, 0.5, 0.7};
  const std::vector<Progress> points = reports_of(sweep);
  expect_growing(points, "sweep");
  EXPECT_TRUE(has_stage(points, "Mach 0.5 (point 2 of 3)"));
}

// A full-Euler flutter search, its rounds' trials one after another: the trials by number and
// speed, then the static divergence, in a fraction that only grows.
TEST(Progress, AnEulerFlutterSearchNamesItsTrialsAndOnlyGrows) {
  Case flutter = flutterlab::simulation::find_preset("open_loop_64a006")->value;
  flutter.kind = CaseKind::flutter;
  flutter.flow.aero_model = AeroModel::euler;
  flutter.mesh.preset = "coarse";
  flutter.speed.ubar = 3.0;
  flutter.timeline.tbar_end = 2.0;
  flutter.numerics.steps_per_tbar = 16;
  const std::vector<Progress> trials = reports_of(flutter);
  expect_growing(trials, "flutter");
  EXPECT_TRUE(has_stage(trials, "flutter trial 1 of at most 12 (Ubar 1.8)"));
  EXPECT_TRUE(has_stage(trials, "flutter trial 2 of at most 12 (Ubar 3)"));
  EXPECT_TRUE(has_stage(trials, "static divergence"));
}
