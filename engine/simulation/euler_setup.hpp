#pragma once
// From the case document to the Euler engine's inputs (kinds steady, forced, and later response
// with aero_model euler): mesh options, solver options, the airfoil.
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include "engine/case/case.hpp"
#include "engine/core/progress.hpp"
#include "engine/flow/euler_solver.hpp"
#include "engine/simulation/run_result.hpp"

namespace flutterlab::simulation {

/// A solved steady start, as SteadyStartCache (coupled_run.hpp) shares it among the runs of a
/// family: the flow and how far its steady solve went.
struct SolvedSteadyStart {
  flow::FlowSnapshot flow;
  flow::SteadyResult convergence;
};

/// The case's O-mesh (effective_mesh_options of case_mesh.hpp) clustered at the case's hinge.
mesh::OMeshOptions euler_mesh_options(const Case& c);
/// Solver options; pitch_axis_x is the caller's (elastic axis or forced-motion axis). The solver
/// splits its loops on control.parallel, the cores the runner gives the run, unless
/// numerics.threads is 1 (serial); the thread count never changes the result.
flow::SolverOptions euler_solver_options(const Case& c, double pitch_axis_x, const RunControl& control = {});

/// The executor a run's independent whole runs may spread over (RunControl::tasks: the
/// identification's pulse runs, a full-Euler sweep's or map's points): control.tasks, unless the
/// case asks for one thread (numerics.threads 1), the rule euler_solver_options keeps for the loops.
inline ParallelRows* case_tasks(const Case& c, const RunControl& control) {
  return c.numerics.threads == 1 ? nullptr : control.tasks;
}
/// Steady iteration controls from numerics.max_iterations and numerics.residual_drop_orders, the
/// drop capped at `max_drop_orders` (the starts of unsteady runs stop at 6 orders).
flow::SteadyControls euler_steady_controls(const Case& c,
                                           double max_drop_orders = std::numeric_limits<double>::infinity());
/// The multigrid levels of a dual-time step from the extrapolated start
/// (flow::MultigridOptions::dual_time_levels): numerics.subiteration_multigrid_levels, 0 for
/// numerics.multigrid_levels (measured: docs/engine.md, "The start and the levels of the
/// dual-time cycles"). A step from U_n cycles on numerics.multigrid_levels.
int dual_time_multigrid_levels(const NumericsSpec& numerics);
/// The note of a steady solve that stopped at numerics.max_iterations short of its drop (`what`:
/// "the density residual" for kind steady, "the steady start's density residual" for the start of
/// an unsteady run); none when it converged.
std::optional<std::string> steady_shortfall_note(const flow::SteadyResult& s, std::string_view what);
/// The note of a steady solve that diverged at numerics.cfl and converged when started again with
/// the Courant number ramped up (flow::EulerSolver::solve_steady); none when it did not restart.
std::optional<std::string> steady_restart_note(const flow::SteadyResult& s, std::string_view what);
/// The same for the steady start of an unsteady run (its drop capped at 6 orders).
std::optional<std::string> steady_start_shortfall_note(const flow::SteadyResult& start);
/// Dual time's inner iterations: numerics.subiterations (the cap) and numerics.subiteration_drop_orders.
flow::InnerIterations euler_inner_iterations(const Case& c);
/// The hinge x / c of the case's flap, (1 + c_beta) / 2.
double hinge_x_over_c(const Case& c);
/// The solver's current flow field (positions, primitive variables, Mach and Cp) for VTK output.
FlowField flow_field(const flow::EulerSolver& solver, double mach);

}  // namespace flutterlab::simulation
