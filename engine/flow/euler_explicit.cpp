// EulerSolver, unsteady runs with the explicit five-stage scheme, the paper's (docs/engine.md, "Euler
// engine"). Unsteady, explicit: the mesh of stage k is the pose's; its faces sweep from x_n to x(k) over
// alpha_k dt, so V(x(k)) = V_n + alpha_k dt sum(sweeps) exactly and uniform flow is kept.
#include <algorithm>
#include <cmath>
#include <string>

#include "engine/core/errors.hpp"
#include "engine/flow/euler_solver.hpp"
#include "engine/flow/runge_kutta5.hpp"

namespace flutterlab::flow {

double EulerSolver::explicit_time_step() const {
  Residual r;
  residual_.evaluate(U_, static_geometry_, false, r);
  double dt = 1e300;
  for (std::size_t n = 0; n < U_.size(); ++n)
    dt = std::min(dt, options_.cfl_explicit * V_[n] / r.spectral_radius[n]);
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
    const mesh::MovingFaces faces =
        mesh::compute_moving_faces(mesh_, topo_, x_n, x_k, a * dt, mesh::NormalsAt::midpoint);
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
  history_ = 0;
  check_state("at t = " + std::to_string(t_) + " c/a_inf (explicit step)");
}

}  // namespace flutterlab::flow
