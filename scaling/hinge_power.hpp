#pragma once
// Dimensional hinge moment and control power from a simulation's nondimensional histories
// (paper, Eqs. 32-34). Per unit span:
//   H = 2 rho V^2 b^2 Ch                                                (Eq. 32, dimensional)
//   P = H d(beta)/dt = 2 rho V^2 b^2 (omega_alpha / 2 pi) Ch d(beta)/d(tbar),  beta in rad
//   Hbar = H / (m omega^2 b^2) = (2 / pi)(Ubar^2 / mu)(omega_alpha / omega)^2 Ch          (Eq. 32)
//   Pbar = P / (m omega^3 b^2) = (2 / pi)(Ubar^2 / mu)(omega_alpha / omega)^3 Ch beta' / omega_alpha (33)
//   Pbar_av = (2 / pi)(Ubar^2 / mu)(omega_alpha / omega)^3 / (tbar2 - tbar1) int Ch beta'/omega_alpha dtbar
//   (34)
// with tbar = omega_alpha t / (2 pi), so d(beta)/dt = (omega_alpha / 2 pi) d(beta)/d(tbar) and
// beta' / omega_alpha = d(beta)/d(tbar) / (2 pi). The simulation's "power coefficient" is
// Ch d(beta)/d(tbar) (docs/design.md 5). The nondimensional values (taken with omega = omega_alpha)
// are the same for a model and its similar full-scale wing; the dimensional ones scale as
// hinge moment per span n_M n_L n_T^-2 and power per span n_M n_L n_T^-3.
// Check (paper): rho = 0.0023769 slug/ft^3, a = 1100 ft/s, c = 10 ft, M = 0.85, Ubar = 3:
//   H = 103,897 lbf ft/ft x Ch and P = 1874.05 hp/ft x Ch d(beta)/d(tbar).
#include <optional>
#include <vector>

#include "scaling/wing_description.hpp"

namespace flutterlab::scaling {

struct DimensionalScales {
  double hinge_moment_per_span_n = 0.0;  // N m/m per unit Ch: 2 rho V^2 b^2
  double power_per_span_w_m = 0.0;       // W/m per unit Ch d(beta)/d(tbar): H scale x omega_alpha / 2 pi
  double time_per_tbar_s = 0.0;          // one tbar = 2 pi / omega_alpha
  double rad_s_per_rad_per_tbar = 0.0;   // d(beta)/dt per unit d(beta)/d(tbar): omega_alpha / 2 pi
};

DimensionalScales compute_dimensional_scales(const FlightCondition& c);

/// The nondimensional Hbar per unit Ch and Pbar per unit power coefficient (omega = omega_alpha;
/// equations/hinge_power.hpp), after checking that Ubar and mu are positive.
struct NondimensionalScales {
  double hinge_moment_bar_per_ch;          // (2 / pi) Ubar^2 / mu
  double power_bar_per_power_coefficient;  // (2 / pi) Ubar^2 / mu / (2 pi)
};
NondimensionalScales compute_nondimensional_scales(double ubar, double mass_ratio);

/// Eq. (34)'s time average of a sampled power coefficient over [tbar1, tbar2]
/// (equations::time_average after checking the columns); positive_only averages max(P, 0) (the
/// paper: "for some applications one would use only the positive part"). Throws ScalingInputError
/// for unsorted or mismatched columns ("tbar", "power_coefficient") or an empty interval ("tbar_1",
/// "tbar_2").
double average_power_coefficient(const std::vector<double>& tbar, const std::vector<double>& power,
                                 double tbar1, double tbar2, bool positive_only = false);

/// The model's flight condition from the full-scale one and the ratios (b, V, rho, omega_alpha,
/// span scaled; Ubar unchanged; gas properties of the model unknown, so Mach is not carried).
FlightCondition scale_to_model(const FlightCondition& full_scale, double length_ratio, double velocity_ratio,
                               double density_ratio);

}  // namespace flutterlab::scaling
