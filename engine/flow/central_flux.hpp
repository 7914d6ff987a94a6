#pragma once
// The convective flux of the node-centred finite volumes (euler_residual.hpp): the physical flux
// through a face and the central average across a dual face on the moving mesh,
//   f_ik = [ (F(U_i) + F(U_k)) . n_ik - w_ik (U_i + U_k) ] / 2,
//   F(U) . n = (rho Vn, rho u Vn + p nx, rho v Vn + p ny, (E + p) Vn),  Vn = u nx + v ny,
// with n the face's integrated normal and w its sweep rate (the moving-mesh term, so that with the
// exact sweeps of mesh/dual_metrics the geometric conservation law holds).
#include "engine/flow/ideal_gas.hpp"

namespace flutterlab::flow {

/// F(U) . n at the state U with velocity (u, v) and pressure p.
inline Conserved flux_normal(const Conserved& U, double u, double v, double p, const Vec2& n) {
  const double vn = u * n.x() + v * n.y();
  return {U[0] * vn, U[1] * vn + p * n.x(), U[2] * vn + p * n.y(), (U[3] + p) * vn};
}

/// The physical flux F(U) = (fx, fy) of a node from its momenta (ru, rv), energy E, velocity (u, v)
/// and pressure p.
inline void physical_flux(double ru, double rv, double E, double u, double v, double p, double fx[4],
                          double fy[4]) {
  fx[0] = ru, fx[1] = ru * u + p, fx[2] = ru * v, fx[3] = (E + p) * u;
  fy[0] = rv, fy[1] = rv * u, fy[2] = rv * v + p, fy[3] = (E + p) * v;
}

/// One component of the central face flux from the two nodes' physical fluxes fx, fy and states U.
inline double central_face_flux(double fx_a, double fx_b, double fy_a, double fy_b, double U_a, double U_b,
                                double nx, double ny, double w) {
  return 0.5 * ((fx_a + fx_b) * nx + (fy_a + fy_b) * ny - w * (U_a + U_b));
}

/// The face's spectral radius lambda = |Vn - w| + a |n| from the two nodes' velocities and sound speeds.
inline double face_spectral_radius(double u_a, double u_b, double v_a, double v_b, double c_a, double c_b,
                                   double nx, double ny, double w) {
  const double vnorm = 0.5 * ((u_a + u_b) * nx + (v_a + v_b) * ny);
  return std::abs(vnorm - w) + 0.5 * (c_a + c_b) * std::sqrt(nx * nx + ny * ny);
}

}  // namespace flutterlab::flow
