#include "engine/runs/response.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/number_text.hpp"
#include "engine/analysis/closed_loop_summary.hpp"
#include "engine/analysis/response_damping.hpp"
#include "engine/analysis/time_resolution.hpp"
#include "engine/case/case_fields.hpp"
#include "engine/simulation/coupled_run.hpp"
#include "engine/simulation/table_views.hpp"

namespace flutterlab::runs {
using simulation::AeroModel;
using simulation::axis;
using simulation::Case;
using simulation::CoupledRun;
using simulation::CoupledRunOptions;
using simulation::initial_state;
using simulation::make_aerodynamic_model;
using simulation::plot_view;
using simulation::response_flap_mode;
using simulation::ResultTable;
using simulation::SteadyStartCache;
using simulation::stop_alpha_rad;
using simulation::StoppingRun;
using simulation::surface_interval_tbar;
using simulation::TableView;
using simulation::TimeHistory;
using simulation::y_line_mark;

namespace {
bool checks_time_resolution(const Case& c) {
  return c.flow.aero_model == AeroModel::euler && c.numerics.scheme == simulation::TimeScheme::dual_time &&
         c.numerics.min_steps_per_cycle > 0;
}

// The response's frequency from its history so far (nothing where the fit has no oscillatory mode or
// explains less than 90 % of it).
std::optional<double> fitted_frequency_ratio(const TimeHistory& h) {
  if (h.size() < 16) return std::nullopt;
  std::vector<std::string> ignored;
  const analysis::ResponseDamping d = analysis::response_damping(h, ignored);
  if (!d.frequency_ratio || !std::isfinite(*d.frequency_ratio) || d.fit_confidence.value_or(0.0) < 0.9)
    return std::nullopt;
  return d.frequency_ratio;
}
}  // namespace

// Kind response: the free response from the case's initial disturbance (initial.*) over
// timeline.tbar_end, flap free (spring-restrained) or locked (structure.flap), then the damping and
// frequency of the history (analysis::response_damping), the shock excursion of the run (Euler) and
// the exact eigenvalue (Theodorsen). An Euler dual-time response whose first
// resolution_check_tbar show fewer than numerics.min_steps_per_cycle steps per cycle starts again at
// enough steps per tbar (analysis::steps_per_tbar_to_resolve), at most twice.
ResponseResult simulate_response(const Case& c, const RunControl& control, SteadyStartCache* start) {
  CoupledRunOptions o;
  o.tbar_end = c.timeline.tbar_end;
  o.sensor_x_over_c = c.sensor.x_over_c;
  o.stop_alpha_rad = stop_alpha_rad(c, StoppingRun::response);
  o.surface_every_tbar = surface_interval_tbar(c);
  o.field_snapshots_tbar = c.output.field_snapshots_tbar;
  Case run_case = c;
  std::vector<std::string> refinement_notes;
  SteadyStartCache own_start;  // a run started again takes the steady flow of the first
  SteadyStartCache* steady = start != nullptr ? start : &own_start;
  auto start_run = [&](const RunControl& part) {
    auto run = std::make_unique<CoupledRun>(
        make_aerodynamic_model(run_case, response_flap_mode(run_case), part, steady), o);
    run->initialize(initial_state(run_case));
    return run;
  };
  std::unique_ptr<CoupledRun> run = start_run(control);
  if (!checks_time_resolution(c)) {
    run->advance_to_end(control);
  } else {
    // The first resolution_check_tbar, a fit of them and, where they are not resolved, the run again.
    const double check = std::min(resolution_check_tbar, o.tbar_end);
    const double share = check / o.tbar_end;
    const int most_steps = most_refinement * c.numerics.steps_per_tbar;
    RunControl current = control;
    double shown = 0.0;  // the fraction reported so far: a run started again goes on from it
    for (int attempt = 0;; ++attempt) {
      run->advance_to(check, current.part(0.0, share, ""));
      if (attempt == most_resolution_reruns) break;
      const int steps = run_case.numerics.steps_per_tbar;
      const std::optional<double> f = fitted_frequency_ratio(run->history());
      const std::optional<int> needed =
          f ? analysis::steps_per_tbar_to_resolve(*f, steps, c.numerics.min_steps_per_cycle,
                                                  c.numerics.time_order)
            : std::nullopt;
      if (!needed || steps >= most_steps) break;
      const int next = std::min(*needed, most_steps);
      refinement_notes.push_back(
          "numerics.min_steps_per_cycle: at " + std::to_string(steps) +
          " steps per tbar the response's frequency ratio " + fixed_text(*f, 3) + " left " +
          fixed_text(steps / *f, 1) + " steps per cycle (fewer than " +
          std::to_string(c.numerics.min_steps_per_cycle) + "; BDF" + std::to_string(c.numerics.time_order) +
          " puts the frequency about " +
          fixed_text(100.0 * analysis::bdf_frequency_error(c.numerics.time_order, steps / *f), 1) +
          " % low there): run again from the start at " + std::to_string(next) + " steps per tbar");
      run_case.numerics.steps_per_tbar = next;
      shown += share * (1.0 - shown);
      current = control.part(shown, 1.0, "again at " + std::to_string(next) + " steps per tbar");
      run = start_run(current);
    }
    run->advance_to_end(current.part(share, 1.0, ""));
  }

  ResponseResult r;
  r.notes = std::move(refinement_notes);
  r.history = run->take_history();
  if (!run->shocks().rows.empty()) r.tables.push_back(run->shocks());
  if (!run->surface_history().rows.empty()) r.tables.push_back(run->surface_history());
  r.snapshots = run->take_snapshots();
  r.field = run->model().flow_field();  // Euler: the final flow, for VTK
  const TimeHistory& h = *r.history;
  auto peak = [](const std::vector<double>& v) {
    double m = 0.0;
    for (double x : v) m = std::max(m, std::abs(x));
    return m;
  };
  r.peak_xi = peak(h.xi);
  r.peak_alpha_deg = peak(h.alpha_deg);
  r.peak_beta_deg = peak(h.beta_deg);
  r.final_alpha_deg = h.alpha_deg.back();
  r.time_steps = static_cast<double>(run->n_steps());
  r.dtau = run->dtau();
  r.steps_per_tbar = 2.0 * pi / r.dtau;
  r.stop = run->record_amplitude_stop(r.notes);
  run->model().record_convergence(r.model, r.notes);
  if (c.flow.aero_model == AeroModel::theodorsen)
    r.notes.push_back(
        "Theodorsen aerodynamics (R. T. Jones' two-lag finite-state form) are incompressible: the response "
        "does not depend on flow.mach or the airfoil's thickness.");
  if (at_rest(c.initial))
    r.notes.push_back(
        "The section starts at rest (every initial field 0) and nothing disturbs it: there is no motion "
        "to fit (an Euler flow's round-off aside), so no damping estimate. Set initial.alpha_deg (for "
        "example 1) for a response that measures the damping.");
  else
    r.damping = analysis::response_damping(h, r.notes);
  if (r.damping.cycle_tbar.size() >= 2) {
    ResultTable cycles{"pitch_cycles", {"tbar", "alpha_amplitude_deg"}, {}, {}};
    for (std::size_t k = 0; k < r.damping.cycle_tbar.size(); ++k)
      cycles.rows.push_back({r.damping.cycle_tbar[k], r.damping.cycle_alpha_amplitude_deg[k]});
    TableView v = plot_view(
        "Pitch amplitude per cycle (half the peak to peak): a straight line for a linear mode, "
        "flat for a limit cycle",
        axis("tbar", "τ̄ = ω_α t / 2π"), {axis("alpha_amplitude_deg", "pitch amplitude", "deg")});
    v.y[0].log = true;
    if (r.damping.limit_cycle.value_or(false))
      v.marks = {y_line_mark("limit cycle", "limit_cycle_alpha_amplitude_deg")};
    cycles.views = {v};
    r.tables.push_back(std::move(cycles));
  }
  if (checks_time_resolution(c) && r.damping.frequency_ratio && std::isfinite(*r.damping.frequency_ratio) &&
      *r.damping.frequency_ratio > 0.0) {
    const double per_cycle = r.steps_per_tbar / *r.damping.frequency_ratio;
    if (per_cycle < c.numerics.min_steps_per_cycle)
      r.notes.push_back(
          "The response's frequency ratio " + fixed_text(*r.damping.frequency_ratio, 3) + " leaves " +
          fixed_text(per_cycle, 1) + " time steps per cycle at " + fixed_text(r.steps_per_tbar, 0) +
          " steps per tbar, fewer than "
          "numerics.min_steps_per_cycle " +
          std::to_string(c.numerics.min_steps_per_cycle) + " (BDF" + std::to_string(c.numerics.time_order) +
          "'s frequency about " +
          fixed_text(100.0 * analysis::bdf_frequency_error(c.numerics.time_order, per_cycle), 1) +
          " % low): raise numerics.steps_per_tbar.");
  }
  return r;
}

ResponseResult run_response(const Case& c, const RunControl& control, SteadyStartCache* start) {
  ResponseResult r = simulate_response(c, control, start);
  r.shocks = analysis::shock_excursion(c, r.tables, 0.0);
  if (c.flow.aero_model == AeroModel::theodorsen) r.exact = analysis::theodorsen_least_stable_eigenvalue(c);
  return r;
}

}  // namespace flutterlab::runs
