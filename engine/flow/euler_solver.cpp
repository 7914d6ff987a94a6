#include "engine/flow/euler_solver.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/core/errors.hpp"
#include "engine/core/vector_clones.hpp"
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
      residual_(mesh_, topo_, {options.k2, options.k4, options.inner}, options.freestream),
      smoothing_(mesh_.ni(), mesh_.nj(), ResidualSmoothing::epsilon_for(options.cfl)) {
  build_levels();
  set_pose(SectionPose{});
  set_uniform_flow();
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
  update_level_geometry();
}

namespace {

// A dual-time stage's residual, R = flux - dissipation + physical-time term, per node and component.
FLUTTERLAB_VECTOR_CLONES void stage_residual(const std::vector<Conserved>& flux, const std::vector<Conserved>& dissipation,
                                             const std::vector<Conserved>& time_term, std::vector<Conserved>& R) {
  const std::size_t n = 4 * flux.size();
  const double* f = flux.front().data();
  const double* d = dissipation.front().data();
  const double* t = time_term.front().data();
  double* r = R.front().data();
#pragma GCC ivdep
  for (std::size_t k = 0; k < n; ++k) r[k] = f[k] - d[k] + t[k];
}

// A stage's point-implicit step: U = U(0) - factor R, the factor per node.
FLUTTERLAB_VECTOR_CLONES void stage_update(const std::vector<Conserved>& U0, const double* factor,
                                           const std::vector<Conserved>& R, std::vector<Conserved>& U) {
  const std::size_t nn = U0.size();
#pragma GCC ivdep
  for (std::size_t n = 0; n < nn; ++n)
    for (int q = 0; q < 4; ++q) U[n][q] = U0[n][q] - factor[n] * R[n][q];
}

}  // namespace

double EulerSolver::rms_density(const std::vector<Conserved>& R, const std::vector<double>& V) const {
  double s = 0.0;
  for (std::size_t n = 0; n < R.size(); ++n) s += (R[n][0] / V[n]) * (R[n][0] / V[n]);
  return std::sqrt(s / static_cast<double>(R.size()));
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
  // Coarse levels: the states at their far-field nodes (every 2^l-th).
  int stride = 1;
  for (CoarseLevel& c : levels_) {
    stride *= 2;
    std::vector<Conserved> sc(c.mesh.ni());
    for (int i = 0; i < c.mesh.ni(); ++i) sc[i] = states[i * stride];
    c.residual->set_farfield_states(std::move(sc));
  }
  residual_.set_farfield_states(std::move(states));
}

// ---------------------------------------------------------------------------------------------
// Steady: local time steps, residual smoothing, static mesh; FAS multigrid on coarse levels made
// of every other node (Jameson 1983, "Solution of the Euler equations by a multigrid method"):
//   1. one 5-stage iteration on the fine mesh;
//   2. on each coarser level: inject U, restrict the finer residual R (sums with the transposed
//      interpolation weights), forcing P = restricted R - R_coarse(U_coarse), one 5-stage iteration
//      of R_coarse + P, and recursively coarser (a sawtooth V cycle, no post-smoothing);
//   3. interpolate (bilinear in index space) each level's change back to the finer level.
void EulerSolver::build_levels() {
  levels_.clear();
  const mesh::OMesh* finer = &mesh_;
  for (int l = 1; l < options_.multigrid_levels; ++l) {
    if (finer->ni() / 2 < 16 || finer->nj() < 5) break;
    CoarseLevel c;
    std::vector<int> fi, fj;
    c.mesh = mesh::coarsen_o_mesh(*finer, fi, fj);
    c.topo = mesh::make_edge_topology(c.mesh);
    const int nic = c.mesh.ni(), njc = c.mesh.nj(), nif = finer->ni(), njf = finer->nj();
    c.node_of_finer.resize(static_cast<std::size_t>(c.mesh.n_nodes()));
    for (int j = 0; j < njc; ++j)
      for (int i = 0; i < nic; ++i) c.node_of_finer[c.mesh.node(i, j)] = static_cast<int>(finer->node(fi[i], fj[j]));
    c.from_finer.resize(static_cast<std::size_t>(finer->n_nodes()));
    for (int j = 0; j < njf; ++j) {
      // Coarse rings around fine ring j and their weights.
      int J0 = 0, J1 = 0;
      double w1 = 0.0;
      for (int J = 0; J + 1 < njc; ++J)
        if (fj[J] <= j && j <= fj[J + 1]) {
          J0 = J;
          J1 = J + 1;
          w1 = static_cast<double>(j - fj[J]) / (fj[J + 1] - fj[J]);
          break;
        }
      for (int i = 0; i < nif; ++i) {
        Transfer t{};
        const int I0 = i / 2, I1 = (i % 2) ? (I0 + 1) % nic : I0;
        const double wi1 = (i % 2) ? 0.5 : 0.0;
        const int ci[2] = {I0, I1};
        const double wi[2] = {1.0 - wi1, wi1};
        const int cj[2] = {J0, J1};
        const double wj[2] = {1.0 - w1, w1};
        for (int a = 0; a < 2; ++a)
          for (int b = 0; b < 2; ++b) {
            const double w = wi[a] * wj[b];
            if (w <= 0.0) continue;
            t.coarse[t.count] = static_cast<int>(c.mesh.node(ci[a], cj[b]));
            t.weight[t.count] = w;
            ++t.count;
          }
        c.from_finer[finer->node(i, j)] = t;
      }
    }
    levels_.push_back(std::move(c));
    finer = &levels_.back().mesh;
  }
  // The residual objects point at their level's mesh: make them once the vector no longer moves.
  for (CoarseLevel& c : levels_)
    c.residual = std::make_unique<EulerResidual>(
        c.mesh, c.topo, ResidualOptions{options_.k2_coarse, options_.k4_coarse, options_.inner}, options_.freestream);
}

void EulerSolver::update_level_geometry() {
  const std::vector<Vec2>* x_finer = &x_;
  for (CoarseLevel& c : levels_) {
    c.x.resize(c.node_of_finer.size());
    for (std::size_t k = 0; k < c.x.size(); ++k) c.x[k] = (*x_finer)[c.node_of_finer[k]];
    c.g = mesh::compute_face_geometry(c.mesh, c.topo, c.x);
    c.V = mesh::compute_dual_areas(c.mesh, c.topo, c.x);
    c.U.assign(c.x.size(), options_.freestream.state());
    x_finer = &c.x;
  }
}

FLUTTERLAB_VECTOR_CLONES double EulerSolver::rk5_local(std::vector<Conserved>& U, const std::vector<double>& V, const mesh::FaceGeometry& g,
                              const EulerResidual& residual, const std::vector<Conserved>* forcing,
                              const ResidualSmoothing* smoothing, Residual& res, double cfl) {
  const std::size_t nn = U.size();
  U0_ = U;
  R_.resize(nn);
  dt_local_.resize(nn);
  double rms = 0.0;
  for (int k = 0; k < RungeKutta5::n_stages; ++k) {
    residual.evaluate(U, g, RungeKutta5::evaluate_dissipation[k], res, k == 0);
    if (k == 0)
      for (std::size_t n = 0; n < nn; ++n) dt_local_[n] = cfl / res.spectral_radius[n];  // dt / V
    for (std::size_t n = 0; n < nn; ++n)
      for (int q = 0; q < 4; ++q)
        R_[n][q] = res.flux[n][q] - res.dissipation[n][q] + (forcing ? (*forcing)[n][q] : 0.0);
    if (k == 0) rms = rms_density(R_, V);
    // Smooth the local update dt R / V (not R): the local steps vary strongly across the mesh.
    for (std::size_t n = 0; n < nn; ++n)
      for (int q = 0; q < 4; ++q) R_[n][q] *= dt_local_[n];
    if (smoothing) smoothing->apply(R_);
    const double a = RungeKutta5::alpha[k];
    for (std::size_t n = 0; n < nn; ++n)
      for (int q = 0; q < 4; ++q) U[n][q] = U0_[n][q] - a * R_[n][q];
  }
  return rms;
}

void EulerSolver::coarse_cycle(std::size_t l, const std::vector<Conserved>& R_finer, std::vector<Conserved>& U_finer) {
  CoarseLevel& c = levels_[l];
  const std::size_t nc = c.U.size();
  for (std::size_t k = 0; k < nc; ++k) c.U[k] = U_finer[c.node_of_finer[k]];
  c.U_start = c.U;
  std::vector<Conserved> restricted(nc, Conserved{0, 0, 0, 0});
  for (std::size_t f = 0; f < R_finer.size(); ++f) {
    const Transfer& t = c.from_finer[f];
    for (int m = 0; m < t.count; ++m)
      for (int q = 0; q < 4; ++q) restricted[t.coarse[m]][q] += t.weight[m] * R_finer[f][q];
  }
  c.residual->evaluate(c.U, c.g, true, c.res);
  c.P.resize(nc);
  for (std::size_t k = 0; k < nc; ++k)
    for (int q = 0; q < 4; ++q) c.P[k][q] = restricted[k][q] - (c.res.flux[k][q] - c.res.dissipation[k][q]);
  rk5_local(c.U, c.V, c.g, *c.residual, &c.P, nullptr, c.res, options_.cfl_coarse);
  if (l + 1 < levels_.size()) {
    c.residual->evaluate(c.U, c.g, true, c.res);
    c.R.resize(nc);
    for (std::size_t k = 0; k < nc; ++k)
      for (int q = 0; q < 4; ++q) c.R[k][q] = c.res.flux[k][q] - c.res.dissipation[k][q] + c.P[k][q];
    coarse_cycle(l + 1, c.R, c.U);
  }
  for (std::size_t f = 0; f < U_finer.size(); ++f) {
    const Transfer& t = c.from_finer[f];
    for (int m = 0; m < t.count; ++m)
      for (int q = 0; q < 4; ++q) U_finer[f][q] += t.weight[m] * (c.U[t.coarse[m]][q] - c.U_start[t.coarse[m]][q]);
  }
}

double EulerSolver::steady_iteration() {
  update_farfield_vortex();
  const double rms = rk5_local(U_, V_, static_geometry_, residual_, nullptr, &smoothing_, res_, options_.cfl);
  if (!levels_.empty()) {
    residual_.evaluate(U_, static_geometry_, true, res_);
    std::vector<Conserved> R(U_.size());
    for (std::size_t n = 0; n < U_.size(); ++n)
      for (int q = 0; q < 4; ++q) R[n][q] = res_.flux[n][q] - res_.dissipation[n][q];
    coarse_cycle(0, R, U_);
  }
  return rms;
}

SteadyResult EulerSolver::solve_steady(const SteadyControls& c, const RunControl& control) {
  SteadyResult r;
  double first = 0.0;
  for (int it = 1; it <= c.max_iterations; ++it) {
    control.check_cancelled();
    const double rms = steady_iteration();
    if (it == 1) first = rms;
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
  for (std::size_t n = 0; n < nn; ++n)
    for (int q = 0; q < 4; ++q) VU_n[n][q] = V_n[n] * U_[n][q];
  SectionLoads stage_loads = loads_of(U_, x_, pose_);
  for (int k = 0; k < RungeKutta5::n_stages; ++k) {
    const double a = RungeKutta5::alpha[k];
    const SectionPose pose = on_stage(StageInfo{k + 1, a, t_ + a * dt, stage_loads});
    std::vector<Vec2> x_k = deformer_.positions(pose);
    const mesh::MovingFaces faces = mesh::compute_moving_faces(mesh_, topo_, x_n, x_k, a * dt, mesh::NormalsAt::midpoint);
    const mesh::FaceGeometry& g = faces.faces;
    const std::vector<double>& V_k = faces.areas;
    residual_.evaluate(U_, g, RungeKutta5::evaluate_dissipation[k], res_, k == 0);
    for (std::size_t n = 0; n < nn; ++n)
      for (int q = 0; q < 4; ++q)
        U_[n][q] = (VU_n[n][q] - a * dt * (res_.flux[n][q] - res_.dissipation[n][q])) / V_k[n];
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
double EulerSolver::step_dual_time(double dt, int subiterations, const SubiterationCallback& on_sub) {
  DualTimeLevel level;
  const double ratio = dual_time_subiterations(dt, subiterations, on_sub, level);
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
  return ratio;
}

SectionLoads EulerSolver::trial_subiteration(double dt, const SectionPose& pose) {
  const std::vector<Conserved> U_saved = U_;
  DualTimeLevel level;
  dual_time_subiterations(dt, 1, [&](const SubiterationInfo&) { return pose; }, level);
  const SectionLoads loads = loads_of(U_, level.x_new, level.pose);
  U_ = U_saved;
  return loads;
}

double EulerSolver::dual_time_subiterations(double dt, int subiterations, const SubiterationCallback& on_sub,
                                            DualTimeLevel& level) {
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
  for (std::size_t n = 0; n < nn; ++n)
    for (int q = 0; q < 4; ++q)
      S[n][q] = (c_n * V_n[n] * U_n[n][q] + (bdf2 ? c_prev * V_prev_[n] * U_prev_[n][q] : 0.0)) / dt;
  mesh::FaceGeometry sweep_prev;
  if (bdf2) sweep_prev = mesh::compute_face_motion(mesh_, topo_, x_prev_, x_n, dt);
  // Optionally start the pseudo-time iterations from the linear extrapolation of the last two levels.
  if (bdf2 && options_.dual_time_extrapolate)
    for (std::size_t n = 0; n < nn; ++n)
      for (int q = 0; q < 4; ++q) U_[n][q] = 2.0 * U_n[n][q] - U_prev_[n][q];

  SectionPose pose = pose_;
  std::vector<Vec2> x_new = x_;
  std::vector<double> V_new = V_;
  mesh::FaceGeometry g;
  bool have_geometry = false;
  double first = 0.0, last = 0.0;
  R_.resize(nn);
  dt_local_.resize(nn);
  for (int s = 0; s < subiterations; ++s) {
    const SectionPose next = on_sub(SubiterationInfo{s, t_ + dt, loads_of(U_, x_new, pose)});
    const bool moved = !mesh::same_position(next, pose);
    pose = next;
    if (!have_geometry || moved) {
      x_new = deformer_.positions(pose);
      mesh::MovingFaces faces = mesh::compute_moving_faces(mesh_, topo_, x_n, x_new, dt, mesh::NormalsAt::end);
      V_new = std::move(faces.areas);
      g = std::move(faces.faces);
      auto combine = [&](std::vector<double>& sweep, const std::vector<double>* prev) {
        for (std::size_t e = 0; e < sweep.size(); ++e) sweep[e] = c_new * sweep[e] - (prev ? c_prev * (*prev)[e] : 0.0);
      };
      combine(g.edge_sweep, bdf2 ? &sweep_prev.edge_sweep : nullptr);
      combine(g.wall_sweep, bdf2 ? &sweep_prev.wall_sweep : nullptr);
      combine(g.far_sweep, bdf2 ? &sweep_prev.far_sweep : nullptr);
      have_geometry = true;
    }
    U0_ = U_;
    // The physical-time term of the new level at U(0), the same in every stage.
    T_.resize(nn);
    for (std::size_t n = 0; n < nn; ++n) {
      const double w = c_new * V_new[n] / dt;
      for (int q = 0; q < 4; ++q) T_[n][q] = w * U0_[n][q] + S[n][q];
    }
    for (int k = 0; k < RungeKutta5::n_stages; ++k) {
      residual_.evaluate(U_, g, RungeKutta5::evaluate_dissipation[k], res_, k == 0);
      if (k == 0) {  // per stage and node: dtau* / V, the point-implicit step of the stage
        stage_factor_.resize(RungeKutta5::n_stages * nn);
        for (std::size_t n = 0; n < nn; ++n) dt_local_[n] = options_.cfl * V_new[n] / res_.spectral_radius[n];
        for (int kk = 0; kk < RungeKutta5::n_stages; ++kk) {
          const double a = RungeKutta5::alpha[kk];
          double* f = stage_factor_.data() + kk * nn;
          for (std::size_t n = 0; n < nn; ++n) f[n] = a * dt_local_[n] / (V_new[n] * (1.0 + c_new * a * dt_local_[n] / dt));
        }
      }
      stage_residual(res_.flux, res_.dissipation, T_, R_);
      if (k == 0) {
        last = rms_density(R_, V_new);
        if (s == 0) first = last;
      }
      smoothing_.apply(R_);
      stage_update(U0_, stage_factor_.data() + k * nn, R_, U_);
    }
  }
  level.x_new = std::move(x_new);
  level.V_new = std::move(V_new);
  level.pose = pose;
  return first > 0.0 ? last / first : 0.0;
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
