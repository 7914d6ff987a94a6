#include "engine/flow/euler_solver.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/core/errors.hpp"
#include "engine/flow/runge_kutta5.hpp"

namespace flutterlab::flow {

namespace {
mesh::OMeshOptions with_hinge(mesh::OMeshOptions o, double hinge_x) {
  if (hinge_x > 0.0 && hinge_x < 1.0) o.hinge_x_over_c = hinge_x;
  return o;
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
      coarse_(mesh_, options.multigrid, options.inner, options.freestream, multigrid_smoothing_cfl) {
  if (!(options_.cfl > 0.0)) options_.cfl = coarse_.empty() ? default_cfl_single_grid : default_cfl_multigrid;
  const double eps = options_.smoothing_epsilon >= 0.0
                         ? options_.smoothing_epsilon
                         : ResidualSmoothing::epsilon_for(options_.cfl, coarse_.empty() ? 7.0 : multigrid_smoothing_cfl);
  smoothing_ = ResidualSmoothing(mesh_.ni(), mesh_.nj(), eps);
  residual_.set_parallel(options_.parallel);
  coarse_.set_parallel(options_.parallel);
  set_pose(SectionPose{});
  set_uniform_flow();
}

template <class F>
void EulerSolver::for_nodes(F&& f) const {
  const std::size_t ni = static_cast<std::size_t>(mesh_.ni());
  for_rows(options_.parallel, mesh_.nj(), mesh_.ni(),
           [&](int, int j0, int j1) { f(static_cast<std::size_t>(j0) * ni, static_cast<std::size_t>(j1) * ni); });
}

void EulerSolver::copy_flow_from(const EulerSolver& other) {
  restore(other.snapshot());
  t_ = other.t_;
}

void EulerSolver::restore(const FlowSnapshot& s) {
  if (s.U.size() != U_.size()) throw std::invalid_argument("EulerSolver::restore: a snapshot of another mesh");
  set_pose(s.pose);
  U_ = s.U;
  residual_.set_farfield_states(s.farfield_states);
  coarse_.set_farfield_states(s.farfield_states);
}

void EulerSolver::set_uniform_flow() {
  U_.assign(static_cast<std::size_t>(mesh_.n_nodes()), options_.freestream.state());
  have_previous_ = false;
}

void EulerSolver::set_pose(const SectionPose& pose) {
  pose_ = pose;
  x_ = deformer_.positions(pose);
  V_ = mesh::compute_dual_areas(mesh_, topo_, x_);
  static_geometry_ = mesh::compute_face_geometry(mesh_, topo_, x_);
  have_previous_ = false;
  coarse_.set_positions(x_);
}

void EulerSolver::check_state(const std::string& when) const {
  for (std::size_t n = 0; n < U_.size(); ++n) {
    const double rho = U_[n][0];
    const double p = pressure(U_[n]);
    if (!(rho > 0.0) || !(p > 0.0) || !std::isfinite(U_[n][1]) || !std::isfinite(U_[n][2])) {
      std::ostringstream s;
      s << "the flow diverged at node " << n << " (i " << n % mesh_.ni() << ", j " << n / mesh_.ni() << ", x "
        << x_[n].x() << ", y " << x_[n].y() << ") " << when << ": density " << rho << ", pressure " << p
        << "; try a smaller numerics.cfl";
      throw DivergenceError(s.str());
    }
  }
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

// ---------------------------------------------------------------------------------------------
// Steady: local time steps, residual smoothing, static mesh; one iteration is a five-stage step on
// the fine mesh followed by the multigrid's coarse-grid correction (multigrid.hpp) when there are
// coarse levels.
PseudoTimeProblem EulerSolver::steady_problem() const {
  PseudoTimeProblem p;
  p.residual = &residual_;
  p.geometry = &static_geometry_;
  p.V = &V_;
  p.smoothing = &smoothing_;
  p.cfl = steady_cfl_ > 0.0 ? steady_cfl_ : options_.cfl;
  p.hybrid = !coarse_.empty() && options_.multigrid.hybrid_smoother;
  return p;
}

double EulerSolver::steady_iteration() {
  update_farfield_vortex();
  const PseudoTimeProblem fine = steady_problem();
  const double rms = pseudo_time_step(U_, fine, scratch_);
  if (!coarse_.empty()) {
    pseudo_time_residual(U_, fine, res_, L_);
    coarse_.correct(L_, U_, {});
  }
  return rms;
}

SteadyResult EulerSolver::solve_steady(const SteadyControls& c, const RunControl& control) {
  SteadyResult r;
  double first = 0.0, previous = 0.0;
  for (int it = 1; it <= c.max_iterations; ++it) {
    control.check_cancelled();
    steady_cfl_ = it <= c.cfl_ramp_iterations
                      ? std::min(options_.cfl, c.cfl_start) +
                            (options_.cfl - std::min(options_.cfl, c.cfl_start)) * (it - 1) / c.cfl_ramp_iterations
                      : 0.0;
    const double rms = steady_iteration();
    if (it == 1) first = rms;
    if (it > 1 && rms > previous) ++r.growing;
    previous = rms;
    r.iterations = it;
    r.history.emplace_back(it, rms);
    r.residual_drop_orders = first > 0.0 && rms > 0.0 ? std::log10(first / rms) : 0.0;
    if (!std::isfinite(rms) || it % 10 == 0) check_state("in steady iteration " + std::to_string(it));
    if (it % c.report_every == 0) {
      Progress p;
      p.stage = "steady";
      p.iteration = it;
      p.fraction = std::clamp(std::max(static_cast<double>(it) / c.max_iterations,
                                       r.residual_drop_orders / c.residual_drop_orders),
                              0.0, 1.0);
      control.report(p);
    }
    if (r.residual_drop_orders >= c.residual_drop_orders || rms == 0.0) {
      r.converged = true;
      break;
    }
  }
  check_state("at the end of the steady iterations");
  return r;
}

// ---------------------------------------------------------------------------------------------
// Unsteady, explicit: the mesh of stage k is the pose's; its faces sweep from x_n to x(k) over
// alpha_k dt, so V(x(k)) = V_n + alpha_k dt sum(sweeps) exactly and uniform flow is kept.
double EulerSolver::explicit_time_step() const {
  Residual r;
  residual_.evaluate(U_, static_geometry_, false, r);
  double dt = 1e300;
  for (std::size_t n = 0; n < U_.size(); ++n) dt = std::min(dt, options_.cfl_explicit * V_[n] / r.spectral_radius[n]);
  return dt;
}

double largest_wave_speed(double mach) {
  // c^2 + k q^2 = 1 + k M^2 with k = (gamma - 1) / 2; by Cauchy-Schwarz q + c <= sqrt((1 + 1/k)(k q^2 +
  // c^2)).
  const double k = 0.5 * (gamma_gas - 1.0);
  return std::sqrt((1.0 + k) / k * (1.0 + k * mach * mach));
}

double explicit_time_step_lower_bound(const mesh::OMesh& m, const std::vector<Vec2>& x, double cfl_explicit,
                                      double mach) {
  const mesh::EdgeTopology topo = mesh::make_edge_topology(m);
  const mesh::FaceGeometry g = mesh::compute_face_geometry(m, topo, x);
  const std::vector<double> V = mesh::compute_dual_areas(m, topo, x);
  std::vector<double> faces(V.size(), 0.0);  // sum of |n| over each node's dual faces
  for (int e = 0; e < topo.n_edges(); ++e) {
    const double len = g.edge_normal[e].norm();
    faces[topo.a[e]] += len;
    faces[topo.b[e]] += len;
  }
  for (int i = 0; i < m.ni(); ++i) {
    faces[m.node(i, 0)] += g.wall_normal[i].norm();
    faces[m.node(i, m.nj() - 1)] += g.far_normal[i].norm();
  }
  const double largest_q_plus_c = largest_wave_speed(mach);
  double dt = 1e300;
  for (std::size_t n = 0; n < V.size(); ++n)
    dt = std::min(dt, cfl_explicit * V[n] / (largest_q_plus_c * faces[n]));
  return dt;
}

void EulerSolver::step_explicit(double dt, const StageCallback& on_stage) {
  const std::size_t nn = U_.size();
  const std::vector<Vec2> x_n = x_;
  const std::vector<double> V_n = V_;
  std::vector<Conserved> VU_n(nn);
  for_nodes([&](std::size_t n0, std::size_t n1) {
    for (std::size_t n = n0; n < n1; ++n)
      for (int q = 0; q < 4; ++q) VU_n[n][q] = V_n[n] * U_[n][q];
  });
  SectionLoads stage_loads = loads_of(U_, x_, pose_);
  for (int k = 0; k < RungeKutta5::n_stages; ++k) {
    const double a = RungeKutta5::alpha[k];
    const SectionPose pose = on_stage(StageInfo{k + 1, a, t_ + a * dt, stage_loads});
    std::vector<Vec2> x_k = deformer_.positions(pose);
    const mesh::MovingFaces faces = mesh::compute_moving_faces(mesh_, topo_, x_n, x_k, a * dt, mesh::NormalsAt::midpoint);
    const mesh::FaceGeometry& g = faces.faces;
    const std::vector<double>& V_k = faces.areas;
    residual_.evaluate(U_, g, RungeKutta5::evaluate_dissipation[k], res_, k == 0);
    for_nodes([&](std::size_t n0, std::size_t n1) {
      for (std::size_t n = n0; n < n1; ++n)
        for (int q = 0; q < 4; ++q)
          U_[n][q] = (VU_n[n][q] - a * dt * (res_.flux[n][q] - res_.dissipation[n][q])) / V_k[n];
    });
    x_ = std::move(x_k);
    V_ = V_k;
    pose_ = pose;
    if (k + 1 < RungeKutta5::n_stages) stage_loads = loads_of(U_, x_, pose_);
  }
  t_ += dt;
  static_geometry_ = mesh::compute_face_geometry(mesh_, topo_, x_);
  have_previous_ = false;
  check_state("at t = " + std::to_string(t_) + " c/a_inf (explicit step)");
}

// ---------------------------------------------------------------------------------------------
// Dual time: BDF2 in physical time (BDF1 on the first step), 5-stage pseudo-time iterations with
// local steps and smoothing; the physical-time term is treated point-implicitly in each stage:
//   U(k) = U(0) - a dtau* / V [R(U(k-1)) + (3/2 V U(0) - 2 V_n U_n + 1/2 V_n-1 U_n-1) / dt],
//   dtau* = dtau / (1 + 3/2 a dtau / dt).
// Face sweeps: 3/2 s(n -> n+1) - 1/2 s(n-1 -> n), each exact, so the BDF2 GCL holds. The
// iterations start from U_n (SolverOptions::dual_time_extrapolate: from 2 U_n - U_n-1).
InnerConvergence EulerSolver::step_dual_time(double dt, const InnerIterations& inner, const SubiterationCallback& on_sub) {
  DualTimeLevel level;
  const InnerConvergence convergence = dual_time_subiterations(dt, inner, on_sub, level);
  x_prev_ = std::move(level.x_n);
  V_prev_ = std::move(level.V_n);
  U_prev_ = std::move(level.U_n);
  have_previous_ = true;
  x_ = std::move(level.x_new);
  V_ = std::move(level.V_new);
  pose_ = level.pose;
  t_ += dt;
  static_geometry_ = mesh::compute_face_geometry(mesh_, topo_, x_);
  check_state("at t = " + std::to_string(t_) + " c/a_inf (dual-time step)");
  return convergence;
}

SectionLoads EulerSolver::trial_subiteration(double dt, const SectionPose& pose) {
  const std::vector<Conserved> U_saved = U_;
  DualTimeLevel level;
  dual_time_subiterations(dt, InnerIterations{1, 0.0}, [&](const SubiterationInfo&) { return pose; }, level);
  const SectionLoads loads = loads_of(U_, level.x_new, level.pose);
  U_ = U_saved;
  return loads;
}

InnerConvergence EulerSolver::dual_time_subiterations(double dt, const InnerIterations& inner,
                                                      const SubiterationCallback& on_sub, DualTimeLevel& level) {
  const std::size_t nn = U_.size();
  const bool bdf2 = have_previous_;
  const double c_new = bdf2 ? 1.5 : 1.0, c_n = bdf2 ? -2.0 : -1.0, c_prev = bdf2 ? 0.5 : 0.0;
  level.x_n = x_;
  level.V_n = V_;
  level.U_n = U_;
  const std::vector<Vec2>& x_n = level.x_n;
  const std::vector<double>& V_n = level.V_n;
  const std::vector<Conserved>& U_n = level.U_n;
  // The known part of the physical-time term.
  std::vector<Conserved> S(nn);
  for_nodes([&](std::size_t n0, std::size_t n1) {
    for (std::size_t n = n0; n < n1; ++n)
      for (int q = 0; q < 4; ++q)
        S[n][q] = (c_n * V_n[n] * U_n[n][q] + (bdf2 ? c_prev * V_prev_[n] * U_prev_[n][q] : 0.0)) / dt;
  });
  mesh::FaceGeometry sweep_prev;
  if (bdf2) sweep_prev = mesh::compute_face_motion(mesh_, topo_, x_prev_, x_n, dt);
  if (!coarse_.empty()) coarse_.begin_step(bdf2 ? &x_prev_ : nullptr, x_n, dt, c_new, c_prev);
  // Optionally start the pseudo-time iterations from the linear extrapolation of the last two levels.
  if (bdf2 && options_.dual_time_extrapolate)
    for (std::size_t n = 0; n < nn; ++n)
      for (int q = 0; q < 4; ++q) U_[n][q] = 2.0 * U_n[n][q] - U_prev_[n][q];

  SectionPose pose = pose_;
  std::vector<Vec2> x_new = x_;
  std::vector<double> V_new = V_;
  mesh::FaceGeometry g;
  bool have_geometry = false;
  PseudoTimeProblem fine;
  fine.residual = &residual_;
  fine.geometry = &g;
  fine.V = &V_new;
  fine.smoothing = &smoothing_;
  fine.source = &S;
  fine.time = {c_new, dt};
  fine.cfl = options_.cfl;
  fine.hybrid = !coarse_.empty() && options_.multigrid.hybrid_smoother;
  InnerConvergence out;
  double first = 0.0;
  bool at_floor = false;
  for (int s = 0; s < inner.max_iterations; ++s) {
    const SectionPose next = on_sub(SubiterationInfo{s, t_ + dt, loads_of(U_, x_new, pose)});
    const bool moved = !mesh::same_position(next, pose);
    pose = next;
    if (!have_geometry || moved) {
      x_new = deformer_.positions(pose);
      mesh::MovingFaces faces = mesh::compute_moving_faces(mesh_, topo_, x_n, x_new, dt, mesh::NormalsAt::end);
      V_new = std::move(faces.areas);
      g = std::move(faces.faces);
      mesh::combine_bdf_sweeps(g, bdf2 ? &sweep_prev : nullptr, c_new, c_prev);
      if (!coarse_.empty()) coarse_.move_to(x_new);
      have_geometry = true;
    }
    const double rms = pseudo_time_step(U_, fine, scratch_);
    if (!coarse_.empty()) {
      pseudo_time_residual(U_, fine, res_, L_);
      coarse_.correct(L_, U_, fine.time);
    }
    if (s == 0) first = rms;
    out.iterations = s + 1;
    out.drop_orders = first > 0.0 && rms > 0.0 ? std::log10(first / rms) : 0.0;
    if (inner.drop_orders > 0.0 && s > 0 && out.drop_orders >= inner.drop_orders) break;
    at_floor = inner.residual_floor > 0.0 && s > 0 && rms <= inner.residual_floor;
    if (at_floor) break;
  }
  out.first_residual = first;
  out.reached = !(inner.drop_orders > 0.0) || out.drop_orders >= inner.drop_orders || at_floor;
  level.x_new = std::move(x_new);
  level.V_new = std::move(V_new);
  level.pose = pose;
  return out;
}

// ---------------------------------------------------------------------------------------------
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
    s.push_back({body.x(), body.y(), (pressure(U_[n]) - fs.p()) / fs.dynamic_pressure(), i > ni / 2 || i == 0});
  }
  return s;
}

}  // namespace flutterlab::flow
