// The FAS multigrid of flow/multigrid.hpp, steady and in dual time: it converges to the single
// grid's answer, at a rate per cycle that hardly depends on the mesh, changes nothing once the fine
// level is converged, keeps a uniform flow uniform on a moving mesh, and dual time iterates to its
// criterion.
#include "engine/flow/multigrid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

#include "engine/flow/euler_solver.hpp"
#include "tests/engine/flow/flow_test_airfoil.hpp"

namespace flutterlab::flow {
namespace {

SolverOptions options(double mach, double alpha_deg, int levels, MultigridCycle cycle = MultigridCycle::w) {
  SolverOptions o;
  o.freestream = {mach, alpha_deg * deg_to_rad};
  o.hinge_x = 0.75;
  o.pitch_axis_x = 0.25;
  o.multigrid.levels = levels;
  o.multigrid.cycle = cycle;
  return o;
}

SteadyResult solve(EulerSolver& s, double orders, int max_iterations) {
  SteadyControls c;
  c.residual_drop_orders = orders;
  c.max_iterations = max_iterations;
  return s.solve_steady(c, {});
}

TEST(Multigrid, LevelsAreEveryOtherNodeDownToSixteenAround) {
  EulerSolver paper(naca0012, mesh::o_mesh_preset("paper"), options(0.5, 0.0, 5));
  EXPECT_EQ(paper.multigrid_levels(), 4);  // 128 x 32, 64 x 17, 32 x 9, 16 x 5; 8 around is too few
  EulerSolver coarse(naca0012, mesh::o_mesh_preset("coarse"), options(0.5, 0.0, 4));
  EXPECT_EQ(coarse.multigrid_levels(), 3);
  EXPECT_DOUBLE_EQ(coarse.options().cfl, default_cfl_multigrid);
  EulerSolver single(naca0012, mesh::o_mesh_preset("coarse"), options(0.5, 0.0, 1));
  EXPECT_DOUBLE_EQ(single.options().cfl, default_cfl_single_grid);
}

// The converged answer is the fine level's: the coarse levels only speed the iterations up.
TEST(Multigrid, ConvergesToTheSingleGridAnswerInAFractionOfTheIterations) {
  for (const double mach : {0.5, 0.8}) {
    EulerSolver single(naca0012, mesh::o_mesh_preset("coarse"), options(mach, 1.25, 1));
    EulerSolver multi(naca0012, mesh::o_mesh_preset("coarse"), options(mach, 1.25, 4));
    const SteadyResult a = solve(single, 8.0, 20000), b = solve(multi, 8.0, 2000);
    ASSERT_TRUE(a.converged) << mach;
    ASSERT_TRUE(b.converged) << mach;
    EXPECT_NEAR(multi.loads().cl, single.loads().cl, 1e-4) << mach;
    EXPECT_NEAR(multi.loads().cd, single.loads().cd, 1e-4) << mach;
    EXPECT_NEAR(multi.loads().cm_quarter, single.loads().cm_quarter, 1e-4) << mach;
    EXPECT_LT(b.iterations * 5, a.iterations)
        << mach << ": " << b.iterations << " cycles, " << a.iterations << " single-grid iterations";
  }
}

// The mark of multigrid working: doubling the mesh in both directions hardly changes the cycles
// (a single grid needs about twice the iterations).
TEST(Multigrid, CyclesHardlyGrowWhenTheMeshIsDoubled) {
  EulerSolver coarse(naca0012, mesh::o_mesh_preset("coarse"), options(0.8, 1.25, 4));
  EulerSolver paper(naca0012, mesh::o_mesh_preset("paper"), options(0.8, 1.25, 4));
  const SteadyResult a = solve(coarse, 6.0, 1000), b = solve(paper, 6.0, 1000);
  ASSERT_TRUE(a.converged);
  ASSERT_TRUE(b.converged);
  EXPECT_LT(b.iterations, 1.5 * a.iterations)
      << a.iterations << " cycles on 64 x 16, " << b.iterations << " on 128 x 32";
}

// The same on meshes with the trailing edge's fan (mesh.trailing_edge_fan_chords), whose slivers at
// the trailing edge take more residual smoothing (multigrid_options.hpp, multigrid_smoothing_cfl_fan):
// with the default mesh's, the W cycle stalled from 256 points around (0.08 orders in 600 cycles).
TEST(Multigrid, CyclesHardlyGrowWhenAMeshWithTheTrailingEdgeFanIsDoubled) {
  for (const double fan : {0.05, 0.1}) {
    mesh::OMeshOptions paper = mesh::o_mesh_preset("paper"), fine = mesh::o_mesh_preset("fine");
    paper.trailing_edge_fan_chords = fine.trailing_edge_fan_chords = fan;
    EulerSolver a(naca0012, paper, options(0.8, 1.25, 4)), b(naca0012, fine, options(0.8, 1.25, 4));
    const SteadyResult ra = solve(a, 6.0, 600), rb = solve(b, 6.0, 600);
    ASSERT_TRUE(ra.converged) << fan << ": " << ra.residual_drop_orders << " orders in 600 cycles";
    ASSERT_TRUE(rb.converged) << fan << ": " << rb.residual_drop_orders << " orders in 600 cycles";
    EXPECT_LT(rb.iterations, 1.5 * ra.iterations)
        << fan << ": " << ra.iterations << " cycles on 128 x 32, " << rb.iterations << " on 256 x 64";
    EXPECT_EQ(rb.restarts, 0) << fan;
  }
}

// Meshes of more than 256 points around, whose 4-level W cycle diverged from the impulsive start
// with the rule's smoothing (eps 0.25; 512 x 128 in cycle 74, then solved again with a ramp in
// 433 cycles), converge from it with eps 0.7 (multigrid_options.hpp, fine_mesh_smoothing_epsilon).
TEST(Multigrid, MeshesOfMoreThan256PointsAroundConvergeFromTheImpulsiveStart) {
  for (const auto& [ni, nj] : {std::pair{384, 96}, std::pair{512, 128}}) {
    mesh::OMeshOptions m = mesh::o_mesh_preset("paper");
    m.ni = ni;
    m.nj = nj;
    EulerSolver s(naca0012, m, options(0.8, 1.25, 4));
    const SteadyResult r = solve(s, 6.0, 600);
    EXPECT_TRUE(r.converged) << ni << ": " << r.residual_drop_orders << " orders in " << r.iterations;
    EXPECT_EQ(r.restarts, 0) << ni << ": diverged in cycle " << r.diverged_at_iteration;
    // The lift of the family (docs/engine.md, grid convergence: 0.368038 on 256 x 64, 0.369141 on
    // 512 x 128), not a stalled flow's.
    EXPECT_NEAR(s.loads().cl, 0.3685, 0.001) << ni;
  }
}

TEST(Multigrid, VCyclesConvergeToo) {
  EulerSolver s(naca0012, mesh::o_mesh_preset("coarse"), options(0.5, 1.25, 3, MultigridCycle::v));
  const SteadyResult r = solve(s, 6.0, 3000);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(s.loads().cl, 0.178, 0.002);
}

// FAS: with the fine level converged the forcing term makes every coarse level's problem already
// solved, so a cycle leaves the solution where it is.
TEST(Multigrid, ACycleChangesNothingOnceTheFineLevelIsConverged) {
  EulerSolver s(naca0012, mesh::o_mesh_preset("coarse"), options(0.8, 1.25, 3));
  ASSERT_TRUE(solve(s, 11.0, 3000).converged);
  const std::vector<Conserved> before = s.state();
  s.steady_iteration();
  double change = 0.0;
  for (std::size_t n = 0; n < before.size(); ++n)
    for (int q = 0; q < 4; ++q) change = std::max(change, std::abs(s.state()[n][q] - before[n][q]));
  EXPECT_LT(change, 1e-9);
}

// Geometric conservation on every level: the coarse levels' moving faces keep a uniform flow, with
// BDF2 and BDF3 (SolverOptions::time_order), on a single grid and on three levels.
TEST(Multigrid, UniformFlowStaysUniformOnAMovingMeshInDualTime) {
  for (int levels : {1, 3})
    for (int order : {2, 3}) {
      SolverOptions o = options(0.7, 2.0, levels);
      o.inner = InnerBoundary::farfield;
      o.time_order = order;
      EulerSolver s(naca0012, mesh::o_mesh_preset("coarse"), o);
      auto wobble = [](double t) {
        SectionPose p;
        p.alpha = 3.0 * deg_to_rad * std::sin(0.3 * t);
        p.xi = 0.05 * std::sin(0.2 * t + 1.0);
        p.beta = 5.0 * deg_to_rad * std::sin(0.5 * t + 0.3);
        return p;
      };
      s.set_pose(wobble(0.0));
      for (int step = 1; step <= 12; ++step)
        s.step_dual_time(0.5, InnerIterations{5, 0.0},
                         [&](const SubiterationInfo& si) { return wobble(si.t_new); });
      const Conserved u = o.freestream.state();
      double worst = 0.0;
      for (const Conserved& U : s.state())
        for (int q = 0; q < 4; ++q) worst = std::max(worst, std::abs(U[q] - u[q]));
      EXPECT_LT(worst, 1e-12) << levels << " levels, BDF" << order;
    }
}

// The CT5 motion on the coarse mesh in dual time, 24 steps per cycle, `steps` steps from the
// converged steady flow; each step's inner convergence.
std::vector<InnerConvergence> ct5_steps(EulerSolver& s, int steps, const InnerIterations& inner) {
  const double omega = 2.0 * 0.0814 * 0.755, dt = 2.0 * pi / omega / 24;
  auto pose = [&](double t) {
    SectionPose p;
    p.alpha = 2.51 * deg_to_rad * std::sin(omega * t);
    return p;
  };
  s.set_pose(pose(0.0));
  solve(s, 6.0, 2000);
  std::vector<InnerConvergence> out;
  for (int n = 1; n <= steps; ++n) {
    const SectionPose target = pose(n * dt);
    out.push_back(s.step_dual_time(dt, inner, [&](const SubiterationInfo&) { return target; }));
  }
  return out;
}

// Dual time converged by a criterion: every step iterates until its residual fell the asked orders
// (and says so), in fewer iterations than the cap, and a tighter criterion changes the loads less
// than a looser one does.
TEST(Multigrid, DualTimeStepsIterateToTheirResidualDrop) {
  auto run = [](double orders, int levels, std::vector<InnerConvergence>* steps) {
    EulerSolver s(naca0012, mesh::o_mesh_preset("coarse"), options(0.755, 0.0, levels));
    const std::vector<InnerConvergence> c = ct5_steps(s, 8, InnerIterations{levels > 1 ? 200 : 3000, orders});
    if (steps) *steps = c;
    return s.loads().cl;
  };
  std::vector<InnerConvergence> steps;
  const double cl3 = run(3.0, 3, &steps);
  for (const InnerConvergence& c : steps) {
    EXPECT_TRUE(c.reached);
    EXPECT_GE(c.drop_orders, 3.0);
    EXPECT_LT(c.iterations, 200);
  }
  const double cl2 = run(2.0, 3, nullptr), cl6 = run(6.0, 3, nullptr);
  EXPECT_LT(std::abs(cl3 - cl6), std::abs(cl2 - cl6) + 1e-9);
  EXPECT_LT(std::abs(cl3 - cl6), 1e-3 * std::abs(cl6));
  // The single grid's converged answer is the same flow.
  EXPECT_NEAR(run(6.0, 1, nullptr), cl6, 1e-4 * std::abs(cl6));
}

// On a mesh with the trailing edge's fan (mesh.trailing_edge_fan_chords) the dual-time cycles stalled,
// every step at its cap 0.1-0.3 orders down (AGARD CT5, paper mesh). There the multigrid now smooths
// its residuals more (multigrid_options.hpp, multigrid_smoothing_cfl_fan), and the dual-time stages
// smooth the local update rather than the left-hand side, whose flux balances scale with node areas
// that change by orders of magnitude from node to node behind the trailing edge (pseudo_time.hpp).
// Every step reaches its drop in about the default mesh's cycles, and a tighter drop moves the
// flow as little as it does there: over fan lengths and the coarse and paper meshes.
TEST(Multigrid, DualTimeCyclesReachTheirDropOnMeshesWithTheTrailingEdgeFan) {
  auto run = [](const char* preset, double fan, double orders, std::vector<InnerConvergence>* steps) {
    mesh::OMeshOptions m = mesh::o_mesh_preset(preset);
    m.trailing_edge_fan_chords = fan;
    EulerSolver s(naca0012, m, options(0.755, 0.0, 4));
    const std::vector<InnerConvergence> c = ct5_steps(s, 6, InnerIterations{orders > 2.0 ? 200 : 50, orders});
    if (steps) *steps = c;
    return s.loads().cl;
  };
  auto mean_iterations = [](const std::vector<InnerConvergence>& steps) {
    double sum = 0.0;
    for (const InnerConvergence& c : steps) sum += c.iterations;
    return sum / static_cast<double>(steps.size());
  };
  for (const char* preset : {"coarse", "paper"}) {
    std::vector<InnerConvergence> plain;
    run(preset, 0.0, 2.0, &plain);
    for (const double fan : {0.02, 0.05, 0.1, 0.2}) {
      std::vector<InnerConvergence> steps;
      run(preset, fan, 2.0, &steps);
      for (const InnerConvergence& c : steps) {
        EXPECT_TRUE(c.reached) << preset << " fan " << fan << ": " << c.drop_orders << " orders in "
                               << c.iterations;
        EXPECT_GE(c.drop_orders, 2.0) << preset << " fan " << fan;
      }
      EXPECT_LT(mean_iterations(steps), 1.5 * mean_iterations(plain))
          << preset << " fan " << fan << ": " << mean_iterations(steps) << " cycles a step, the default mesh "
          << mean_iterations(plain);
      const double cl3 = run(preset, fan, 3.0, nullptr), cl6 = run(preset, fan, 6.0, nullptr);
      EXPECT_LT(std::abs(cl3 - cl6), 1e-3 * std::abs(cl6)) << preset << " fan " << fan;
    }
  }
}

// Starting each step from 2 U_n - U_n-1 instead of U_n: the drop is measured from the same
// reference (the residual of U_n; on the first BDF2 step, where U_n is the same in both runs, the
// reference is the same number), every step reaches it, in fewer iterations in all, and the flow
// is at least as close to the tightly converged one.
TEST(Multigrid, AnExtrapolatedStartReachesTheSameDropInFewerIterations) {
  auto run = [](bool extrapolate, double orders, std::vector<InnerConvergence>* steps) {
    SolverOptions o = options(0.755, 0.0, 3);
    o.dual_time_extrapolate = extrapolate;
    EulerSolver s(naca0012, mesh::o_mesh_preset("coarse"), o);
    const std::vector<InnerConvergence> c = ct5_steps(s, 10, InnerIterations{200, orders});
    if (steps) *steps = c;
    return s.loads().cl;
  };
  std::vector<InnerConvergence> from_previous, from_extrapolated;
  const double cl_previous = run(false, 2.0, &from_previous);
  const double cl_extrapolated = run(true, 2.0, &from_extrapolated);
  const double cl_tight = run(false, 6.0, nullptr);
  ASSERT_EQ(from_previous.size(), from_extrapolated.size());
  // Step 1 is BDF1 (no extrapolation): the same step in both runs.
  EXPECT_EQ(from_previous[0].iterations, from_extrapolated[0].iterations);
  EXPECT_NEAR(from_extrapolated[1].first_residual, from_previous[1].first_residual,
              1e-9 * from_previous[1].first_residual);
  int iterations_previous = 0, iterations_extrapolated = 0;
  for (std::size_t n = 0; n < from_previous.size(); ++n) {
    EXPECT_TRUE(from_extrapolated[n].reached);
    EXPECT_GE(from_extrapolated[n].drop_orders, 2.0);
    iterations_previous += from_previous[n].iterations;
    iterations_extrapolated += from_extrapolated[n].iterations;
  }
  EXPECT_LT(iterations_extrapolated, iterations_previous);
  EXPECT_LE(std::abs(cl_extrapolated - cl_tight), std::abs(cl_previous - cl_tight) + 1e-9);
  EXPECT_LT(std::abs(cl_extrapolated - cl_tight), 1e-3 * std::abs(cl_tight));
}

// After a step that stopped at its cap short of the drop, the next starts from U_n: with every
// step capped, the extrapolating solver is the other to the bit.
TEST(Multigrid, AfterACappedStepTheNextStartsFromThePreviousLevel) {
  auto state = [](bool extrapolate) {
    SolverOptions o = options(0.755, 0.0, 3);
    o.dual_time_extrapolate = extrapolate;
    EulerSolver s(naca0012, mesh::o_mesh_preset("coarse"), o);
    for (const InnerConvergence& c : ct5_steps(s, 4, InnerIterations{2, 8.0})) EXPECT_FALSE(c.reached);
    return s.state();
  };
  const std::vector<Conserved> a = state(true), b = state(false);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(Conserved)));
}

// Where the extrapolation is a worse start than U_n (here a motion that turns back, so that
// 2 U_n - U_n-1 overshoots), the step starts again from U_n: it costs the one iteration that found
// out, and the step ends where the start from U_n ends.
TEST(Multigrid, AWorseExtrapolationIsReplacedByThePreviousLevel) {
  auto run = [](bool extrapolate, std::vector<InnerConvergence>& steps) {
    SolverOptions o = options(0.755, 0.0, 3);
    o.dual_time_extrapolate = extrapolate;
    EulerSolver s(naca0012, mesh::o_mesh_preset("coarse"), o);
    solve(s, 6.0, 2000);
    for (const double alpha_deg : {1.0, 2.0, 0.0}) {
      SectionPose target;
      target.alpha = alpha_deg * deg_to_rad;
      steps.push_back(
          s.step_dual_time(1.0, InnerIterations{200, 2.0}, [&](const SubiterationInfo&) { return target; }));
    }
    return s.loads().cl;
  };
  std::vector<InnerConvergence> from_previous, from_extrapolated;
  const double cl_previous = run(false, from_previous), cl_extrapolated = run(true, from_extrapolated);
  EXPECT_TRUE(from_extrapolated[1].extrapolated_start);   // still going one way: the better start
  EXPECT_FALSE(from_extrapolated[2].extrapolated_start);  // turned back: found worse, replaced
  EXPECT_FALSE(from_previous[1].extrapolated_start);
  EXPECT_TRUE(from_extrapolated[2].reached);
  EXPECT_LE(from_extrapolated[2].iterations, from_previous[2].iterations + 1);
  EXPECT_NEAR(cl_extrapolated, cl_previous, 1e-2 * std::abs(cl_previous) + 1e-4);
}

// Dual time on fewer levels than the steady iterations (MultigridOptions::dual_time_levels, the
// steps from the extrapolated start): the count is capped by the levels there are, two levels
// converge each step to the flow the three-level cycles converge to, and at 2 orders they stop
// close to it.
TEST(Multigrid, DualTimeOnTwoLevelsConvergesToTheSameFlow) {
  const mesh::OMesh fine = mesh::make_o_mesh(naca0012, mesh::o_mesh_preset("coarse"));
  for (const auto& [dual_levels, expected] : {std::pair{0, 2}, {2, 1}, {3, 2}, {5, 2}, {1, 0}}) {
    MultigridOptions m = options(0.755, 0.0, 4).multigrid;  // 64 x 16: 2 coarse levels
    m.dual_time_levels = dual_levels;
    const CoarseLevels levels(fine, m, InnerBoundary::wall, Freestream{0.755, 0.0});
    EXPECT_EQ(levels.size(), 2u);
    EXPECT_EQ(levels.extrapolated_step_size(), static_cast<std::size_t>(expected)) << dual_levels;
  }
  auto run = [](int dual_levels, double orders) {
    SolverOptions o = options(0.755, 0.0, 3);
    o.multigrid.dual_time_levels = dual_levels;
    o.dual_time_extrapolate = true;
    EulerSolver s(naca0012, mesh::o_mesh_preset("coarse"), o);
    for (const InnerConvergence& c : ct5_steps(s, 8, InnerIterations{200, orders})) EXPECT_TRUE(c.reached);
    return s.loads().cl;
  };
  const double tight3 = run(3, 7.0), tight2 = run(2, 7.0);
  EXPECT_NEAR(tight2, tight3, 1e-6 * std::abs(tight3));
  // Measured at 2 orders: 3.8e-4 of Cl off the 7-order flow (three levels: 1.9e-4; two levels from
  // U_n, not offered, 2.6e-3 against three levels' 1.1e-4: the smooth error the residual does not
  // show, which the extrapolated start hardly has).
  EXPECT_NEAR(run(2, 2.0), tight3, 1e-3 * std::abs(tight3));
}

TEST(Multigrid, ACappedStepSaysItFellShort) {
  EulerSolver s(naca0012, mesh::o_mesh_preset("coarse"), options(0.755, 0.0, 3));
  solve(s, 6.0, 2000);
  SectionPose target;
  target.alpha = 1.0 * deg_to_rad;
  const InnerConvergence c =
      s.step_dual_time(1.0, InnerIterations{3, 5.0}, [&](const SubiterationInfo&) { return target; });
  EXPECT_EQ(c.iterations, 3);
  EXPECT_FALSE(c.reached);
  EXPECT_LT(c.drop_orders, 5.0);
}

}  // namespace
}  // namespace flutterlab::flow
