#include "engine/analysis/static_divergence.hpp"

#include <cmath>

#include "engine/core/types.hpp"
#include "engine/simulation/euler_setup.hpp"

namespace flutterlab::analysis {

StaticDivergence static_divergence(double mu, double r_alpha, double cl_alpha, double cm_alpha_ea) {
  StaticDivergence d;
  d.cl_alpha = cl_alpha;
  d.cm_alpha_ea = cm_alpha_ea;
  if (d.found()) d.ubar = std::sqrt(pi * mu * r_alpha * r_alpha / (2.0 * cm_alpha_ea));
  return d;
}

StaticDivergence theodorsen_static_divergence(const simulation::Case& c) {
  return static_divergence(c.structure.mu, c.structure.r_alpha, 2.0 * pi, pi * (0.5 + c.structure.a_h));
}

StaticDivergence euler_static_divergence(const simulation::Case& c, const RunControl& control) {
  const double step_deg = 0.25;
  const geometry::Airfoil airfoil = geometry::Airfoil::from_name(c.airfoil.name);
  const double x_ea = 0.5 * (1.0 + c.structure.a_h);
  double cl[2], cm_ea[2];
  bool converged = true;
  for (int side = 0; side < 2; ++side) {
    simulation::Case s = c;
    s.flow.alpha_deg = c.flow.alpha_deg + (side == 0 ? -step_deg : step_deg);
    flow::EulerSolver solver(airfoil, simulation::euler_mesh_options(s),
                             simulation::euler_solver_options(s, x_ea, control));
    // Each solution its half of the part, so the fraction only grows.
    const RunControl half = control.part(0.5 * side, 0.5 * (side + 1), "");
    converged = solver.solve_steady(simulation::euler_steady_controls(s), half).converged && converged;
    const flow::SectionLoads l = solver.loads();
    cl[side] = l.cl;
    cm_ea[side] = l.cm_ea;
  }
  const double dalpha = 2.0 * step_deg * deg_to_rad;
  StaticDivergence d = static_divergence(c.structure.mu, c.structure.r_alpha, (cl[1] - cl[0]) / dalpha,
                                         (cm_ea[1] - cm_ea[0]) / dalpha);
  d.converged = converged;
  return d;
}

}  // namespace flutterlab::analysis
