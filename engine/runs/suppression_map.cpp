#include "engine/runs/suppression_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "common/number_text.hpp"
#include "engine/case/case_fields.hpp"
#include "engine/core/types.hpp"
#include "engine/runs/closed_loop.hpp"
#include "engine/runs/parallel_points.hpp"
#include "engine/simulation/aero_rom_run.hpp"
#include "engine/simulation/euler_setup.hpp"
#include "engine/simulation/table_views.hpp"

namespace flutterlab::runs {
namespace {

// A closed loop's figures that a map reads (as numbers: NaN without the summary of its history).
double suppressed(const ClosedLoopResult& r) {
  return r.summary ? (r.summary->suppressed ? 1.0 : 0.0) : std::numeric_limits<double>::quiet_NaN();
}
double tbar_half(const ClosedLoopResult& r) {
  return r.summary ? r.summary->tbar_half : std::numeric_limits<double>::quiet_NaN();
}
double peak_alpha_deg(const ClosedLoopResult& r) {
  return r.summary ? r.summary->peak_alpha_deg : std::numeric_limits<double>::quiet_NaN();
}
double peak_beta_deg(const ClosedLoopResult& r) {
  return r.summary ? r.summary->peak_beta_deg : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

namespace {
std::vector<double> map_rates(const simulation::Case& c) {
  return c.map.rate_deg_per_tbar.empty() ? std::vector<double>{c.actuator.rate_deg_per_tbar}
                                         : c.map.rate_deg_per_tbar;
}
}  // namespace

std::vector<simulation::Case> expand_map(const simulation::Case& c) {
  // Every point keeps the base case's response window after the perturbation: the perturbation
  // comes after a number of samples, so a longer Te moves it later (at 0.8 pi: tbar 28.8).
  const auto perturbation_tbar = [](const simulation::Case& x) {
    return (x.controller.learning_samples + x.timeline.perturbation_after_samples) *
           x.controller.sample_period_tau / (2.0 * pi);
  };
  const double window = std::max(5.0, c.timeline.tbar_end - perturbation_tbar(c));
  const int n_seeds = std::max(1, c.map.seeds);
  std::vector<simulation::Case> runs;
  for (double rate : map_rates(c))
    for (double te : c.map.sample_period_tau)
      for (double beta_max : c.map.beta_max_deg) {
        simulation::Case point = c;
        point.kind = simulation::CaseKind::closed_loop;
        point.flow.aero_model = c.map.aero_model;
        point.actuator.beta_max_deg = beta_max;
        point.actuator.rate_deg_per_tbar = rate;
        point.controller.sample_period_tau = te;
        point.timeline.tbar_end = std::max(c.timeline.tbar_end, perturbation_tbar(point) + window);
        for (int s = 0; s < n_seeds; ++s) {
          point.controller.seed = c.controller.seed + s;
          runs.push_back(point);
        }
      }
  return runs;
}

SuppressionMapResult gather_map(const simulation::Case& c, const std::vector<ClosedLoopResult>& runs) {
  const std::vector<double> rates = map_rates(c);
  simulation::ResultTable map{
      "map",
      {"beta_max_deg", "sample_period_tau", "rate", "suppressed", "tbar_to_suppress", "suppressed_fraction",
       "peak_alpha_deg", "peak_beta_deg", "fraction_rate_limited", "flap_travel_per_sample_deg"},
      {},
      {}};
  const int n_seeds = std::max(1, c.map.seeds);
  const std::size_t n_points = c.map.beta_max_deg.size() * c.map.sample_period_tau.size() * rates.size();
  std::size_t k = 0, n_suppressed = 0;
  for (double rate : rates)
    for (double te : c.map.sample_period_tau)
      for (double beta_max : c.map.beta_max_deg) {
        int ok_runs = 0;
        std::vector<double> times;
        double peak_alpha = 0.0, peak_beta = 0.0, rate_limited = 0.0, travel = 0.0;
        for (int s = 0; s < n_seeds; ++s) {
          const ClosedLoopResult& r = runs.at(k++);
          if (suppressed(r) == 1.0) {
            ++ok_runs;
            times.push_back(tbar_half(r));
          }
          peak_alpha = std::max(peak_alpha, peak_alpha_deg(r));
          peak_beta = std::max(peak_beta, peak_beta_deg(r));
          rate_limited += r.fraction_rate_limited / n_seeds;
          travel = r.flap_travel_per_sample_deg;
        }
        const bool ok = 2 * ok_runs >= n_seeds;
        n_suppressed += ok ? 1 : 0;
        double median_time = std::numeric_limits<double>::quiet_NaN();
        if (ok && !times.empty()) {
          std::sort(times.begin(), times.end());
          median_time = times.size() % 2 ? times[times.size() / 2]
                                         : 0.5 * (times[times.size() / 2 - 1] + times[times.size() / 2]);
        }
        map.rows.push_back({beta_max, te, rate, ok ? 1.0 : 0.0, median_time,
                            static_cast<double>(ok_runs) / n_seeds, peak_alpha, peak_beta, rate_limited,
                            travel});
      }
  {
    using simulation::axis;
    simulation::TableView v;
    v.title = "Suppression map";
    v.style = "map";
    v.x = axis("beta_max_deg", "flap limit β_max", "deg");
    v.y = {axis("sample_period_tau", "sample period Te", "tau")};
    v.values = {axis("suppressed", "suppressed (1 yes, 0 no)"),
                axis("suppressed_fraction", "fraction of seeds suppressed"),
                axis("tbar_to_suppress", "time to suppress", "tbar"),
                axis("peak_alpha_deg", "peak pitch", "deg"),
                axis("peak_beta_deg", "peak flap", "deg"),
                axis("fraction_rate_limited", "fraction of samples rate limited"),
                axis("flap_travel_per_sample_deg", "flap travel per sample", "deg"),
                axis("rate", "actuator rate limit", "deg/tbar")};
    map.views = {v};
  }
  SuppressionMapResult result;
  result.tables.push_back(std::move(map));
  result.points = static_cast<double>(n_points);
  result.points_suppressed = static_cast<double>(n_suppressed);
  result.aero_model = c.map.aero_model;
  return result;
}

namespace {
// map.verify_points with euler_rom: the best grid point (suppressed, shortest time) and the worst
// (not suppressed, or the slowest), each with its first seed, again with full Euler.
void verify_with_full_euler(const simulation::Case& c, const std::vector<simulation::Case>& runs,
                            const std::vector<ClosedLoopResult>& results, SuppressionMapResult& map_result,
                            const RunControl& control) {
  const int n_seeds = std::max(1, c.map.seeds);
  const std::size_t n_points = runs.size() / static_cast<std::size_t>(n_seeds);
  const simulation::ResultTable* map = nullptr;
  for (const simulation::ResultTable& t : map_result.tables)
    if (t.name == "map" && map == nullptr) map = &t;
  if (map == nullptr || n_points == 0) return;
  // Score: suppressed fraction first, then the time to suppress (shorter is better).
  auto score = [&](std::size_t p) {
    const std::vector<double>& row = map->rows[p];
    const double t = std::isnan(row[4]) ? 1e6 : row[4];
    return row[5] * 1e7 - t;
  };
  std::vector<std::size_t> picks;
  std::size_t best = 0, worst = 0;
  for (std::size_t p = 1; p < n_points; ++p) {
    if (score(p) > score(best)) best = p;
    if (score(p) < score(worst)) worst = p;
  }
  picks.push_back(best);
  if (c.map.verify_points > 1 && worst != best) picks.push_back(worst);
  simulation::ResultTable t{
      "map_verification",
      {"beta_max_deg", "sample_period_tau", "rate", "seed", "rom_suppressed", "euler_suppressed",
       "rom_tbar_half", "euler_tbar_half", "rom_peak_alpha_deg", "euler_peak_alpha_deg"},
      {},
      {}};
  int agree = 0;
  simulation::SteadyStartCache start;
  for (std::size_t i = 0; i < picks.size(); ++i) {
    const std::size_t k = picks[i] * static_cast<std::size_t>(n_seeds);
    simulation::Case run = runs[k];
    run.flow.aero_model = simulation::AeroModel::euler;
    const RunControl part =
        control.part(static_cast<double>(i) / picks.size(), static_cast<double>(i + 1) / picks.size(),
                     "full-Euler check of point " + std::to_string(picks[i] + 1));
    const ClosedLoopResult e = run_closed_loop(run, part, {&start, false});
    const ClosedLoopResult& r = results[k];
    const double rs = suppressed(r), es = suppressed(e);
    agree += rs == es ? 1 : 0;
    t.rows.push_back({run.actuator.beta_max_deg, run.controller.sample_period_tau,
                      run.actuator.rate_deg_per_tbar, static_cast<double>(run.controller.seed), rs, es,
                      tbar_half(r), tbar_half(e), peak_alpha_deg(r), peak_alpha_deg(e)});
  }
  map_result.tables.push_back(std::move(t));
  map_result.verification = MapVerification{static_cast<double>(picks.size()), static_cast<double>(agree)};
  map_result.notes.push_back(
      "map.verify_points: " + std::to_string(agree) + " of " + std::to_string(picks.size()) +
      " points checked with full Euler (first seed; the best point, then the worst) have the "
      "outcome the reduced-order model gave (table map_verification)");
}
}  // namespace

// The runs of expand_map one after another here; a dispatcher (the Slurm executor) may run each as
// its own task and call gather_map on their results (without map.verify_points' full-Euler checks,
// which run here only).
SuppressionMapResult run_suppression_map(const simulation::Case& c, const RunControl& control) {
  const std::vector<simulation::Case> runs = expand_map(c);
  std::vector<ClosedLoopResult> results;
  results.reserve(runs.size());
  simulation::SteadyStartCache start;  // the runs differ in the controller and actuator only
  const bool verify = c.map.aero_model == simulation::AeroModel::euler_rom && c.map.verify_points > 0;
  const RunControl grid = verify ? control.part(0.0, 0.5, "", false) : control;
  // Full Euler with more than one thread for tasks: the first run here (it solves the steady start
  // the others share, read only), the rest side by side (parallel_points.hpp).
  ParallelRows* tasks = simulation::case_tasks(c, control);
  const int n_runs = static_cast<int>(runs.size());
  if (c.map.aero_model == simulation::AeroModel::euler && task_threads(tasks, n_runs - 1) > 1) {
    results.resize(runs.size());
    auto run_one = [&](std::size_t i, const RunControl& part) {
      simulation::SteadyStartCache own = start;  // a copy: no point writes what another reads
      results[i] = run_closed_loop(runs[i], part, {&own, false});
      if (i == 0) start = own;
    };
    auto stage = [&](int i) {
      const simulation::Case& run = runs[static_cast<std::size_t>(i)];
      return "run " + std::to_string(i + 1) + " of " + std::to_string(runs.size()) + " (beta_max " +
             general_text(run.actuator.beta_max_deg, 6) + " deg, seed " +
             std::to_string(run.controller.seed) + ")";
    };
    run_one(0, grid.part(0.0, 1.0 / n_runs, stage(0)));
    const RunControl rest = grid.part(1.0 / n_runs, 1.0, "", false);
    for_points(
        tasks, n_runs - 1, rest, [&](int i) { return stage(i + 1); },
        [&](int i, const RunControl& part) { run_one(static_cast<std::size_t>(i) + 1, part); });
  }
  for (std::size_t i = results.size(); i < runs.size(); ++i) {
    grid.check_cancelled();
    const std::string stage = "run " + std::to_string(i + 1) + " of " + std::to_string(runs.size()) +
                              " (beta_max " + general_text(runs[i].actuator.beta_max_deg, 6) + " deg, seed " +
                              std::to_string(runs[i].controller.seed) + ")";
    const double n = static_cast<double>(runs.size());
    const RunControl part = grid.part(static_cast<double>(i) / n, static_cast<double>(i + 1) / n, stage);
    part.report({0.0, ""});
    results.push_back(run_closed_loop(runs[i], part, {&start, false}));
  }
  SuppressionMapResult result = gather_map(c, results);
  if (start.rom) {  // euler_rom: the one model of the grid's runs, and the largest motion any of them had
    double peak_alpha = 0.0, peak_beta = 0.0;
    for (const ClosedLoopResult& r : results) {
      peak_alpha = std::max(peak_alpha, peak_alpha_deg(r));
      peak_beta = std::max(peak_beta, peak_beta_deg(r));
    }
    result.rom = simulation::record_rom_use(c, *start.rom, peak_alpha, peak_beta, result.notes);
  }
  if (verify) verify_with_full_euler(c, runs, results, result, control.part(0.5, 1.0, ""));
  control.report({1.0, "done"});
  return result;
}

}  // namespace flutterlab::runs
