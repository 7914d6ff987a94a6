#pragma once
// The damping summary of a response history (kind response): growth rate, frequency and damping
// ratio of the mode that dominates the end of the record (matrix pencil over xi, alpha, beta), with
// the fit's confidence and a log-decrement check on the pitch.
//
// Summary names (docs/design.md 5): growth_rate_per_tbar (ln of amplitude per tbar; > 0 grows),
// frequency_ratio (omega / omega_alpha), damping_ratio (-sigma / |s|), damping_fit_confidence
// (1 - relative residual of the fit, 0..1), log_decrement_growth_rate_per_tbar and
// log_decrement_frequency_ratio (the check), unstable (growth_rate_per_tbar > 0, or a limit cycle
// the response grew into), limit_cycle, limit_cycle_alpha_amplitude_deg and
// limit_cycle_frequency_ratio (a response that settled at a nonzero amplitude: docs/engine.md,
// "Limit cycles").
#include <optional>
#include <string>
#include <vector>

#include "engine/case/case.hpp"
#include "engine/simulation/run_result.hpp"

namespace flutterlab::analysis {

/// The damping summary; a figure the record does not give is absent (a response too short for a fit
/// has growth_rate_per_tbar from the amplitude ratio, frequency_ratio NaN and no damping_ratio).
struct ResponseDamping {
  std::optional<double> growth_rate_per_tbar, frequency_ratio, damping_ratio;
  std::optional<bool> unstable;
  std::optional<double> fit_confidence;
  std::optional<double> log_decrement_growth_rate_per_tbar, log_decrement_frequency_ratio;
  // The pitch's limit cycle (analysis::limit_cycle over the whole record at every step): whether
  // there is one (absent: fewer than limit_cycle_min_cycles cycles), its amplitude (half the peak to
  // peak) and frequency.
  std::optional<bool> limit_cycle;
  std::optional<double> limit_cycle_alpha_amplitude_deg, limit_cycle_frequency_ratio;
  // The growth of the pitch amplitude over the first quarter of the cycles, per tbar: the small
  // motion's growth where the fit has only the limit cycle to describe.
  std::optional<double> limit_cycle_onset_growth_rate_per_tbar;
  // The pitch's cycles (upward crossings of the last half's mean): the middle of each, tbar, and its
  // amplitude, deg (the table "pitch_cycles").
  std::vector<double> cycle_tbar, cycle_alpha_amplitude_deg;
};

/// The damping summary of a response history (at least two rows), and notes on its quality.
/// `skip_tbar`: the start of the record left out of the fit (initial transient), tbar.
ResponseDamping response_damping(const simulation::TimeHistory& h, std::vector<std::string>& notes,
                                 double skip_tbar = 0.0);

/// The least-stable oscillatory eigenvalue: growth per tbar and frequency over omega_alpha.
struct LeastStableEigenvalue {
  double growth_rate_per_tbar = 0.0, frequency_ratio = 0.0;
};

/// For Theodorsen cases: the exact least-stable oscillatory eigenvalue of the finite-state system
/// (summary exact_growth_rate_per_tbar and exact_frequency_ratio, a cross-check of the fit); none
/// when the eigenvalues fail or none is oscillatory.
std::optional<LeastStableEigenvalue> theodorsen_least_stable_eigenvalue(const simulation::Case& c);

}  // namespace flutterlab::analysis
