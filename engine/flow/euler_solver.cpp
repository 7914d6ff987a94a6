#include "engine/flow/euler_solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/number_text.hpp"
#include "engine/core/errors.hpp"

namespace flutterlab::flow {

namespace {
mesh::OMeshOptions with_hinge(mesh::OMeshOptions o, double hinge_x) {
  if (hinge_x > 0.0 && hinge_x < 1.0) o.hinge_x_over_c = hinge_x;
  return o;
}
bool has_trailing_edge_fan(const mesh::OMeshOptions& o) { return o.trailing_edge_fan_chords > 0.0; }
// The multigrid's residual smoothing eps on a level at Courant number cfl (multigrid_options.hpp):
// reckoned from 8.5, from 7.5 with the trailing edge's fan, and at least 0.7 on meshes of more than
// 256 points around.
double multigrid_smoothing_epsilon(bool fan, int ni, double cfl) {
  const double eps =
      ResidualSmoothing::epsilon_for(cfl, fan ? multigrid_smoothing_cfl_fan : multigrid_smoothing_cfl);
  return ni > fine_mesh_smoothing_ni ? std::max(eps, fine_mesh_smoothing_epsilon) : eps;
}
MultigridOptions with_level_smoothing(MultigridOptions m, bool fan, int ni) {
  if (m.smoothing_epsilon < 0.0) m.smoothing_epsilon = multigrid_smoothing_epsilon(fan, ni, m.cfl_coarse);
  return m;
}
}  // namespace

EulerSolver::EulerSolver(const geometry::Airfoil& airfoil, const mesh::OMeshOptions& mesh_options,
                         const SolverOptions& options)
    : airfoil_(airfoil),
      mesh_(mesh::make_o_mesh(airfoil, with_hinge(mesh_options, options.hinge_x))),
      topo_(mesh::make_edge_topology(mesh_)),
      options_(options),
      deformer_(mesh_, airfoil_, {options.pitch_axis_x, options.hinge_x}),
      residual_(mesh_, topo_, {options.k2, options.k4, 0.0, options.inner}, options.freestream),
      coarse_(mesh_, with_level_smoothing(options.multigrid, has_trailing_edge_fan(mesh_options), mesh_.ni()),
              options.inner, options.freestream) {
  if (!(options_.cfl > 0.0)) options_.cfl = coarse_.empty() ? default_cfl_single_grid : default_cfl_multigrid;
  const double eps = options_.smoothing_epsilon >= 0.0
                         ? options_.smoothing_epsilon
                         : (coarse_.empty() ? ResidualSmoothing::epsilon_for(options_.cfl, 7.0)
                                            : multigrid_smoothing_epsilon(has_trailing_edge_fan(mesh_options),
                                                                          mesh_.ni(), options_.cfl));
  smoothing_ = ResidualSmoothing(mesh_.ni(), mesh_.nj(), eps);
  residual_.set_parallel(options_.parallel);
  coarse_.set_parallel(options_.parallel);
  smooth_dual_time_update_ = has_trailing_edge_fan(mesh_options);
  coarse_.set_dual_time_update_smoothing(smooth_dual_time_update_);
  set_pose(SectionPose{});
  set_uniform_flow();
}

void EulerSolver::copy_flow_from(const EulerSolver& other) {
  restore(other.snapshot());
  t_ = other.t_;
}

void EulerSolver::restore(const FlowSnapshot& s) {
  if (s.U.size() != U_.size())
    throw std::invalid_argument("EulerSolver::restore: a snapshot of another mesh");
  set_pose(s.pose);
  U_ = s.U;
  residual_.set_farfield_states(s.farfield_states);
  coarse_.set_farfield_states(s.farfield_states);
}

void EulerSolver::set_uniform_flow() {
  U_.assign(static_cast<std::size_t>(mesh_.n_nodes()), options_.freestream.state());
  history_ = 0;
}

void EulerSolver::set_pose(const SectionPose& pose) {
  pose_ = pose;
  x_ = deformer_.positions(pose);
  V_ = mesh::compute_dual_areas(mesh_, topo_, x_);
  static_geometry_ = mesh::compute_face_geometry(mesh_, topo_, x_);
  history_ = 0;
  coarse_.set_positions(x_);
}

namespace {
bool unphysical(const Conserved& U) {
  const double rho = U[0], p = pressure(U);
  return !(rho > 0.0) || !(p > 0.0) || !std::isfinite(U[1]) || !std::isfinite(U[2]);
}
}  // namespace

bool EulerSolver::has_unphysical_node() const { return std::any_of(U_.begin(), U_.end(), unphysical); }

std::string EulerSolver::unphysical_nodes_text(const std::vector<Vec2>& x) const {
  std::size_t first = U_.size(), count = 0;
  for (std::size_t n = 0; n < U_.size(); ++n)
    if (unphysical(U_[n])) {
      if (first == U_.size()) first = n;
      ++count;
    }
  if (count == 0) return {};
  const std::size_t n = first;
  const std::size_t ni = static_cast<std::size_t>(mesh_.ni());
  return std::to_string(count) + " of " + std::to_string(U_.size()) + " nodes, the first node " +
         std::to_string(n) + " (i " + std::to_string(n % ni) + ", j " + std::to_string(n / ni) +
         (n / ni == 0 ? ", on the airfoil" : "") + ", x " + general_text(x[n].x(), 6) + ", y " +
         general_text(x[n].y(), 6) + "): density " + general_text(U_[n][0], 6) + ", pressure " +
         general_text(pressure(U_[n]), 6);
}

void EulerSolver::check_state(const std::string& when, const std::string& where_it_began) const {
  const std::string bad = unphysical_nodes_text(x_);
  if (bad.empty()) return;
  // Where it started is lost once the coarse levels' corrections have spread it, so say how many
  // nodes are bad: the first in index order (often node 0, the trailing edge) need not be the
  // source. A dual-time step says where its iterations first left a node unphysical.
  throw DivergenceError("the flow diverged " + when + " at " + bad +
                        (where_it_began.empty() ? "" : "; it began " + where_it_began) +
                        "; try a smaller numerics.cfl, fewer numerics.multigrid_levels, a finer mesh or "
                        "more shock dissipation (numerics.k2 1)");
}

// The far-field state of a compressible point vortex of circulation Gamma = V c Cl / 2 at the
// quarter chord, added to the freestream (Thomas & Salas, AIAA J. 24(7), 1986):
//   u = u_inf + F sin(theta), v = v_inf - F cos(theta),
//   F = Gamma beta / (2 pi r (1 - M^2 sin^2(theta - alpha))),  beta = sqrt(1 - M^2),
// with total enthalpy and entropy of the freestream.
void EulerSolver::update_farfield_vortex() {
  if (!options_.farfield_vortex || options_.inner != InnerBoundary::wall) return;
  const Freestream& fs = options_.freestream;
  const double M = fs.mach, beta = std::sqrt(1.0 - M * M);
  const double gamma_circ = 0.5 * M * loads().cl;
  const int ni = mesh_.ni(), nj = mesh_.nj();
  std::vector<Conserved> states(ni);
  for (int i = 0; i < ni; ++i) {
    const Vec2 d = x_[mesh_.node(i, nj - 1)] - Vec2(0.25, 0.0);
    const double r = d.norm(), theta = std::atan2(d.y(), d.x());
    const double sp = std::sin(theta - fs.alpha);
    const double F = gamma_circ * beta / (2.0 * pi * r * (1.0 - M * M * sp * sp));
    const double u = fs.u() + F * std::sin(theta), v = fs.v() - F * std::cos(theta);
    const double c2 = 1.0 + 0.5 * (gamma_gas - 1.0) * (M * M - u * u - v * v);
    const double rho = std::pow(c2, 1.0 / (gamma_gas - 1.0));
    states[i] = conserved(rho, u, v, rho * c2 / gamma_gas);
  }
  coarse_.set_farfield_states(states);  // every 2^l-th on coarse level l
  residual_.set_farfield_states(std::move(states));
}

SectionLoads EulerSolver::loads() const { return loads_of(U_, x_, pose_); }

SectionLoads EulerSolver::loads_of(const std::vector<Conserved>& U, const std::vector<Vec2>& x,
                                   const SectionPose& pose) const {
  const Freestream& fs = options_.freestream;
  const double q = fs.dynamic_pressure(), p_inf = fs.p();
  // Wall normals at these positions (p n is the wall flux of the finite volumes).
  const int ni = mesh_.ni();
  const Vec2 quarter = deformer_.rigid_point(Vec2(0.25, 0.0), pose);
  const Vec2 axis = deformer_.rigid_point(Vec2(options_.pitch_axis_x, 0.0), pose);
  const bool flap = options_.hinge_x < 1.0;
  const Vec2 hinge = flap ? deformer_.rigid_point(deformer_.hinge(), pose) : Vec2(0, 0);
  Vec2 force(0, 0);
  double mz_quarter = 0.0, mz_axis = 0.0, mz_hinge = 0.0;
  auto cross = [](const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); };
  for (int i = 0; i < ni; ++i) {
    const Index n = mesh_.node(i, 0);
    const Vec2 mid_prev = 0.5 * (x[mesh_.node(i - 1, 0)] + x[n]);
    const Vec2 mid_next = 0.5 * (x[n] + x[mesh_.node(i + 1, 0)]);
    const Vec2 d = mid_next - mid_prev;
    const Vec2 nw(d.y(), -d.x());  // out of the fluid: the force direction of the pressure
    const Vec2 f = (pressure(U[n]) - p_inf) * nw;
    force += f;
    mz_quarter += cross(x[n] - quarter, f);
    mz_axis += cross(x[n] - axis, f);
    if (flap && deformer_.on_flap(i)) mz_hinge += cross(x[n] - hinge, f);
  }
  SectionLoads l;
  const double ca = std::cos(fs.alpha), sa = std::sin(fs.alpha);
  l.cl = (-force.x() * sa + force.y() * ca) / q;
  l.cd = (force.x() * ca + force.y() * sa) / q;
  l.cm_quarter = -mz_quarter / q;  // nose up (clockwise) positive
  l.cm_ea = -mz_axis / q;
  l.ch = flap ? -mz_hinge / q : 0.0;  // trailing edge down (clockwise) positive
  return l;
}

std::vector<SurfacePoint> EulerSolver::surface() const {
  const Freestream& fs = options_.freestream;
  std::vector<SurfacePoint> s;
  const int ni = mesh_.ni();
  for (int i = 0; i < ni; ++i) {
    const Index n = mesh_.node(i, 0);
    const Vec2 body = mesh_.nodes()[n];
    s.push_back(
        {body.x(), body.y(), (pressure(U_[n]) - fs.p()) / fs.dynamic_pressure(), i > ni / 2 || i == 0});
  }
  return s;
}

}  // namespace flutterlab::flow
