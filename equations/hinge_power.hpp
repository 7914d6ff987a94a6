#pragma once
// Flap hinge moment and actuation power, nondimensional (paper Eqs. 32-34): the one implementation,
// used by the engine's closed-loop summary and by the scaling module's conversions.
//
//   H = 2 rho V^2 b^2 Ch                                    hinge moment per span
//   Hbar = H / (m omega^2 b^2) = (2/pi) (Ubar^2/mu) (omega_alpha/omega)^2 Ch                     (32)
//   Pbar = P / (m omega^3 b^2) = (2/pi) (Ubar^2/mu) (omega_alpha/omega)^3 Ch (dbeta/dt)/omega_alpha (33)
//   Pbar_av = (2/pi) (Ubar^2/mu) (omega_alpha/omega)^3 (1/(t2-t1)) int Ch (dbeta/dt)/omega_alpha dtbar (34)
//
// Time-domain results use omega = omega_alpha. The histories carry the power coefficient of the
// paper's Fig. 10, Ch d(beta)/d(tbar) (beta in rad); since tbar = omega_alpha t / (2 pi),
// (dbeta/dt)/omega_alpha = (1/(2 pi)) d(beta)/d(tbar) (docs/design.md 5). Dimensional values belong
// to the scaling module (scaling/hinge_power.hpp).
#include <vector>

namespace flutterlab::equations {

/// (2/pi) Ubar^2 / mu: Hbar per unit Ch at omega = omega_alpha (Eq. 32).
double hinge_moment_bar_per_ch(double ubar, double mu);

/// Eq. (32): Hbar from Ch, at frequency ratio omega_alpha/omega (1 in the time domain).
double hinge_moment_nondimensional(double ch, double ubar, double mu, double omega_alpha_over_omega = 1.0);

/// Eq. (33): Pbar from Ch and the power coefficient's rate d(beta)/d(tbar) (rad per tbar); with
/// ch = 1 and dbeta_dtbar a power coefficient (or its average, Eq. 34), Pbar of that coefficient.
double power_nondimensional(double ch, double dbeta_dtbar, double ubar, double mu,
                            double omega_alpha_over_omega = 1.0);

/// Linear interpolation of y at t (clamped to the ends). Throws std::invalid_argument for columns
/// of unequal length or none.
double interpolate(const std::vector<double>& t, const std::vector<double>& y, double at);

/// Eq. (34)'s time average of y over [t1, t2]: trapezoids between t1, the samples strictly inside
/// and t2, the ends interpolated linearly. positive_only averages max(y, 0) (the paper: "for some
/// applications one would use only the positive part"; clipped per sample, which is exact in the
/// limit of fine sampling). Throws std::invalid_argument for an empty interval.
double time_average(const std::vector<double>& t, const std::vector<double>& y, double t1, double t2,
                    bool positive_only = false);

}  // namespace flutterlab::equations
