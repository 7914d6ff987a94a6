#include "engine/runs/run_case.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "engine/core/errors.hpp"
#include "engine/runs/closed_loop.hpp"
#include "engine/runs/flutter.hpp"
#include "engine/runs/flutter_sweep.hpp"
#include "engine/runs/forced.hpp"
#include "engine/runs/response.hpp"
#include "engine/runs/result_fields.hpp"
#include "engine/runs/steady.hpp"
#include "engine/runs/suppression_map.hpp"
#include "engine/simulation/aero_rom_run.hpp"

namespace flutterlab::runs {
namespace {

// Summaries that are NaN by design where the quantity does not exist for the run ("not available",
// null in JSON), and why. Any other NaN summary is a computation that failed on finite data: the
// result says so in a note.
struct NotAvailable {
  std::string_view name, why;
};
constexpr NotAvailable not_available_by_design[] = {
    {"tbar_half", "not suppressed"},
    {"tbar_half_end", "not suppressed"},
    {"average_power_coefficient", "not suppressed"},
    {"average_power_nondimensional", "not suppressed"},
    {"divergence_ubar_flap_held", "no static divergence"},
    {"frequency_ratio", "a response too short for a fit"},
    {"periodicity", "two cycles of the motion or fewer"},
    {"shock_x_over_c_upper", "no shock"},
    {"shock_x_over_c_lower", "no shock"},
    {"shock_upper_min_x_over_c", "no shock"},
    {"shock_upper_max_x_over_c", "no shock"},
    {"shock_lower_min_x_over_c", "no shock"},
    {"shock_lower_max_x_over_c", "no shock"},
};

}  // namespace

void check_result_numbers(simulation::RunResult& r) {
  if (r.history)
    for (const auto& [name, column] : r.history->columns()) {
      std::size_t n_bad = 0, first_bad = 0;
      for (std::size_t i = 0; i < column->size(); ++i)
        if (!std::isfinite((*column)[i]) && n_bad++ == 0) first_bad = i;
      if (n_bad == 0 || (n_bad == column->size() && std::isnan((*column)[first_bad]))) continue;
      throw DivergenceError(std::string("the history's ") + name + " is not finite from tbar " +
                            std::to_string(r.history->tbar[first_bad]) + " (" +
                            std::to_string((*column)[first_bad]) + ")");
    }
  std::vector<std::string> failed;
  for (const auto& entry : r.summary) {
    const std::string& name = entry.first;  // a plain reference: lambdas may capture it (clang 14)
    const double* x = std::get_if<double>(&entry.second);
    if (x == nullptr || std::isfinite(*x)) continue;
    if (std::isinf(*x))
      throw DivergenceError("the summary " + name + " is infinite (" + std::to_string(*x) + ")");
    const bool by_design = std::any_of(std::begin(not_available_by_design), std::end(not_available_by_design),
                                       [&](const NotAvailable& n) { return n.name == name; });
    if (!by_design) failed.push_back(name);
  }
  if (!failed.empty()) {
    std::string list;
    for (const std::string& f : failed) list += (list.empty() ? "" : ", ") + f;
    r.notes.push_back("not computed (NaN, null in JSON): " + list +
                      "; the analysis failed on this run's histories");
  }
}

void thin_history(simulation::RunResult& r, int stride) {
  if (!r.history) return;
  simulation::TimeHistory& h = *r.history;
  stride = std::max(1, stride / std::max(1, h.step_stride));  // in rows
  if (stride <= 1 || h.size() < 3) return;
  const std::size_t n = h.size();
  auto kept = [&](std::size_t i) { return i % static_cast<std::size_t>(stride) == 0 || i + 1 == n; };
  // The shocks at the instants kept and at those of the surface pressure (its view marks them).
  std::vector<double> kept_tbar;
  for (std::size_t i = 0; i < n; ++i)
    if (kept(i)) kept_tbar.push_back(h.tbar[i]);
  if (const simulation::ResultTable* surface = r.table("surface_history"))
    for (const std::vector<double>& row : surface->rows) kept_tbar.push_back(row.front());
  std::sort(kept_tbar.begin(), kept_tbar.end());
  for (const auto& [name, column] : h.columns()) {
    std::size_t w = 0;
    for (std::size_t i = 0; i < column->size(); ++i)
      if (kept(i)) (*column)[w++] = (*column)[i];
    column->resize(w);
  }
  h.step_stride *= stride;
  for (simulation::ResultTable& t : r.tables) {
    if (t.name != "shocks") continue;
    std::erase_if(t.rows, [&](const std::vector<double>& row) {
      return !std::binary_search(kept_tbar.begin(), kept_tbar.end(), row.front());
    });
  }
}

simulation::RunResult run_case(const simulation::ValidatedCase& validated, const RunControl& control) {
  using simulation::CaseKind;
  const simulation::Case& c = validated.value();
  simulation::RunResult r;
  switch (c.kind) {
    case CaseKind::steady:
      r = to_run_result(run_steady(c, control));
      break;
    case CaseKind::forced:
      r = to_run_result(run_forced(c, control));
      break;
    case CaseKind::response:
      r = to_run_result(run_response(c, control));
      break;
    case CaseKind::closed_loop:
      r = to_run_result(run_closed_loop(c, control));
      break;
    case CaseKind::flutter:
      r = to_run_result(run_flutter(c, control));
      break;
    case CaseKind::flutter_sweep:
      r = to_run_result(run_flutter_sweep(c, control));
      break;
    case CaseKind::suppression_map:
      r = to_run_result(run_suppression_map(c, control));
      break;
    case CaseKind::aero_rom:
      r = to_run_result(simulation::run_aero_rom(c, control));
      break;
  }
  r.kind = c.kind;
  thin_history(r, c.output.history_stride);
  check_result_numbers(r);
  return r;
}

}  // namespace flutterlab::runs
