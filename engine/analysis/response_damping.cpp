#include "engine/analysis/response_damping.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/number_text.hpp"
#include "engine/analysis/damping.hpp"
#include "engine/case/case_section.hpp"
#include "engine/core/types.hpp"
#include "engine/linear_aero/wagner_finite_state.hpp"
#include "engine/simulation/coupled_run.hpp"

namespace flutterlab::analysis {
namespace {
// The pitch from row `first` on at every step (the rows of uniform spacing), for limit_cycle.
std::optional<LimitCycle> pitch_limit_cycle(const simulation::TimeHistory& h, std::size_t first) {
  if (h.size() < first + 3) return std::nullopt;
  const double dt = h.tbar[first + 1] - h.tbar[first];
  if (!(dt > 0.0)) return std::nullopt;
  std::vector<double> alpha;
  for (std::size_t i = first; i < h.size(); ++i) {
    if (i > first && std::abs((h.tbar[i] - h.tbar[i - 1]) - dt) > 1e-9 * dt) break;
    alpha.push_back(h.alpha_deg[i]);
  }
  LimitCycle lco = limit_cycle(alpha, dt);
  for (double& t : lco.cycle_time) t += h.tbar[first];
  lco.settled_from += h.tbar[first];
  return lco;
}
}  // namespace

ResponseDamping response_damping(const simulation::TimeHistory& h, std::vector<std::string>& notes,
                                 double skip_tbar) {
  if (h.size() < 2) throw std::logic_error("response_damping: no history");
  ResponseDamping d;
  if (h.size() < 16) {
    // Too short to fit (a response stopped by timeline.stop_alpha_deg within a few steps): the growth
    // of the pitch amplitude from the first to the last row, no frequency.
    const double a0 = std::abs(h.alpha_deg.front()), a1 = std::abs(h.alpha_deg.back());
    const double span = h.tbar.back() - h.tbar.front();
    if (a0 > 0.0 && a1 > 0.0 && span > 0.0) {
      const double g = std::log(a1 / a0) / span;
      d.growth_rate_per_tbar = g;
      d.frequency_ratio = std::numeric_limits<double>::quiet_NaN();
      d.unstable = g > 0.0;
      d.fit_confidence = 0.0;
    }
    notes.push_back("The response has only " + std::to_string(h.size()) +
                    " rows, too few for a damped-sinusoid fit: growth from the pitch amplitude's ratio, no "
                    "frequency.");
    return d;
  }
  // Uniform samples from skip_tbar on, at most ~200 of them.
  std::size_t first = 0;
  while (first < h.size() && h.tbar[first] < skip_tbar - 1e-12) ++first;
  const std::size_t n_avail = h.size() - first;
  const std::size_t stride = std::max<std::size_t>(1, n_avail / 200);
  std::vector<std::vector<double>> channels(3);
  const double dt = n_avail > stride ? h.tbar[first + stride] - h.tbar[first] : 0.0;
  for (std::size_t i = first; i < h.size(); i += stride) {
    // the last row may be off this stride's grid: uniform spacing only
    if (i > first && std::abs((h.tbar[i] - h.tbar[i - stride]) - dt) > 1e-9 * dt) break;
    channels[0].push_back(h.xi[i]);
    channels[1].push_back(h.alpha_deg[i]);
    channels[2].push_back(h.beta_deg[i]);
  }
  std::vector<std::vector<double>> used;
  for (auto& ch : channels) {
    bool nonzero = false;
    for (double v : ch) nonzero = nonzero || v != 0.0;
    if (nonzero) used.push_back(ch);
  }
  if (used.empty() || !(dt > 0.0)) {
    notes.push_back("The response is identically zero: no damping estimate.");
    return d;
  }
  const DampingFit fit = fit_damped_sinusoids(used, dt);
  if (fit.dominant >= 0) {
    const DampedMode& m = fit.modes[static_cast<std::size_t>(fit.dominant)];
    // the samples are in tbar: sigma per tbar, omega in rad per tbar = 2 pi omega / omega_alpha
    d.growth_rate_per_tbar = m.growth_rate;
    d.frequency_ratio = m.frequency / (2.0 * 3.14159265358979323846);
    d.damping_ratio = m.damping_ratio;
    d.unstable = m.growth_rate > 0.0;
  } else {
    notes.push_back("No oscillatory mode found in the response.");
  }
  d.fit_confidence = fit.confidence();
  const LogDecrement ld = log_decrement(channels[1], dt);
  if (ld.valid) {
    d.log_decrement_growth_rate_per_tbar = ld.growth_rate;
    d.log_decrement_frequency_ratio = ld.frequency / (2.0 * 3.14159265358979323846);
  }
  const std::optional<LimitCycle> cycles = pitch_limit_cycle(h, first);
  if (cycles) {
    d.cycle_tbar = cycles->cycle_time;
    d.cycle_alpha_amplitude_deg = cycles->cycle_amplitude;
  }
  // Enough cycles to tell: a limit cycle or none.
  const LimitCycle* lco = cycles && cycles->cycles >= limit_cycle_min_cycles ? &*cycles : nullptr;
  if (lco) d.limit_cycle = lco->detected;
  if (lco && lco->detected) {
    const double f = lco->frequency / (2.0 * pi);  // per tbar: omega / omega_alpha
    d.limit_cycle_alpha_amplitude_deg = lco->amplitude;
    d.limit_cycle_frequency_ratio = f;
    d.limit_cycle_onset_growth_rate_per_tbar = lco->onset_rate * f;
    d.unstable = true;
    notes.push_back("The pitch settled into a limit cycle of " + fixed_text(lco->amplitude, 3) +
                    " deg amplitude (half the peak to peak) at frequency ratio " + fixed_text(f, 3) +
                    " from tbar " + fixed_text(lco->settled_from, 3) + ", after growing from " +
                    fixed_text(lco->first_amplitude, 3) +
                    " deg: a nonlinear (transonic) limit-cycle oscillation, which no linear mode gives. The "
                    "equilibrium is unstable (unstable: yes); the damped-sinusoid fit describes the limit "
                    "cycle, not the small-motion mode, so its growth rate is near zero (docs/engine.md, "
                    "Limit cycles).");
  }
  // Growing ever more slowly (on its way to a limit cycle, or beyond the record): the fit describes
  // the end, not the small motion.
  if (lco && !lco->detected && lco->onset_rate > limit_cycle_onset_rate &&
      lco->settled_rate < lco->onset_rate / 3.0)
    notes.push_back(
        "The pitch amplitude grows ever more slowly: by " + fixed_text(100.0 * lco->onset_rate, 1) +
        " % a cycle over the first quarter of its cycles, " +
        (lco->settled_rate >= 0.0
             ? "by " + fixed_text(100.0 * lco->settled_rate, 1) + " % a cycle"
             : "then shrinking by " + fixed_text(-100.0 * lco->settled_rate, 1) + " % a cycle") +
        " over the last half (amplitude-dependent, nonlinear aerodynamics, perhaps on the way to a "
        "limit cycle). The damped-sinusoid fit describes the end of the record, not the small "
        "motion's growth.");
  if (fit.confidence() < 0.9 && !(lco && lco->detected))
    notes.push_back(
        "The damped-sinusoid fit explains less than 90 % of the response: treat the damping "
        "estimate with care (nonlinear or not yet settled response).");
  return d;
}

std::optional<LeastStableEigenvalue> theodorsen_least_stable_eigenvalue(const simulation::Case& c) {
  const linear_aero::JonesSectionSystem sys(simulation::section_parameters(c), c.speed.ubar,
                                            simulation::response_flap_mode(c));
  Eigen::EigenSolver<Eigen::MatrixXd> eig(sys.A(), false);
  if (eig.info() != Eigen::Success) return std::nullopt;
  double best_sigma = -1e300, best_omega = 0.0;
  for (Eigen::Index i = 0; i < eig.eigenvalues().size(); ++i) {
    const std::complex<double> s = eig.eigenvalues()(i);
    if (s.imag() > 1e-9 && s.real() > best_sigma) best_sigma = s.real(), best_omega = s.imag();
  }
  if (best_sigma > -1e300)
    return LeastStableEigenvalue{2.0 * 3.14159265358979323846 * best_sigma, best_omega};
  return std::nullopt;
}

}  // namespace flutterlab::analysis
