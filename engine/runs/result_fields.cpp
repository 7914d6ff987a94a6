#include "engine/runs/result_fields.hpp"

#include <cmath>
#include <string>
#include <variant>

#include "engine/case/case_fields.hpp"
#include "engine/core/errors.hpp"

namespace flutterlab::runs {
namespace {

using simulation::RunResult;
using simulation::SummaryValue;

// The fields of each result are listed once, in a function template over a visitor: Writer puts
// each figure into a RunResult's summary under its name (absent optionals left out), Reader takes it
// back. v(name, field) for one figure; v.group(optional, list) for figures that come together or not
// at all; v.when(condition, list) for figures a result has only when its condition holds;
// v.required(name, field) for a figure a result read back must have.

class Writer {
 public:
  explicit Writer(RunResult& r) : r_(r) {}
  void operator()(const char* name, double x) { r_.set(name, x); }
  void operator()(const char* name, bool x) { r_.set(name, x); }
  void operator()(const char* name, const std::string& x) { r_.set(name, x); }
  void operator()(const char* name, simulation::AeroModel x) {
    r_.set(name, std::string(simulation::to_string(x)));
  }
  template <class T>
  void operator()(const char* name, const std::optional<T>& x) {
    if (x) (*this)(name, *x);
  }
  template <class T, class List>
  void group(const std::optional<T>& x, List&& list) {
    if (x) list(*x);
  }
  template <class List>
  void when(bool condition, List&& list) {
    if (condition) list();
  }
  void required(const char* name, double x) { (*this)(name, x); }

 private:
  RunResult& r_;
};

class Reader {
 public:
  explicit Reader(const RunResult& r) : r_(r) {}
  void operator()(const char* name, double& x) {
    if (r_.find(name)) ++found_, x = r_.number(name);
  }
  void operator()(const char* name, bool& x) {
    if (const SummaryValue* v = r_.find(name)) {
      ++found_;
      const bool* b = std::get_if<bool>(v);
      x = b ? *b : r_.number(name) == 1.0;
    }
  }
  void operator()(const char* name, std::string& x) {
    if (const SummaryValue* v = r_.find(name)) {
      ++found_;
      if (const std::string* s = std::get_if<std::string>(v)) x = *s;
    }
  }
  void operator()(const char* name, simulation::AeroModel& x) {
    std::string word;
    (*this)(name, word);
    if (const auto m = simulation::parse_aero_model(word)) x = *m;
  }
  template <class T>
  void operator()(const char* name, std::optional<T>& x) {
    if (r_.find(name) == nullptr) return;
    x.emplace();
    (*this)(name, *x);
  }
  template <class T, class List>
  void group(std::optional<T>& x, List&& list) {
    const int before = found_;
    T value{};
    list(value);
    if (found_ > before) x = std::move(value);
  }
  template <class List>
  void when(bool, List&& list) {
    list();
  }
  void required(const char* name, double& x) {
    (*this)(name, x);
    if (std::isnan(x)) throw InvalidInput("rom", std::string("the aero_rom result has no ") + name);
  }

 private:
  const RunResult& r_;
  int found_ = 0;
};

template <class V, class R>
void inner_fields(V& v, R& inner) {
  v.group(inner, [&](auto& x) {
    v("inner_residual_drop_orders_min", x.drop_orders_min);
    v("inner_residual_drop_orders_mean", x.drop_orders_mean);
    v("inner_iterations_mean", x.iterations_mean);
    v("inner_iterations_max", x.iterations_max);
    v("inner_steps_at_cap", x.steps_at_cap);
  });
}

template <class V, class R>
void rom_use_fields(V& v, R& rom) {
  v.group(rom, [&](auto& x) {
    v("rom_reused", x.reused);
    v("rom_key", x.key);
    v("rom_order", x.order);
    v("rom_validation_error_max", x.validation_error_max);
  });
}

template <class V, class R>
void plant_fields(V& v, R& stop, auto& model) {
  v("stopped_by_amplitude", stop.by_amplitude);
  v("stopped_by_divergence", stop.by_divergence);
  inner_fields(v, model.inner);
  rom_use_fields(v, model.rom);
}

template <class V, class R>
void shock_fields(V& v, R& shocks) {
  v.group(shocks, [&](auto& x) {
    v("shock_upper_min_x_over_c", x.upper_min_x_over_c);
    v("shock_upper_max_x_over_c", x.upper_max_x_over_c);
    v("shock_lower_min_x_over_c", x.lower_min_x_over_c);
    v("shock_lower_max_x_over_c", x.lower_max_x_over_c);
    v("hinge_x_over_c", x.hinge_x_over_c);
    v("shock_crosses_hinge", x.crosses_hinge);
  });
}

template <class V, class R>
void steady_fields(V& v, R& r) {
  v("cl", r.cl);
  v("cd", r.cd);
  v("cm_quarter", r.cm_quarter);
  v("residual_drop_orders", r.residual_drop_orders);
  v("iterations", r.iterations);
  v("converged", r.converged);
  v("shock_x_over_c_upper", r.shock_x_over_c_upper);
  v("shock_x_over_c_lower", r.shock_x_over_c_lower);
  v("mesh_nodes", r.mesh_nodes);
}

template <class V, class R>
void forced_fields(V& v, R& r) {
  v("cl_max", r.cl_max);
  v("cl_min", r.cl_min);
  v("cm_max", r.cm_max);
  v("cm_min", r.cm_min);
  v("cl_harmonic_amplitude", r.cl_harmonic_amplitude);
  v("cl_harmonic_phase_deg", r.cl_harmonic_phase_deg);
  v("cm_harmonic_amplitude", r.cm_harmonic_amplitude);
  v("cm_harmonic_phase_deg", r.cm_harmonic_phase_deg);
  v("cycles_run", r.cycles_run);
  v("periodicity", r.periodicity);
  v("steps_per_cycle", r.steps_per_cycle);
  v("time_step", r.time_step);
  v("start_residual_drop_orders", r.start_residual_drop_orders);
  inner_fields(v, r.inner);
}

template <class V, class R>
void response_fields(V& v, R& r) {
  v("peak_xi", r.peak_xi);
  v("peak_alpha_deg", r.peak_alpha_deg);
  v("peak_beta_deg", r.peak_beta_deg);
  v("final_alpha_deg", r.final_alpha_deg);
  v("time_steps", r.time_steps);
  v("dtau", r.dtau);
  plant_fields(v, r.stop, r.model);
  v("growth_rate_per_tbar", r.damping.growth_rate_per_tbar);
  v("frequency_ratio", r.damping.frequency_ratio);
  v("damping_ratio", r.damping.damping_ratio);
  v("unstable", r.damping.unstable);
  v("damping_fit_confidence", r.damping.fit_confidence);
  v("log_decrement_growth_rate_per_tbar", r.damping.log_decrement_growth_rate_per_tbar);
  v("log_decrement_frequency_ratio", r.damping.log_decrement_frequency_ratio);
  v("limit_cycle", r.damping.limit_cycle);
  v("limit_cycle_alpha_amplitude_deg", r.damping.limit_cycle_alpha_amplitude_deg);
  v("limit_cycle_frequency_ratio", r.damping.limit_cycle_frequency_ratio);
  v("limit_cycle_onset_growth_rate_per_tbar", r.damping.limit_cycle_onset_growth_rate_per_tbar);
  shock_fields(v, r.shocks);
  v.group(r.exact, [&](auto& x) {
    v("exact_growth_rate_per_tbar", x.growth_rate_per_tbar);
    v("exact_frequency_ratio", x.frequency_ratio);
  });
}

template <class V, class R>
void closed_loop_fields(V& v, R& r) {
  v("aero_model", r.aero_model);
  v("learning_end_tbar", r.learning_end_tbar);
  v("perturbation_tbar", r.perturbation_tbar);
  v("sample_period_tbar", r.sample_period_tbar);
  v("flap_travel_per_sample_deg", r.flap_travel_per_sample_deg);
  v("fraction_rate_limited", r.fraction_rate_limited);
  v("fraction_at_position_limit", r.fraction_at_position_limit);
  v("peak_unclipped_command_deg", r.peak_unclipped_command_deg);
  v("command_exceeded_limit", r.command_exceeded_limit);
  v("time_step_tau", r.time_step_tau);
  plant_fields(v, r.stop, r.model);
  v.group(r.summary, [&](auto& s) {
    v("suppressed", s.suppressed);
    v("tbar_half", s.tbar_half);
    v("tbar_half_start", s.tbar_half_start);
    v("tbar_half_end", s.tbar_half_end);
    v("peak_alpha_deg", s.peak_alpha_deg);
    v("alpha_peak_after_perturbation_deg", s.alpha_peak_after_perturbation_deg);
    v("peak_beta_deg", s.peak_beta_deg);
    shock_fields(v, s.shocks);
    v("average_power_coefficient", s.average_power_coefficient);
    v("average_power_nondimensional", s.average_power_nondimensional);
    v.group(s.at_tbar, [&](auto& p) {
      v("power_coefficient_at_tbar", p.power_coefficient);
      v("hinge_moment_nondimensional_at_tbar", p.hinge_moment_nondimensional);
      v("power_nondimensional_at_tbar", p.power_nondimensional);
    });
  });
}

template <class V, class R>
void flutter_fields(V& v, R& r) {
  v("flutter_found", r.point.found);
  v.when(r.point.found, [&] {
    v("flutter_ubar", r.point.ubar);
    v("flutter_frequency_ratio", r.point.frequency_ratio);
    v("flutter_reduced_frequency", r.point.reduced_frequency);
    v("flutter_speed_index", r.point.speed_index);
  });
  v("flutter_margin", r.margin);
  v("flutter_ubar_jones", r.ubar_jones);
  v.group(r.divergence, [&](auto& d) {
    v("divergence_found", d.found);
    v("divergence_ubar_flap_held", d.ubar_flap_held);
    v("divergence_cl_alpha", d.cl_alpha);
    v("divergence_cm_alpha_ea", d.cm_alpha_ea);
  });
  v("rom_divergence_ubar", r.rom_divergence_ubar);
  rom_use_fields(v, r.rom);
}

template <class V, class R>
void flutter_sweep_fields(V& v, R& r) {
  v("points", r.points);
  v("min_flutter_ubar", r.min_flutter_ubar);
  v("mach_at_min_flutter_ubar", r.mach_at_min_flutter_ubar);
}

template <class V, class R>
void suppression_map_fields(V& v, R& r) {
  v("points", r.points);
  v("points_suppressed", r.points_suppressed);
  v("aero_model", r.aero_model);
  rom_use_fields(v, r.rom);
  v.group(r.verification, [&](auto& x) {
    v("map_verified_points", x.points);
    v("map_verified_agreement", x.agreement);
  });
}

// The histories, tables, notes and fields, the same in both forms.
template <class From, class To>
void copy_outputs(const From& from, To& to) {
  to.history = from.history;
  to.tables = from.tables;
  to.notes = from.notes;
  to.field = from.field;
  to.snapshots = from.snapshots;
}

template <class V, class R>
void aero_rom_fields(V& v, R& r) {
  v("rom_order", r.order);
  v.required("rom_time_step", r.time_step);
  v.required("rom_mach", r.mach);
  v.required("rom_amplitude_deg", r.amplitude_deg);
  v("rom_checked_amplitude_deg", r.checked_amplitude_deg);
  v.required("rom_steady_cl", r.steady_cl);
  v.required("rom_steady_cm", r.steady_cm);
  v.required("rom_steady_ch", r.steady_ch);
  v("rom_validation_error_cl", r.validation_error_cl);
  v("rom_validation_error_cm", r.validation_error_cm);
  v("rom_validation_error_ch", r.validation_error_ch);
  v("rom_largest_growth_rate", r.largest_growth_rate);
  v("rom_identification_steps", r.identification_steps);
  v("rom_inner_iterations", r.inner_iterations);
  v("start_residual_drop_orders", r.start_residual_drop_orders);
}

template <class R, class Fields>
RunResult write(simulation::CaseKind kind, const R& typed, Fields&& fields) {
  RunResult r;
  r.kind = kind;
  Writer w(r);
  fields(w, typed);
  copy_outputs(typed, r);
  return r;
}

template <class R, class Fields>
R read(const RunResult& r, Fields&& fields) {
  R typed;
  Reader reader(r);
  fields(reader, typed);
  copy_outputs(r, typed);
  return typed;
}

}  // namespace

RunResult to_run_result(const SteadyResult& r) {
  return write(simulation::CaseKind::steady, r, [](auto& v, auto& x) { steady_fields(v, x); });
}
RunResult to_run_result(const ForcedResult& r) {
  return write(simulation::CaseKind::forced, r, [](auto& v, auto& x) { forced_fields(v, x); });
}
RunResult to_run_result(const ResponseResult& r) {
  return write(simulation::CaseKind::response, r, [](auto& v, auto& x) { response_fields(v, x); });
}
RunResult to_run_result(const ClosedLoopResult& r) {
  return write(simulation::CaseKind::closed_loop, r, [](auto& v, auto& x) { closed_loop_fields(v, x); });
}
RunResult to_run_result(const FlutterResult& r) {
  return write(simulation::CaseKind::flutter, r, [](auto& v, auto& x) { flutter_fields(v, x); });
}
RunResult to_run_result(const FlutterSweepResult& r) {
  return write(simulation::CaseKind::flutter_sweep, r, [](auto& v, auto& x) { flutter_sweep_fields(v, x); });
}
RunResult to_run_result(const SuppressionMapResult& r) {
  return write(simulation::CaseKind::suppression_map, r,
               [](auto& v, auto& x) { suppression_map_fields(v, x); });
}

RunResult to_run_result(const simulation::AeroRomResult& r) {
  return write(simulation::CaseKind::aero_rom, r, [](auto& v, auto& x) { aero_rom_fields(v, x); });
}

FlutterResult flutter_result_from(const RunResult& r) {
  return read<FlutterResult>(r, [](auto& v, auto& x) { flutter_fields(v, x); });
}
ClosedLoopResult closed_loop_result_from(const RunResult& r) {
  return read<ClosedLoopResult>(r, [](auto& v, auto& x) { closed_loop_fields(v, x); });
}
simulation::AeroRomResult aero_rom_result_from(const RunResult& r) {
  return read<simulation::AeroRomResult>(r, [](auto& v, auto& x) { aero_rom_fields(v, x); });
}

}  // namespace flutterlab::runs
