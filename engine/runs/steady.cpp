#include "engine/runs/steady.hpp"

#include <cmath>
#include <string>

#include "engine/simulation/euler_setup.hpp"
#include "engine/simulation/table_views.hpp"

namespace flutterlab::runs {
using simulation::axis;
using simulation::Case;
using simulation::euler_mesh_options;
using simulation::euler_solver_options;
using simulation::euler_steady_controls;
using simulation::flow_field;
using simulation::plot_view;
using simulation::ResultTable;
using simulation::surface_cp_view;
using simulation::x_line_mark;

// Kind steady: converged Euler flow about the fixed airfoil at the freestream incidence.
SteadyResult run_steady(const Case& c, const RunControl& control) {
  // 1. Airfoil, mesh, solver, freestream start.
  const geometry::Airfoil airfoil = geometry::Airfoil::from_name(c.airfoil.name);
  flow::EulerSolver solver(airfoil, euler_mesh_options(c), euler_solver_options(c, 0.25, control));

  // 2. Iterate to the requested residual drop.
  const flow::SteadyResult s = solver.solve_steady(euler_steady_controls(c), control);

  // 3. Loads, surface, shocks.
  const flow::SectionLoads l = solver.loads();
  const std::vector<flow::SurfacePoint> surface = solver.surface();
  const flow::ShockPositions shocks = flow::find_shocks(surface, c.flow.mach);

  SteadyResult r;
  r.cl = l.cl;
  r.cd = l.cd;
  r.cm_quarter = l.cm_quarter;
  r.residual_drop_orders = s.residual_drop_orders;
  r.iterations = static_cast<double>(s.iterations);
  r.converged = s.converged;
  r.shock_x_over_c_upper = shocks.upper;
  r.shock_x_over_c_lower = shocks.lower;
  r.mesh_nodes = static_cast<double>(solver.mesh().n_nodes());

  ResultTable st{"surface", {"x_over_c", "y_over_c", "cp", "upper"}, {}, {}};
  for (const flow::SurfacePoint& p : surface)
    st.rows.push_back({p.x_over_c, p.y_over_c, p.cp, p.upper ? 1.0 : 0.0});
  st.views = {surface_cp_view("Surface pressure Cp against x/c")};
  st.views[0].marks = {x_line_mark("shock, upper", "shock_x_over_c_upper"),
                       x_line_mark("shock, lower", "shock_x_over_c_lower")};
  r.tables.push_back(std::move(st));
  ResultTable ct{"convergence", {"iteration", "residual"}, {}, {}};
  for (const auto& [it, res] : s.history) ct.rows.push_back({static_cast<double>(it), res});
  ct.views = {plot_view("Convergence: density residual against iteration", axis("iteration", "iteration"),
                        {axis("residual", "density residual")})};
  ct.views[0].y[0].log = true;
  r.tables.push_back(std::move(ct));
  r.field = flow_field(solver, c.flow.mach);
  if (auto note = simulation::steady_restart_note(s, "the steady solution")) r.notes.push_back(*note);
  if (auto note = simulation::steady_shortfall_note(s, "the density residual")) r.notes.push_back(*note);
  if (std::isnan(shocks.upper) && std::isnan(shocks.lower) && c.flow.mach > 0.7)
    r.notes.push_back("no shock found on either surface");
  return r;
}

}  // namespace flutterlab::runs
