// The work estimate of a case (engine/runs/work_estimate.hpp): linear in each of its factors,
// finite and positive for the presets, of the right order for the paper's Fig. 4 Euler run, and, for
// the time steps, equal to what the runs take (an upper bound for the explicit scheme).
#include "engine/runs/work_estimate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "engine/case/case_fields.hpp"
#include "engine/case/presets.hpp"
#include "engine/case/validate.hpp"
#include "engine/core/types.hpp"
#include "engine/runs/run_case.hpp"

namespace flutterlab::runs {
namespace {

using simulation::AeroModel;
using simulation::Case;
using simulation::CaseKind;

Case preset(const char* name) { return simulation::find_preset(name)->value; }

const WorkTerm& term(const WorkEstimate& e, const std::string& what) {
  for (const WorkTerm& t : e.terms)
    if (t.what == what) return t;
  throw std::runtime_error("no term " + what);
}

bool has_field(const WorkEstimate& e, const std::string& f) {
  return std::find(e.fields.begin(), e.fields.end(), f) != e.fields.end();
}

// fig4: the paper's closed loop with Euler aerodynamics on the paper mesh (128 x 32), dual time.
TEST(WorkEstimate, Fig4EulerIsOfTheOrderOfABillionNodeUpdates) {
  const WorkEstimate e = estimate_work(preset("fig4"));
  // A W cycle on 4 levels costs (5 + 1) + (1/2 + 1/4 + 1/8) (5 + 2) = 12.125 fine-mesh residual
  // evaluations. 4,096 nodes x 1,200 steps (30 tbar x 40) x at most 50 cycles x 12.125 = 2.98e9, the
  // steady start at most 4,096 x 8,000 cycles x 12.125 = 3.97e8, the load response 4,096 x 31 x 20 =
  // 2.5e6: 3.38e9 in all (an upper bound: the steps stop at their residual drop, about 20 cycles).
  EXPECT_EQ(e.mesh_nodes, 4096.0);
  EXPECT_EQ(e.time_steps, 1200.0);
  EXPECT_EQ(e.runs, 1.0);
  EXPECT_EQ(term(e, "time steps").node_updates(), 4096.0 * 1200 * 50 * 12.125);
  EXPECT_EQ(term(e, "steady start").node_updates(), 4096.0 * 8000 * 12.125);
  EXPECT_EQ(term(e, "load response").steps, 2.0 + 29.0);
  EXPECT_NEAR(e.node_updates, 3.38e9, 0.01e9);
  // A single grid: five evaluations per iteration.
  Case single = preset("fig4");
  single.numerics.multigrid_levels = 1;
  EXPECT_EQ(term(estimate_work(single), "time steps").node_updates(), 4096.0 * 1200 * 50 * 5);
  EXPECT_FALSE(e.explicit_bound);
  for (const char* f :
       {"mesh.ni", "mesh.nj", "numerics.steps_per_tbar", "numerics.subiterations", "timeline.tbar_end",
        "numerics.max_iterations", "controller.sample_period_tau", "flow.aero_model"})
    EXPECT_TRUE(has_field(e, f)) << f;
  EXPECT_EQ(e.fields.front(), "mesh.preset");  // the largest term's fields come first
}

TEST(WorkEstimate, EveryPresetHasAFinitePositiveEstimate) {
  for (const simulation::Preset& p : simulation::presets()) {
    const WorkEstimate e = estimate_work(p.value);
    EXPECT_TRUE(std::isfinite(e.node_updates) && std::isfinite(e.time_steps)) << p.name;
    EXPECT_GT(e.node_updates + e.time_steps, 0.0) << p.name;
    EXPECT_GE(e.runs, 1.0) << p.name;
    EXPECT_FALSE(e.fields.empty()) << p.name;
    if (p.value.flow.aero_model == AeroModel::euler)
      EXPECT_GT(e.node_updates, 1e6) << p.name;
    else
      EXPECT_EQ(e.node_updates, 0.0) << p.name;
  }
}

// Doubling one factor doubles the term it multiplies and leaves the others.
TEST(WorkEstimate, GrowsLinearlyInEachFactor) {
  Case base = preset("fig4");
  base.mesh.ni = 64;
  base.mesh.nj = 16;
  base.timeline.tbar_end = 20.0;
  const WorkEstimate e0 = estimate_work(base);
  const double steps0 = term(e0, "time steps").node_updates(),
               start0 = term(e0, "steady start").node_updates();
  struct Factor {
    const char* field;
    void (*twice)(Case&);
    bool scales_start;
  };
  const Factor factors[] = {
      {"mesh.ni", [](Case& c) { c.mesh.ni *= 2; }, true},
      {"mesh.nj", [](Case& c) { c.mesh.nj *= 2; }, true},
      {"numerics.subiterations", [](Case& c) { c.numerics.subiterations *= 2; }, false},
      {"numerics.steps_per_tbar", [](Case& c) { c.numerics.steps_per_tbar *= 2; }, false},
      {"timeline.tbar_end", [](Case& c) { c.timeline.tbar_end *= 2; }, false},
  };
  for (const Factor& f : factors) {
    Case c = base;
    f.twice(c);
    ASSERT_TRUE(simulation::validate(c).empty()) << f.field;
    const WorkEstimate e = estimate_work(c);
    EXPECT_EQ(term(e, "time steps").node_updates(), 2.0 * steps0) << f.field;
    EXPECT_EQ(term(e, "steady start").node_updates(), (f.scales_start ? 2.0 : 1.0) * start0) << f.field;
    EXPECT_TRUE(has_field(e0, f.field)) << f.field;
  }
  Case c = base;
  c.numerics.max_iterations *= 2;
  EXPECT_EQ(term(estimate_work(c), "steady start").node_updates(), 2.0 * start0);

  // The runs of a kind: a map's grid points and seeds, a sweep's Mach numbers.
  Case map = preset("fig4");
  map.kind = CaseKind::suppression_map;
  map.map.beta_max_deg = {1.0, 2.0};
  map.map.sample_period_tau = {0.4 * pi};
  const WorkEstimate m1 = estimate_work(map);
  map.map.seeds = 3;
  const WorkEstimate m3 = estimate_work(map);
  EXPECT_EQ(m3.runs, 3.0 * m1.runs);
  EXPECT_EQ(m3.time_steps, 3.0 * m1.time_steps);
  map.map.beta_max_deg = {1.0, 2.0, 3.0, 4.0};
  EXPECT_EQ(estimate_work(map).time_steps, 6.0 * m1.time_steps);
  EXPECT_TRUE(has_field(m3, "map.seeds"));
  map.map.aero_model = AeroModel::euler;  // one steady start for all points, then their steps
  const WorkEstimate me = estimate_work(map);
  EXPECT_EQ(term(me, "steady start").runs, 1.0);
  EXPECT_EQ(term(me, "time steps").runs, 12.0);

  Case sweep = preset("open_loop_64a006");
  sweep.kind = CaseKind::flutter_sweep;
  sweep.flow.aero_model = AeroModel::euler;
  sweep.sweep.mach = {0.8};
  const WorkEstimate s1 = estimate_work(sweep);
  sweep.sweep.mach = {0.7, 0.8, 0.85};
  const WorkEstimate s3 = estimate_work(sweep);
  EXPECT_EQ(s3.node_updates, 3.0 * s1.node_updates);
  EXPECT_EQ(s1.runs, 12.0);  // the bracket's trials at most
  EXPECT_TRUE(has_field(s3, "sweep.mach"));

  Case steady = preset("naca0012_m080_a125");
  const double steady1 = estimate_work(steady).node_updates;
  steady.numerics.max_iterations /= 2;
  EXPECT_EQ(estimate_work(steady).node_updates, 0.5 * steady1);
  EXPECT_EQ(steady1, 4096.0 * 8000 * 12.125);
}

double history_steps(const simulation::RunResult& r) { return static_cast<double>(r.history->size() - 1); }

// The time steps are those the runs take (Theodorsen and dual time exactly).
TEST(WorkEstimate, TimeStepsAreThoseTheRunsTake) {
  Case loop = preset("fig4");
  loop.flow.aero_model = AeroModel::theodorsen;
  for (double te : {0.4 * pi, 0.8 * pi, 1.0}) {
    loop.controller.sample_period_tau = te;
    loop.timeline.tbar_end = 7.0;  // suppressed or not, not yet stopped
    const simulation::RunResult r = run_case(simulation::ValidatedCase::validate(loop));
    ASSERT_EQ(r.number("stopped_by_amplitude"), 0.0) << te;
    EXPECT_EQ(estimate_work(loop).time_steps, history_steps(r)) << te;
  }
  Case response = preset("open_loop_64a006");
  for (double t : {0.37, 5.0, 20.0}) {
    response.timeline.tbar_end = t;
    EXPECT_EQ(estimate_work(response).time_steps,
              run_case(simulation::ValidatedCase::validate(response)).number("time_steps"))
        << t;
  }
  Case euler = preset("open_loop_64a006");
  euler.flow.aero_model = AeroModel::euler;
  euler.mesh.preset = "coarse";
  euler.timeline.tbar_end = 0.5;
  euler.numerics.subiterations = 4;
  euler.numerics.max_iterations = 300;
  const WorkEstimate e = estimate_work(euler);
  EXPECT_EQ(e.time_steps, run_case(simulation::ValidatedCase::validate(euler)).number("time_steps"));
  EXPECT_EQ(e.mesh_nodes, 64.0 * 16);
}

// Explicit: the stable step is bounded from the mesh; the estimate is at or above what the run takes.
TEST(WorkEstimate, ExplicitStepCountIsAnUpperBoundNotFarAboveTheRun) {
  Case euler = preset("open_loop_64a006");
  euler.flow.aero_model = AeroModel::euler;
  euler.numerics.scheme = simulation::TimeScheme::explicit_rk;
  euler.mesh.preset = "coarse";
  euler.timeline.tbar_end = 0.1;
  euler.numerics.max_iterations = 300;
  const WorkEstimate e = estimate_work(euler);
  EXPECT_TRUE(e.explicit_bound);
  const double actual = run_case(simulation::ValidatedCase::validate(euler)).number("time_steps");
  EXPECT_GE(e.time_steps, actual);
  // Measured 1.65 here; 1.65-1.84 for the 64A006 and 0012 sections at M 0.85 on the coarse and paper
  // meshes (the largest q + c a flow can have, 2.62, against what the flow has where the step is set).
  EXPECT_LE(e.time_steps, 2.0 * actual) << e.time_steps << " against " << actual;
  EXPECT_TRUE(has_field(e, "numerics.cfl_explicit"));

  // At rest the undeformed mesh is used (the deformer is not built); a start pose a hair off rest
  // goes through the deformer and gives the same bound.
  euler.initial = {};
  euler.timeline.tbar_end = 10.0;
  const double at_rest = estimate_work(euler).time_steps;
  euler.initial.alpha_deg = 1e-9;
  EXPECT_NEAR(estimate_work(euler).time_steps / at_rest, 1.0, 1e-3);
}

// The rows of a result's history, written out here as the two rules say (the test's own oracle): the
// run records steps 0, k, 2k, ... and its last (k = ceil(steps / limit)); thin_history keeps rows 0,
// s, 2s, ... and the last, s = max(1, stride / k).
double rows_by_the_rules(long steps, int stride, long limit) {
  const long k = std::max(1L, (steps + limit - 1) / limit);
  std::vector<long> recorded;
  for (long i = 0; i <= steps; ++i)
    if (i % k == 0 || i == steps) recorded.push_back(i);
  const long s = std::max(1L, stride / k);
  if (s <= 1 || recorded.size() < 3) return static_cast<double>(recorded.size());
  double kept = 0.0;
  for (std::size_t r = 0; r < recorded.size(); ++r)
    if (r % s == 0 || r + 1 == recorded.size()) kept += 1.0;
  return kept;
}

TEST(WorkEstimate, HistoryRowsFollowTheRecordingAndTheStrideRules) {
  std::mt19937 rng(17);
  std::uniform_int_distribution<long> steps_of(0, 5000);
  std::uniform_int_distribution<int> stride_of(1, 400);
  std::uniform_int_distribution<long> limit_of(50, 6000);
  for (int trial = 0; trial < 400; ++trial) {
    const long steps = steps_of(rng), limit = limit_of(rng);
    const int stride = trial % 4 == 0 ? 1 : stride_of(rng);
    EXPECT_EQ(history_rows_of(static_cast<double>(steps), stride, limit),
              rows_by_the_rules(steps, stride, limit))
        << steps << " steps, stride " << stride << ", limit " << limit;
  }
  // The server's own bound: CoupledRun keeps every k-th step beyond a million.
  for (long steps : {999'999L, 1'000'000L, 1'000'001L, 2'500'003L})
    for (int stride : {1, 2, 3, 7})
      EXPECT_EQ(history_rows_of(static_cast<double>(steps), stride),
                rows_by_the_rules(steps, stride, 1'000'000))
          << steps << " " << stride;
}

// The estimate's rows are the rows the result's history has, for runs that go to tbar_end: Theodorsen
// responses and closed loops (CoupledRun) over generated timelines and strides, and an Euler forced
// run.
TEST(WorkEstimate, HistoryRowsAreThoseOfTheResult) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> tbar_of(0.3, 7.0);
  const int strides[] = {1, 2, 3, 7, 10, 64, 1000};
  std::uniform_real_distribution<double> period_of(0.05, 3.0);
  for (int trial = 0; trial < 14; ++trial) {
    Case c = preset(trial % 2 == 0 ? "open_loop_64a006" : "fig4");
    c.flow.aero_model = AeroModel::theodorsen;
    c.timeline.tbar_end = tbar_of(rng);
    if (trial % 2 == 1) c.controller.sample_period_tau = period_of(rng);
    c.output.history_stride = strides[trial % 7];
    const simulation::RunResult r = run_case(simulation::ValidatedCase::validate(c));
    ASSERT_EQ(r.number("stopped_by_amplitude"), 0.0) << trial;
    const WorkEstimate e = estimate_work(c);
    EXPECT_EQ(e.history_rows, static_cast<double>(r.history->size()))
        << c.timeline.tbar_end << " tbar at stride " << c.output.history_stride;
    const simulation::ResultTable* samples = r.table("samples");
    EXPECT_EQ(e.sample_rows, samples ? static_cast<double>(samples->rows.size()) : 0.0)
        << c.timeline.tbar_end;
    EXPECT_EQ(e.history_fields.front(), "output.history_stride");
  }
  Case forced = preset("agard_ct5");
  forced.mesh.preset = "coarse";
  forced.numerics.max_iterations = 100;
  forced.numerics.steps_per_tbar = 12;
  forced.motion.cycles = 1.5;
  forced.output.history_stride = 5;
  const simulation::RunResult r = run_case(simulation::ValidatedCase::validate(forced));
  EXPECT_EQ(estimate_work(forced).history_rows, static_cast<double>(r.history->size()));
  // Kinds without a history.
  EXPECT_EQ(estimate_work(preset("naca0012_m080_a125")).history_rows, 0.0);
  Case flutter = preset("open_loop_64a006");
  flutter.kind = CaseKind::flutter;
  EXPECT_EQ(estimate_work(flutter).history_rows, 0.0);
}

}  // namespace
}  // namespace flutterlab::runs
