#pragma once
// Flutter boundaries: the Theodorsen flutter point with its tables, and the independent points of a
// flutter sweep (each a Case of kind flutter that can run as its own job, e.g. a Slurm array task).
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "engine/case/case.hpp"
#include "engine/core/progress.hpp"
#include "engine/linear_aero/classical_flutter.hpp"
#include "engine/simulation/coupled_run.hpp"
#include "engine/simulation/run_result.hpp"
#include "engine/structure/section_dynamics.hpp"
#include "engine/structure/typical_section.hpp"

namespace flutterlab::analysis {

/// The V-g and V-f diagrams of a table with columns mode, ubar, damping_g and frequency_ratio: one
/// series per mode, the flutter point (zero damping) and the static divergence speed marked.
std::vector<simulation::TableView> vg_vf_views(const std::string& method, const std::string& style);

struct TheodorsenFlutter {
  linear_aero::FlutterPoint exact;  // exact C(k), 3 DOF (plunge, pitch, flap) or 2
  linear_aero::FlutterPoint jones;  // Jones' C(k): what the time-domain model has
  double largest_ubar_scanned = 0.0;
  simulation::ResultTable
      vg_table;  // "v_g": p-k, columns mode, ubar, damping_g, frequency_ratio, reduced_frequency
  simulation::ResultTable k_table;  // "k_method": mode, reduced_frequency, ubar, damping_g, frequency_ratio
};

/// The flutter point of the section with Theodorsen's aerodynamics, and (with_tables) the p-k V-g
/// table over 0.1 - 1.5 Ubar_F (or 0.1 - 10 without flutter) and the k-method branches. n_dof 2: the
/// flap locked (plunge and pitch).
TheodorsenFlutter compute_theodorsen_flutter(const structure::SectionParameters& s, bool with_tables,
                                             int n_dof = 3);

/// The time-domain (Jones finite-state) flutter speed: the lowest Ubar at which an eigenvalue of the
/// state matrix crosses into the right half plane (scan, then bisection to ~1e-12). Returns 0 when
/// none below ubar_max. FlapMode::driven holds the flap at zero (the 2-DOF plunge-pitch section).
double jones_time_domain_flutter_ubar(const structure::SectionParameters& s, double ubar_max = 20.0,
                                      structure::FlapMode flap = structure::FlapMode::free);

/// Growth rate and frequency of a response at one trial speed (what a coupled run gives).
struct ResponseEstimate {
  double growth_rate_per_tbar = 0.0;
  double frequency_ratio = 0.0;
  double confidence = 0.0;
  double steps_per_tbar = 0.0;  // the time steps per tbar the response ran at (0: not a stepped run)
  // It grew into a limit cycle of this pitch amplitude (NaN: it did not); the growth rate is then
  // its onset's.
  double limit_cycle_alpha_amplitude_deg = std::numeric_limits<double>::quiet_NaN();
  bool limit_cycle() const { return !std::isnan(limit_cycle_alpha_amplitude_deg); }
};

struct BracketOptions {
  double ubar_low = 0.5;   // a speed expected below flutter
  double ubar_high = 4.0;  // a speed expected above; raised by 25 % steps until bracketed
  double relative_tolerance = 1e-4;
  int max_evaluations = 24;
};

struct BracketTrial {
  double ubar, growth_rate_per_tbar, frequency_ratio;
  double steps_per_tbar = 0.0;  // ResponseEstimate::steps_per_tbar
  int round = 0;                // the round of the search it ran in (1, 2, ...)
  double limit_cycle_alpha_amplitude_deg = std::numeric_limits<double>::quiet_NaN();  // ResponseEstimate's
  bool limit_cycle() const { return !std::isnan(limit_cycle_alpha_amplitude_deg); }
};

struct BracketResult {
  bool found = false;
  double ubar = 0.0;                 // growth rate zero: the estimate the search ended with
  double frequency_ratio = 0.0;      // interpolated linearly at it between the bracket's trials
  std::vector<BracketTrial> trials;  // every response run, in order
  int rounds = 0;                    // rounds of (at most two) trials run
};

/// One round of a flutter search: the responses at the given speeds (one or two), independent of
/// each other, so a caller may run them side by side; their estimates in the same order.
using ResponseRound = std::function<std::vector<ResponseEstimate>(const std::vector<double>& ubars)>;

/// The flutter speed by root finding on the damping of responses at trial speeds (the way a CFD
/// flutter point is found), in rounds of two trials (docs/engine.md, "The flutter search"):
/// round 1 runs ubar_low and ubar_high; while no trial is unstable the next round runs 1.25 and
/// 1.25^2 times the highest, while none is stable 0.8 and 0.64 times the lowest (down to a fifth of
/// ubar_low). Once the growth rate changes sign between two trials, the zero is estimated by the
/// highest-order interpolation at hand (the secant; the quadratic with the nearest other trial; the
/// cubic with one trial beyond each end of the bracket), its error by the difference to the lower
/// orders', and each round runs two speeds twice that error either side of the estimate.
/// The search ends when the bracket is narrower than relative_tolerance, or (the bracket within 16
/// times it) the cubic's error is below a quarter of it, or after max_evaluations trials. The speeds
/// a round runs depend only on the trials before it, so the result does not depend on how a round is run.
BracketResult search_flutter_speed(const ResponseRound& responses, const BracketOptions& options = {});

/// The same search with the trials of each round run one after another by `response`.
BracketResult bracket_flutter_speed(const std::function<ResponseEstimate(double ubar)>& response,
                                    const BracketOptions& options = {});

}  // namespace flutterlab::analysis
