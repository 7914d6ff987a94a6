// Dual time's order in physical time (SolverOptions::time_order, engine/core/bdf.hpp): BDF3's
// accuracy on the AGARD CT5 motion against BDF2's, both against the same converged answer (its
// geometric conservation: Multigrid.UniformFlowStaysUniformOnAMovingMeshInDualTime).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/analysis/first_harmonic.hpp"
#include "engine/flow/euler_solver.hpp"
#include "tests/engine/flow/flow_test_airfoil.hpp"

namespace flutterlab::flow {
namespace {

SolverOptions options(double mach, int levels, int order) {
  SolverOptions o;
  o.freestream = {mach, 0.0};
  o.hinge_x = 0.75;
  o.pitch_axis_x = 0.25;
  o.multigrid.levels = levels;
  o.time_order = order;
  return o;
}

// The CT5 motion (alpha 2.51 sin(omega t), k 0.0814, M 0.755) on the coarse mesh for two cycles from
// the converged steady flow at `steps` steps per cycle, each step's inner residual down 6 orders on
// every level from U_n: the first harmonic of Cl over the second cycle.
double ct5_first_harmonic_cl(int order, int steps) {
  EulerSolver s(naca0012, mesh::o_mesh_preset("coarse"), options(0.755, 4, order));
  const double omega = 2.0 * 0.0814 * 0.755, dt = 2.0 * pi / omega / steps;
  auto pose = [&](double t) {
    SectionPose p;
    p.alpha = 2.51 * deg_to_rad * std::sin(omega * t);
    p.alpha_rate = 2.51 * deg_to_rad * omega * std::cos(omega * t);
    return p;
  };
  s.set_pose(pose(0.0));
  SteadyControls c;
  c.residual_drop_orders = 6.0;
  c.max_iterations = 2000;
  EXPECT_TRUE(s.solve_steady(c, {}).converged);
  std::vector<double> tbar, cl;
  for (int n = 1; n <= 2 * steps; ++n) {
    const SectionPose target = pose(n * dt);
    const InnerConvergence ic =
        s.step_dual_time(dt, InnerIterations{200, 6.0}, [&](const SubiterationInfo&) { return target; });
    EXPECT_TRUE(ic.reached) << "BDF" << order << ", " << steps << " steps, step " << n;
    if (n > steps) {
      tbar.push_back(static_cast<double>(n) / steps);
      cl.push_back(s.loads().cl);
    }
  }
  return std::abs(analysis::first_harmonic(tbar, cl));
}

}  // namespace

TEST(TimeOrder, Bdf3ResolvesTheCt5MotionAtHalfTheStepsOfBdf2) {
  // Both schemes converge to the same first-harmonic lift (160 steps a cycle), BDF2 at second order
  // (the error four times smaller per halving of the step), and BDF3 at 20 steps lies closer to it
  // than BDF2 at 40 (coarse mesh: BDF2 -1.0e-3 at 40, BDF3 -1e-4 at 20).
  const double ref3 = ct5_first_harmonic_cl(3, 160), ref2 = ct5_first_harmonic_cl(2, 160);
  EXPECT_NEAR(ref2, ref3, 1e-4);
  const double e2_20 = ct5_first_harmonic_cl(2, 20) - ref3, e2_40 = ct5_first_harmonic_cl(2, 40) - ref3;
  const double e3_20 = ct5_first_harmonic_cl(3, 20) - ref3;
  EXPECT_NEAR(e2_20 / e2_40, 4.0, 0.6);
  EXPECT_LT(std::abs(e3_20), 0.2 * std::abs(e2_40));
}

}  // namespace flutterlab::flow
