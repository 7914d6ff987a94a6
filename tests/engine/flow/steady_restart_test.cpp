// A steady solve that diverges at the full Courant number starts again from the same flow with the
// Courant number ramped up, then on fewer grid levels (EulerSolver::solve_steady, steady_restarts):
// the impulsive start of a strongly pitched and deflected section. The restart is exactly a solve
// with that ramp from the start, a solve that converges is untouched, and a solve that diverges on
// every attempt says what was tried.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>

#include "engine/case/presets.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/types.hpp"
#include "engine/flow/euler_solver.hpp"
#include "engine/simulation/euler_setup.hpp"

namespace flutterlab::flow {
namespace {

simulation::Case section_64a006(const char* mesh, double mach) {
  simulation::Case c = simulation::find_preset("open_loop_64a006")->value;
  c.mesh.preset = mesh;
  c.flow.mach = mach;
  return c;
}

struct Section {
  explicit Section(const simulation::Case& c)
      : solver(geometry::Airfoil::from_name(c.airfoil.name), simulation::euler_mesh_options(c),
               simulation::euler_solver_options(c, 0.5 * (1.0 + c.structure.a_h))) {}
  EulerSolver solver;
};

SectionPose pose(double alpha_deg, double beta_deg) {
  SectionPose p;
  p.alpha = alpha_deg * deg_to_rad;
  p.beta = beta_deg * deg_to_rad;
  return p;
}

SteadyControls to_orders(double orders) {
  SteadyControls c;
  c.residual_drop_orders = orders;
  c.max_iterations = 4000;
  return c;
}

bool same_bits(const std::vector<Conserved>& a, const std::vector<Conserved>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Conserved)) == 0;
}

// The coarse 64A006 at M 0.8 pitched 7.84 deg with the flap at -2.83 deg diverges in the first
// iterations at the multigrid's Courant number; restarted with the first ramp it converges, to the
// bits of a solve given that ramp from the start.
TEST(SteadyRestart, ADivergingStartIsSolvedAgainWithTheCourantNumberRampedUp) {
  const simulation::Case c = section_64a006("coarse", 0.8);
  Section a(c), b(c);
  for (Section* s : {&a, &b}) {
    s->solver.set_uniform_flow();
    s->solver.set_pose(pose(7.84, -2.83));
  }
  const SteadyResult r = a.solver.solve_steady(to_orders(6.0), {});
  ASSERT_TRUE(r.converged);
  EXPECT_EQ(r.restarts, 1);
  EXPECT_GT(r.diverged_at_iteration, 0);
  EXPECT_DOUBLE_EQ(r.restart.cfl_start, steady_restarts[0].cfl_start);
  EXPECT_EQ(r.restart.ramp_iterations, steady_restarts[0].ramp_iterations);
  EXPECT_EQ(r.restart_levels, a.solver.multigrid_levels());
  SteadyControls ramped = to_orders(6.0);
  ramped.cfl_start = steady_restarts[0].cfl_start;
  ramped.cfl_ramp_iterations = steady_restarts[0].ramp_iterations;
  const SteadyResult direct = b.solver.solve_steady(ramped, {});
  EXPECT_EQ(direct.restarts, 0);
  EXPECT_EQ(direct.iterations, r.iterations);
  EXPECT_TRUE(same_bits(a.solver.state(), b.solver.state()));
  const auto note = simulation::steady_restart_note(r, "the steady start");
  ASSERT_TRUE(note.has_value());
  EXPECT_NE(note->find("ramped from 2 over 20 iterations"), std::string::npos) << *note;
  EXPECT_FALSE(simulation::steady_restart_note(direct, "the steady start").has_value());
}

// Generated strong poses of the paper-mesh 64A006 (pitch 5-8 deg either way, flap 3-5 deg either
// way, M 0.8-0.9): every steady start converges, restarted where it diverged, and a pose that
// converges at once has no restart.
TEST(SteadyRestart, StronglyPitchedAndDeflectedPaperMeshStartsAllConverge) {
  std::mt19937 random(1224);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int restarted = 0;
  for (int k = 0; k < 6; ++k) {
    const double mach = 0.8 + 0.1 * unit(random);
    const double alpha = (unit(random) < 0.5 ? -1 : 1) * (5.0 + 3.0 * unit(random));
    const double beta = (unit(random) < 0.5 ? -1 : 1) * (3.0 + 2.0 * unit(random));
    Section s(section_64a006("paper", mach));
    s.solver.set_uniform_flow();
    s.solver.set_pose(pose(alpha, beta));
    SteadyResult r;
    ASSERT_NO_THROW(r = s.solver.solve_steady(to_orders(6.0), {}))
        << "M " << mach << ", alpha " << alpha << ", beta " << beta;
    EXPECT_TRUE(r.converged) << "M " << mach << ", alpha " << alpha << ", beta " << beta;
    EXPECT_EQ(r.restarts == 0, r.diverged_at_iteration == 0);
    restarted += r.restarts > 0;
  }
  RecordProperty("restarted", restarted);
  EXPECT_GT(restarted, 0);  // the class reaches the restart: 3 of these 6 did (24 December 2026)
}

// Where no attempt converges (the coarse mesh at M 0.8 and 8.09 deg of pitch: the wall pressure at
// the shock's foot goes negative on 64 x 16 nodes whatever the step), the error names every attempt,
// and the solver is left at its start.
TEST(SteadyRestart, AStartThatDivergesOnEveryAttemptSaysWhatWasTried) {
  Section s(section_64a006("coarse", 0.8));
  s.solver.set_uniform_flow();
  s.solver.set_pose(pose(8.09, 0.0));
  const std::vector<Conserved> start = s.solver.state();
  try {
    s.solver.solve_steady(to_orders(6.0), {});
    FAIL() << "converged";
  } catch (const DivergenceError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("from 2 over 20 iterations"), std::string::npos) << m;
    EXPECT_NE(m.find("on the fine grid alone"), std::string::npos) << m;
  }
  EXPECT_TRUE(same_bits(s.solver.state(), start));
}

}  // namespace
}  // namespace flutterlab::flow
