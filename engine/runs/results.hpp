#pragma once
// The typed result of each run kind (docs/design.md 5): its summary figures as fields, beside the
// histories, tables, notes and fields of simulation::RunOutputs. Units and meanings are those of
// the summary-field table (engine/simulation/summary_fields.cpp, docs/summary-fields.md); the names
// the JSON gives them, and their order, are in the one serializer (result_fields.hpp). An optional
// figure is one a run has only sometimes (null or absent in JSON as result_fields.cpp says).
// Kind aero_rom's result is simulation::AeroRomResult (engine/simulation/aero_rom_run.hpp), beside
// the identification that the euler_rom plant runs.
#include <limits>
#include <optional>
#include <string>

#include "engine/analysis/closed_loop_summary.hpp"
#include "engine/analysis/response_damping.hpp"
#include "engine/case/case.hpp"
#include "engine/simulation/run_outputs.hpp"

namespace flutterlab::runs {

/// Kind steady: the converged flow about the fixed airfoil.
struct SteadyResult : simulation::RunOutputs {
  double cl = 0.0, cd = 0.0, cm_quarter = 0.0;
  double residual_drop_orders = 0.0;
  double iterations = 0.0;
  bool converged = false;
  double shock_x_over_c_upper = 0.0, shock_x_over_c_lower = 0.0;  // NaN: no shock
  double mesh_nodes = 0.0;
};

/// Kind forced: the loop extremes and first harmonics of the last cycle of a prescribed motion.
struct ForcedResult : simulation::RunOutputs {
  double cl_max = 0.0, cl_min = 0.0, cm_max = 0.0, cm_min = 0.0;
  // Against sin(2 pi tbar), the motion's; NaN with less than one cycle.
  double cl_harmonic_amplitude = std::numeric_limits<double>::quiet_NaN();
  double cl_harmonic_phase_deg = std::numeric_limits<double>::quiet_NaN();
  double cm_harmonic_amplitude = std::numeric_limits<double>::quiet_NaN();
  double cm_harmonic_phase_deg = std::numeric_limits<double>::quiet_NaN();
  double cycles_run = 0.0;
  double periodicity = 0.0;  // NaN with two cycles or fewer
  double steps_per_cycle = 0.0, time_step = 0.0;
  double start_residual_drop_orders = 0.0;
  std::optional<simulation::InnerConvergenceSummary> inner;  // dual time
};

/// Kind response: the free response, its damping and (Euler) its shock excursion.
struct ResponseResult : simulation::RunOutputs {
  double peak_xi = 0.0, peak_alpha_deg = 0.0, peak_beta_deg = 0.0, final_alpha_deg = 0.0;
  double time_steps = 0.0, dtau = 0.0;
  double steps_per_tbar = 0.0;  // 2 pi / dtau: the steps per tbar the response ran at
  simulation::RunStop stop;
  simulation::ModelReport model;
  analysis::ResponseDamping damping;
  std::optional<analysis::ShockExcursion> shocks;        // Euler: the table "shocks"
  std::optional<analysis::LeastStableEigenvalue> exact;  // Theodorsen
};

/// Kind closed_loop: the adaptive flutter-suppression run and what it achieved.
struct ClosedLoopResult : simulation::RunOutputs {
  simulation::AeroModel aero_model = simulation::AeroModel::theodorsen;
  double learning_end_tbar = 0.0, perturbation_tbar = 0.0, sample_period_tbar = 0.0;
  double flap_travel_per_sample_deg = 0.0;
  double fraction_rate_limited = 0.0, fraction_at_position_limit = 0.0;
  double peak_unclipped_command_deg = 0.0;
  bool command_exceeded_limit = false;
  double time_step_tau = 0.0;
  simulation::RunStop stop;
  simulation::ModelReport model;
  std::optional<analysis::ClosedLoopSummary> summary;  // a history of two rows or more
};

/// A flutter point: found, and where (flutter_reduced_frequency = frequency ratio / Ubar,
/// flutter_speed_index = Ubar / sqrt(mu)).
struct FlutterPoint {
  bool found = false;
  double ubar = 0.0, frequency_ratio = 0.0, reduced_frequency = 0.0, speed_index = 0.0;
};

/// Static divergence with the flap held (analysis/static_divergence.hpp).
struct DivergenceFigures {
  bool found = false;
  double ubar_flap_held = 0.0;  // NaN: none
  double cl_alpha = 0.0, cm_alpha_ea = 0.0;
};

/// Kind flutter: one flutter point at the case's Mach.
struct FlutterResult : simulation::RunOutputs {
  FlutterPoint point;
  std::optional<double> margin;                 // Theodorsen and euler_rom, where found
  std::optional<double> ubar_jones;             // Theodorsen, where found with Jones' C(k)
  std::optional<DivergenceFigures> divergence;  // Theodorsen and Euler
  std::optional<double> rom_divergence_ubar;    // euler_rom, where found
  std::optional<simulation::RomUse> rom;        // euler_rom
};

/// Kind flutter_sweep: flutter points over sweep.mach (the table "flutter_sweep").
struct FlutterSweepResult : simulation::RunOutputs {
  double points = 0.0;
  std::optional<double> min_flutter_ubar, mach_at_min_flutter_ubar;  // where any point fluttered
};

/// map.verify_points: grid points run again with full Euler (the table "map_verification").
struct MapVerification {
  double points = 0.0, agreement = 0.0;
};

/// Kind suppression_map: closed-loop success over a grid (the table "map").
struct SuppressionMapResult : simulation::RunOutputs {
  double points = 0.0, points_suppressed = 0.0;
  simulation::AeroModel aero_model = simulation::AeroModel::theodorsen;
  std::optional<simulation::RomUse> rom;  // euler_rom: the grid's one model
  std::optional<MapVerification> verification;
};

}  // namespace flutterlab::runs
