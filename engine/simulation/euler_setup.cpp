#include "engine/simulation/euler_setup.hpp"

#include <algorithm>

#include "common/number_text.hpp"
#include "engine/case/case_mesh.hpp"
#include "engine/core/types.hpp"

namespace flutterlab::simulation {

mesh::OMeshOptions euler_mesh_options(const Case& c) {
  mesh::OMeshOptions o = effective_mesh_options(c.mesh);
  o.hinge_x_over_c = hinge_x_over_c(c);
  return o;
}

double hinge_x_over_c(const Case& c) { return 0.5 * (1.0 + c.structure.c_beta); }

flow::SteadyControls euler_steady_controls(const Case& c, double max_drop_orders) {
  flow::SteadyControls s;
  s.max_iterations = c.numerics.max_iterations;
  s.residual_drop_orders = std::min(c.numerics.residual_drop_orders, max_drop_orders);
  return s;
}

int dual_time_multigrid_levels(const NumericsSpec& n) {
  return n.subiteration_multigrid_levels > 0 ? n.subiteration_multigrid_levels : n.multigrid_levels;
}

flow::SolverOptions euler_solver_options(const Case& c, double pitch_axis_x, const RunControl& control) {
  flow::SolverOptions o;
  o.freestream = {c.flow.mach, c.flow.alpha_deg * deg_to_rad};
  o.k2 = c.numerics.k2;
  o.k4 = c.numerics.k4;
  o.cfl = c.numerics.cfl;
  o.cfl_explicit = c.numerics.cfl_explicit;
  o.multigrid.levels = c.numerics.multigrid_levels;
  o.multigrid.cycle = c.numerics.multigrid_cycle;
  o.pitch_axis_x = pitch_axis_x;
  o.hinge_x = hinge_x_over_c(c);
  o.dual_time_extrapolate = c.numerics.subiteration_start == SubiterationStart::extrapolated;
  o.time_order = c.numerics.time_order;
  o.multigrid.dual_time_levels = dual_time_multigrid_levels(c.numerics);
  o.parallel = c.numerics.threads == 1 ? nullptr : control.parallel;
  return o;
}

std::optional<std::string> steady_shortfall_note(const flow::SteadyResult& s, std::string_view what) {
  if (s.converged) return std::nullopt;
  return std::string(what) + " fell " + std::to_string(s.residual_drop_orders) + " orders in " +
         std::to_string(s.iterations) + " iterations, short of numerics.residual_drop_orders";
}

std::optional<std::string> steady_restart_note(const flow::SteadyResult& s, std::string_view what) {
  if (s.restarts == 0) return std::nullopt;
  return std::string(what) + " diverged in iteration " + std::to_string(s.diverged_at_iteration) +
         " at numerics.cfl from the start and was solved again from the same start with the Courant number "
         "ramped " +
         flow::steady_restart_text(s.restart) + " (" + std::to_string(s.iterations) + " iterations on " +
         std::to_string(s.restart_levels) + " grid level" + (s.restart_levels == 1 ? "" : "s") + ")";
}

std::optional<std::string> steady_start_shortfall_note(const flow::SteadyResult& start) {
  const auto note = steady_shortfall_note(start, "the steady start's density residual");
  if (!note) return std::nullopt;
  return *note + " (at most 6 for a start): the motion starts from an unconverged flow";
}

flow::InnerIterations euler_inner_iterations(const Case& c) {
  return {c.numerics.subiterations, c.numerics.subiteration_drop_orders};
}

FlowField flow_field(const flow::EulerSolver& solver, double mach) {
  FlowField f;
  f.ni = solver.mesh().ni();
  f.nj = solver.mesh().nj();
  const std::size_t n = solver.state().size();
  for (auto* column : {&f.x, &f.y, &f.density, &f.u, &f.v, &f.pressure, &f.mach, &f.cp}) column->reserve(n);
  const double q_inf = 0.5 * mach * mach;  // dynamic pressure over rho_inf a_inf^2
  for (std::size_t k = 0; k < n; ++k) {
    const flow::Conserved& U = solver.state()[k];
    const double rho = U[0], u = U[1] / rho, v = U[2] / rho, p = flow::pressure(U);
    f.x.push_back(solver.positions()[k].x());
    f.y.push_back(solver.positions()[k].y());
    f.density.push_back(rho);
    f.u.push_back(u);
    f.v.push_back(v);
    f.pressure.push_back(p);
    f.mach.push_back(std::sqrt(u * u + v * v) / flow::sound_speed(rho, p));
    f.cp.push_back((p - 1.0 / flow::gamma_gas) / q_inf);
  }
  return f;
}

}  // namespace flutterlab::simulation
