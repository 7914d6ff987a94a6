#include "engine/runs/flutter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/number_text.hpp"
#include "engine/analysis/flutter_boundary.hpp"
#include "engine/analysis/response_damping.hpp"
#include "engine/analysis/rom_flutter.hpp"
#include "engine/analysis/static_divergence.hpp"
#include "engine/case/case_section.hpp"
#include "engine/runs/parallel_points.hpp"
#include "engine/runs/response.hpp"
#include "engine/simulation/aero_rom_run.hpp"
#include "engine/simulation/coupled_run.hpp"
#include "engine/simulation/euler_setup.hpp"
#include "engine/simulation/table_views.hpp"

namespace flutterlab::runs {
namespace {

/// The point found at ubar with this frequency: flutter_reduced_frequency = frequency ratio / Ubar,
/// flutter_speed_index = Ubar / sqrt(mu).
FlutterPoint flutter_point(const simulation::Case& c, bool found, double ubar, double frequency_ratio) {
  FlutterPoint p;
  p.found = found;
  if (!found) return p;
  p.ubar = ubar;
  p.frequency_ratio = frequency_ratio;
  p.reduced_frequency = frequency_ratio / ubar;
  p.speed_index = ubar / std::sqrt(c.structure.mu);
  return p;
}

/// Kind flutter with aero_model euler_rom: the model (stored or identified), then
/// analysis::compute_rom_flutter.
FlutterResult run_flutter_rom(const simulation::Case& c, const RunControl& control) {
  const simulation::ObtainedRom rom =
      simulation::obtain_rom(c, control.part(0.0, 0.98, "reduced-order model"));
  control.check_cancelled();
  const analysis::RomFlutter f = analysis::compute_rom_flutter(c, *rom.model);
  FlutterResult r;
  r.point = flutter_point(c, f.found, f.ubar, f.frequency_ratio);
  if (f.found) {
    r.margin = c.speed.ubar / f.ubar - 1.0;
    if (!f.critical_is_structural)
      r.notes.push_back(
          "the eigenvalue that crosses at flutter_ubar is not one of the followed structural modes: "
          "a mode of the aerodynamic model itself goes unstable with the coupling");
  } else {
    r.notes.push_back("No flutter crossing of the coupled eigenvalues for Ubar 0.05 to " +
                      std::to_string(f.largest_ubar_scanned) + ".");
  }
  if (f.divergence_ubar > 0.0) r.rom_divergence_ubar = f.divergence_ubar;
  r.tables.push_back(f.vg_table);
  r.rom = simulation::record_rom_use(c, rom, 0.0, 0.0, r.notes);
  control.report({1.0, "flutter", std::numeric_limits<double>::quiet_NaN(), -1});
  return r;
}

/// The static divergence figures, and a note where the section diverges below its flutter speed or
/// the case's speed.
void add_static_divergence(const simulation::Case& c, const analysis::StaticDivergence& d, FlutterResult& r) {
  r.divergence = DivergenceFigures{d.found(), d.found() ? d.ubar : std::numeric_limits<double>::quiet_NaN(),
                                   d.cl_alpha, d.cm_alpha_ea};
  if (!d.converged)
    r.notes.push_back(
        "the steady solutions behind divergence_ubar_flap_held fell short of "
        "numerics.residual_drop_orders: the moment slope may be off");
  if (!d.found()) return;
  if (r.point.found && d.ubar < r.point.ubar)
    r.notes.push_back("the section diverges statically (flap held) at Ubar " + std::to_string(d.ubar) +
                      ", below its flutter speed");
  else if (c.speed.ubar >= d.ubar)
    r.notes.push_back("speed.ubar " + std::to_string(c.speed.ubar) +
                      " is at or above the static divergence speed " + std::to_string(d.ubar) +
                      " (flap held): a static pitch deflection grows there besides the flutter");
}

// Euler: bracketed by coupled responses at trial speeds (root finding on their growth rate), from
// 0.6 and 1.0 times the case's Ubar, in rounds of two trials that run side by side when the run has
// two threads for tasks (parallel_points.hpp; the same trials and result either way).
FlutterResult run_flutter_by_responses(const simulation::Case& case_in, const RunControl& control) {
  // A trial from rest has no motion to fit: such a case's trials start from the paper's disturbance.
  simulation::Case c = case_in;
  const bool from_rest = simulation::at_rest(c.initial);
  if (from_rest) c.initial.alpha_deg = flutter_trial_alpha_deg;
  analysis::BracketOptions o;
  o.ubar_low = 0.6 * c.speed.ubar;
  o.ubar_high = c.speed.ubar;
  o.relative_tolerance = 2e-3;
  o.max_evaluations = flutter_trials_at_most;
  // The trials differ only in Ubar: one steady start, solved before the first round so that the
  // trials of a round only read it.
  simulation::SteadyStartCache start;
  {
    simulation::Case first = c;
    first.speed.ubar = o.ubar_low;
    (void)simulation::make_aerodynamic_model(first, simulation::response_flap_mode(first),
                                             control.part(0.0, 0.01, "steady start"), &start);
  }
  ParallelRows* tasks = simulation::case_tasks(c, control);
  // Progress: trial n of at most max_evaluations (a search that closes early jumps to the end),
  // then the static divergence's two steady solutions in the last few per cent.
  int trials_run = 0;
  const double share = 0.94 / o.max_evaluations;
  const analysis::BracketResult b = analysis::search_flutter_speed(
      [&](const std::vector<double>& ubars) {
        const int n = static_cast<int>(ubars.size());
        std::vector<analysis::ResponseEstimate> e(ubars.size());
        const RunControl round =
            control.part(0.01 + trials_run * share, 0.01 + (trials_run + n) * share, "", false);
        auto stage = [&](int i) {
          return "flutter trial " + std::to_string(trials_run + i + 1) + " of at most " +
                 std::to_string(o.max_evaluations) + " (Ubar " +
                 general_text(ubars[static_cast<std::size_t>(i)], 6) + ")";
        };
        auto trial = [&](int i, const RunControl& part) {
          simulation::SteadyStartCache own = start;  // a copy: no trial writes what another reads
          e[static_cast<std::size_t>(i)] =
              response_estimate(c, ubars[static_cast<std::size_t>(i)], part, &own);
        };
        if (task_threads(tasks, n) > 1)
          for_points(tasks, n, round, stage, trial);
        else
          for (int i = 0; i < n; ++i)
            trial(i, round.part(static_cast<double>(i) / n, static_cast<double>(i + 1) / n, stage(i)));
        trials_run += n;
        return e;
      },
      o);
  FlutterResult r;
  if (from_rest)
    r.notes.push_back("initial is at rest: the trial responses started from " +
                      general_text(flutter_trial_alpha_deg, 3) +
                      " deg of pitch (initial.alpha_deg), the paper's disturbance; set initial for another.");
  r.point = flutter_point(c, b.found, b.ubar, b.frequency_ratio);
  simulation::ResultTable t;
  t.name = "trials";
  t.columns = {"ubar",  "growth_rate_per_tbar",           "frequency_ratio", "steps_per_tbar",
               "round", "limit_cycle_alpha_amplitude_deg"};
  for (const analysis::BracketTrial& x : b.trials)
    t.rows.push_back({x.ubar, x.growth_rate_per_tbar, x.frequency_ratio, x.steps_per_tbar,
                      static_cast<double>(x.round), x.limit_cycle_alpha_amplitude_deg});
  using simulation::axis;
  t.views = {simulation::plot_view("Growth rate of the trial responses against Ubar",
                                   axis("ubar", "Ubar = U / (b ω_α)"),
                                   {axis("growth_rate_per_tbar", "growth rate", "1/tbar")}, "points"),
             simulation::plot_view("Frequency of the trial responses against Ubar",
                                   axis("ubar", "Ubar = U / (b ω_α)"), {axis("frequency_ratio", "ω / ω_α")},
                                   "points")};
  t.views[0].marks = {simulation::point_mark("flutter", "flutter_ubar", 0.0),
                      simulation::x_line_mark("static divergence (flap held)", "divergence_ubar_flap_held")};
  t.views[1].marks = {simulation::point_mark("flutter", "flutter_ubar", "flutter_frequency_ratio")};
  // The trials that grew into a limit cycle, its amplitude against Ubar (the transonic branch above
  // the flutter point); only where some did.
  if (std::any_of(b.trials.begin(), b.trials.end(),
                  [](const analysis::BracketTrial& x) { return x.limit_cycle(); })) {
    t.views.push_back(simulation::plot_view(
        "Limit-cycle amplitude of the trials against Ubar", axis("ubar", "Ubar = U / (b ω_α)"),
        {axis("limit_cycle_alpha_amplitude_deg", "pitch amplitude", "deg")}, "points"));
    t.views.back().marks = {simulation::x_line_mark("flutter", "flutter_ubar")};
  }
  r.tables.push_back(t);
  std::string cycling;
  for (const analysis::BracketTrial& x : b.trials)
    if (x.limit_cycle()) cycling += (cycling.empty() ? "" : ", ") + general_text(x.ubar, 6);
  if (!cycling.empty())
    r.notes.push_back("the trials at Ubar " + cycling +
                      " grew into a limit cycle: their growth rate is the onset's, over the first quarter of "
                      "their cycles, not the fit of the settled cycle (docs/engine.md, Limit cycles)");
  int refined = 0;
  for (const analysis::BracketTrial& x : b.trials)
    refined += x.steps_per_tbar > c.numerics.steps_per_tbar + 0.5;
  if (refined > 0)
    r.notes.push_back(std::to_string(refined) + " of the " + std::to_string(b.trials.size()) +
                      " trials ran at more steps per tbar than numerics.steps_per_tbar " +
                      std::to_string(c.numerics.steps_per_tbar) +
                      " (table trials, column steps_per_tbar): at it their responses had fewer than "
                      "numerics.min_steps_per_cycle steps per cycle.");
  add_static_divergence(c, analysis::euler_static_divergence(c, control.part(0.95, 1.0, "static divergence")),
                        r);
  control.report({1.0, "flutter", std::numeric_limits<double>::quiet_NaN(), -1});
  return r;
}
}  // namespace

analysis::ResponseEstimate response_estimate(const simulation::Case& c, double ubar,
                                             const RunControl& control, simulation::SteadyStartCache* start) {
  simulation::Case trial = c;
  trial.kind = simulation::CaseKind::response;
  trial.speed.ubar = ubar;
  // An Euler trial far above flutter grows until the flow fails: stop it once it has clearly grown.
  if (trial.timeline.stop_alpha_deg <= 0.0 && trial.flow.aero_model == simulation::AeroModel::euler)
    trial.timeline.stop_alpha_deg = std::max(5.0, 10.0 * std::abs(trial.initial.alpha_deg));
  // The trial's damping only: the kind's other figures (shock excursion, eigenvalue) are not needed here.
  const ResponseResult r = simulate_response(trial, control, start);
  const analysis::ResponseDamping& d = r.damping;
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  analysis::ResponseEstimate e;
  e.growth_rate_per_tbar = d.growth_rate_per_tbar.value_or(nan);
  e.frequency_ratio = d.frequency_ratio.value_or(nan);
  e.confidence = d.fit_confidence.value_or(nan);
  e.steps_per_tbar = r.steps_per_tbar;
  // A trial that grew into a limit cycle: the fit describes the settled cycle (growth near zero);
  // the small motion grew at the onset's rate.
  if (d.limit_cycle.value_or(false) && d.limit_cycle_onset_growth_rate_per_tbar) {
    e.growth_rate_per_tbar = *d.limit_cycle_onset_growth_rate_per_tbar;
    e.limit_cycle_alpha_amplitude_deg = *d.limit_cycle_alpha_amplitude_deg;
  }
  return e;
}

// Kind flutter: one flutter point at the case's Mach. Theodorsen: exact (k-method with the exact
// C(k), refined to round-off), with the p-k V-g / V-f table and the k-method branches as tables.
// Euler: bracketed by coupled responses at trial speeds (speed.ubar and 0.6 of it to start).
FlutterResult run_flutter(const simulation::Case& c, const RunControl& control) {
  if (c.flow.aero_model == simulation::AeroModel::euler) return run_flutter_by_responses(c, control);
  if (c.flow.aero_model == simulation::AeroModel::euler_rom) return run_flutter_rom(c, control);
  control.check_cancelled();
  const analysis::TheodorsenFlutter f = analysis::compute_theodorsen_flutter(
      simulation::section_parameters(c), true, c.structure.flap == simulation::FlapCondition::locked ? 2 : 3);
  FlutterResult r;
  r.point.found = f.exact.found;
  if (f.exact.found) {
    r.point.ubar = f.exact.ubar;
    r.point.frequency_ratio = f.exact.frequency_ratio;
    r.point.reduced_frequency = f.exact.reduced_frequency;
    r.point.speed_index = f.exact.speed_index;
    r.margin = c.speed.ubar / f.exact.ubar - 1.0;
  } else {
    r.notes.push_back("No flutter crossing found for reduced frequencies 0.005-4 (Ubar up to about " +
                      std::to_string(f.largest_ubar_scanned) + ").");
  }
  if (f.jones.found) r.ubar_jones = f.jones.ubar;
  add_static_divergence(c, analysis::theodorsen_static_divergence(c), r);
  r.tables.push_back(f.vg_table);
  r.tables.push_back(f.k_table);
  r.notes.push_back(
      "Theodorsen aerodynamics are incompressible: the flutter point does not depend on "
      "flow.mach (no compressibility correction is applied).");
  r.notes.push_back(
      "flutter_ubar_jones: the same point with R. T. Jones' approximation of C(k), which is what "
      "kind response with aero_model theodorsen integrates in time.");
  control.report({1.0, "flutter", std::numeric_limits<double>::quiet_NaN(), -1});
  return r;
}

}  // namespace flutterlab::runs
