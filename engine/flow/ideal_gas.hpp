#pragma once
// The ideal gas: the only place that knows the Euler equations' physics.
// Nondimensional (docs/design.md 2): density by rho_inf, velocity by a_inf, pressure by rho_inf a_inf^2,
// so the freestream has rho = 1, |u| = M, p = 1 / gamma, a = 1.
//   U = (rho, rho u, rho v, E),  p = (gamma - 1) (E - rho (u^2 + v^2) / 2),
//   F(U) . n = (rho Vn, rho u Vn + p nx, rho v Vn + p ny, (E + p) Vn),  Vn = u nx + v ny.
#include <array>
#include <cmath>

#include "engine/core/types.hpp"

namespace flutterlab::flow {

using Conserved = std::array<double, 4>;

inline constexpr double gamma_gas = gamma_air;

inline double pressure(const Conserved& U) {
  return (gamma_gas - 1.0) * (U[3] - 0.5 * (U[1] * U[1] + U[2] * U[2]) / U[0]);
}
inline double sound_speed(double rho, double p) { return std::sqrt(gamma_gas * p / rho); }

inline Conserved conserved(double rho, double u, double v, double p) {
  return {rho, rho * u, rho * v, p / (gamma_gas - 1.0) + 0.5 * rho * (u * u + v * v)};
}

/// Freestream from Mach number and incidence (radians).
struct Freestream {
  double mach = 0.5;
  double alpha = 0.0;
  double u() const { return mach * std::cos(alpha); }
  double v() const { return mach * std::sin(alpha); }
  double p() const { return 1.0 / gamma_gas; }
  Conserved state() const { return conserved(1.0, u(), v(), p()); }
  double dynamic_pressure() const { return 0.5 * mach * mach; }
};

}  // namespace flutterlab::flow
