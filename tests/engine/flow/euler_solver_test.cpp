#include "engine/flow/euler_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/core/errors.hpp"
#include "tests/engine/flow/flow_test_airfoil.hpp"

namespace flutterlab::flow {
namespace {

SolverOptions options(double mach, double alpha_deg) {
  SolverOptions o;
  o.freestream = {mach, alpha_deg * deg_to_rad};
  o.hinge_x = 0.75;
  o.pitch_axis_x = 0.25;
  return o;
}

double max_deviation_from_freestream(const EulerSolver& s) {
  const Conserved u = s.options().freestream.state();
  double worst = 0.0;
  for (const Conserved& U : s.state())
    for (int q = 0; q < 4; ++q) worst = std::max(worst, std::abs(U[q] - u[q]));
  return worst;
}

// A pose that pitches, plunges and deflects the flap, smoothly in time.
SectionPose wobble(double t) {
  SectionPose p;
  p.alpha = 3.0 * deg_to_rad * std::sin(0.3 * t);
  p.xi = 0.05 * std::sin(0.2 * t + 1.0);
  p.beta = 5.0 * deg_to_rad * std::sin(0.5 * t + 0.3);
  return p;
}

// Geometric conservation: with the airfoil boundary replaced by a far-field boundary, a uniform
// flow is an exact solution, whatever the mesh does.
TEST(EulerSolver, UniformFlowStaysUniformOnTheStaticMesh) {
  SolverOptions o = options(0.7, 2.0);
  o.inner = InnerBoundary::farfield;
  EulerSolver s(naca0012, mesh::o_mesh_preset("coarse"), o);
  for (int it = 0; it < 20; ++it) s.steady_iteration();
  EXPECT_LT(max_deviation_from_freestream(s), 1e-13);
}

TEST(EulerSolver, UniformFlowStaysUniformOnAMovingDeformingMeshWithExplicitSteps) {
  SolverOptions o = options(0.7, 2.0);
  o.inner = InnerBoundary::farfield;
  EulerSolver s(naca0012, mesh::o_mesh_preset("coarse"), o);
  s.set_pose(wobble(0.0));
  // A stable step, and a fast motion so that the mesh moves a lot within the 60 steps.
  const double dt = s.explicit_time_step();
  const double speed_up = 5.0 / (60 * dt);
  for (int step = 0; step < 60; ++step)
    s.step_explicit(dt, [&](const StageInfo& st) { return wobble(speed_up * st.t_stage); });
  EXPECT_GT(std::abs(s.pose().beta), 1.0 * deg_to_rad);  // the mesh really moved
  EXPECT_LT(max_deviation_from_freestream(s), 1e-12);
}

// The largest departure from the freestream after 12 dual-time steps of the wobble on mesh m, the
// airfoil boundary replaced by a far-field one.
double dual_time_deviation_from_freestream(const mesh::OMeshOptions& m) {
  SolverOptions o = options(0.7, 2.0);
  o.inner = InnerBoundary::farfield;
  EulerSolver s(naca0012, m, o);
  s.set_pose(wobble(0.0));
  const double dt = 0.5;
  for (int step = 1; step <= 12; ++step)
    s.step_dual_time(dt, InnerIterations{5, 0.0},
                     [&](const SubiterationInfo& si) { return wobble(si.t_new); });
  return max_deviation_from_freestream(s);
}

TEST(EulerSolver, UniformFlowStaysUniformOnAMovingDeformingMeshWithDualTimeSteps) {
  EXPECT_LT(dual_time_deviation_from_freestream(mesh::o_mesh_preset("coarse")), 1e-12);
}

TEST(EulerSolver, UniformFlowStaysUniformWithTheTrailingEdgeFanFilledInDualTime) {
  mesh::OMeshOptions m = mesh::o_mesh_preset("paper");
  m.trailing_edge_fan_chords = 0.05;
  EXPECT_LT(dual_time_deviation_from_freestream(m), 1e-12);
}

TEST(EulerSolver, Naca0012AtZeroIncidenceHasNoLiftAndNoMoment) {
  EulerSolver s(naca0012, mesh::o_mesh_preset("coarse"), options(0.5, 0.0));
  SteadyControls c;
  c.max_iterations = 1500;
  s.solve_steady(c, {});
  const SectionLoads l = s.loads();
  EXPECT_LT(std::abs(l.cl), 1e-10);
  EXPECT_LT(std::abs(l.cm_quarter), 1e-10);
  EXPECT_LT(std::abs(l.ch), 1e-10);
  EXPECT_GT(l.cd, 0.0);  // spurious entropy, but positive
}

TEST(EulerSolver, SubsonicDensityResidualFallsEightOrders) {
  EulerSolver s(naca0012, mesh::o_mesh_preset("coarse"), options(0.5, 1.25));
  SteadyControls c;
  c.max_iterations = 6000;
  c.residual_drop_orders = 8.0;
  const SteadyResult r = s.solve_steady(c, {});
  EXPECT_TRUE(r.converged);
  EXPECT_GE(r.residual_drop_orders, 8.0);
  // Positive incidence: lift up, and the coarse mesh's lift within 5 % of the converged 0.1798.
  EXPECT_NEAR(s.loads().cl, 0.1798, 0.05 * 0.1798);
}

TEST(EulerSolver, MultigridConvergesSubsonicFlowInFewerCyclesThanTheSingleGrid) {
  auto iterations = [](int levels) {
    SolverOptions o = options(0.5, 1.25);
    o.cfl = 3.0;
    o.multigrid.levels = levels;
    EulerSolver s(naca0012, mesh::o_mesh_preset("coarse"), o);
    SteadyControls c;
    c.max_iterations = 6000;
    c.residual_drop_orders = 8.0;
    const SteadyResult r = s.solve_steady(c, {});
    EXPECT_TRUE(r.converged) << levels;
    EXPECT_NEAR(s.loads().cl, 0.1781, 0.002) << levels;  // the same answer
    return r.iterations;
  };
  EXPECT_LT(iterations(3), iterations(1) / 2);
}

// The coupling contract of euler_solver.hpp: five stage callbacks at t_n + alpha_k dt, the first
// with the loads at the start of the step; one subiteration callback per pseudo-time iteration.
TEST(EulerSolver, CallbacksFollowTheCouplingContract) {
  EulerSolver s(naca0012, mesh::o_mesh_preset("coarse"), options(0.6, 1.0));
  s.set_pose(wobble(0.0));  // no jump in position at the first step
  SteadyControls c;
  c.max_iterations = 300;
  s.solve_steady(c, {});
  const double cl0 = s.loads().cl, dt = s.explicit_time_step();
  std::vector<double> stage_times, stage_cl;
  s.step_explicit(dt, [&](const StageInfo& info) {
    stage_times.push_back(info.t_stage);
    stage_cl.push_back(info.loads.cl);
    return wobble(info.t_stage);
  });
  ASSERT_EQ(stage_times.size(), 5u);
  const double alpha[5] = {0.25, 1.0 / 6.0, 0.375, 0.5, 1.0};
  for (int k = 0; k < 5; ++k) EXPECT_DOUBLE_EQ(stage_times[k], alpha[k] * dt);
  EXPECT_DOUBLE_EQ(stage_cl[0], cl0);
  EXPECT_DOUBLE_EQ(s.time(), dt);
  int calls = 0;
  s.step_dual_time(10 * dt, InnerIterations{7, 0.0}, [&](const SubiterationInfo& info) {
    EXPECT_EQ(info.subiteration, calls);
    EXPECT_DOUBLE_EQ(info.t_new, 11 * dt);
    ++calls;
    return wobble(info.t_new);
  });
  EXPECT_EQ(calls, 7);
  EXPECT_DOUBLE_EQ(s.pose().alpha, wobble(11 * dt).alpha);
}

// trial_subiteration: the loads of a one-sub-iteration dual-time step toward a pose, with the
// solver's state, time and pose left as they were (the coupling measures its predictor with it).
TEST(EulerSolver, TrialSubiterationLeavesTheStateAndEqualsAOneSubiterationStep) {
  EulerSolver s(naca0012, mesh::o_mesh_preset("coarse"), options(0.5, 1.0));
  SteadyControls c;
  c.max_iterations = 300;
  s.solve_steady(c, {});
  const std::vector<Conserved> before = s.state();
  const double t0 = s.time(), dt = 0.5;
  SectionPose target;
  target.alpha = 1.5 * deg_to_rad;
  target.beta = 2.0 * deg_to_rad;
  const SectionLoads trial = s.trial_subiteration(dt, target);
  EXPECT_EQ(s.state(), before);
  EXPECT_DOUBLE_EQ(s.time(), t0);
  EXPECT_DOUBLE_EQ(s.pose().beta, 0.0);
  const SectionLoads rest = s.trial_subiteration(dt, s.pose());
  EXPECT_GT(std::abs(trial.ch - rest.ch), 1e-4)
      << "the flap's motion reaches the hinge moment in one sub-iteration";
  s.step_dual_time(dt, InnerIterations{1, 0.0}, [&](const SubiterationInfo&) { return target; });
  EXPECT_NEAR(s.loads().cl, trial.cl, 1e-7 * std::abs(trial.cl));
  EXPECT_NEAR(s.loads().ch, trial.ch, 1e-7 * std::abs(trial.ch));
}

TEST(EulerSolver, DivergenceSaysWhereAndWhen) {
  SolverOptions o = options(0.8, 1.25);
  o.cfl = 40.0;  // far beyond the stability limit
  EulerSolver s(naca0012, mesh::o_mesh_preset("coarse"), o);
  SteadyControls c;
  c.max_iterations = 2000;
  try {
    s.solve_steady(c, {});
    FAIL() << "expected a DivergenceError";
  } catch (const DivergenceError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("node"), std::string::npos) << m;
    EXPECT_NE(m.find("iteration"), std::string::npos) << m;
  }
}

TEST(EulerSolver, CancellationStopsTheSteadyIterations) {
  EulerSolver s(naca0012, mesh::o_mesh_preset("coarse"), options(0.5, 1.0));
  std::atomic<bool> flag{true};
  RunControl rc;
  rc.cancel = &flag;
  EXPECT_THROW(s.solve_steady({}, rc), Cancelled);
}

TEST(SurfaceLoads, SonicPressureCoefficientAtMach08) {
  // Cp* = 2 / (gamma M^2) (((2 + (gamma - 1) M^2) / (gamma + 1))^3.5 - 1) = -0.4346 at M = 0.8.
  EXPECT_NEAR(sonic_pressure_coefficient(0.8), -0.43456, 1e-4);
}

}  // namespace
}  // namespace flutterlab::flow
