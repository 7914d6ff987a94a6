#pragma once
// Kind response: the open-loop free response of the typical section from an initial disturbance,
// with its damping (analysis/response_damping.hpp) and, with Euler, its shock excursion.
#include "engine/case/case.hpp"
#include "engine/core/progress.hpp"
#include "engine/runs/results.hpp"
#include "engine/simulation/coupled_run.hpp"

namespace flutterlab::runs {
/// numerics.min_steps_per_cycle: how far into a response its frequency is measured (tbar), and the
/// most its steps per tbar are raised to, times numerics.steps_per_tbar (at most twice).
inline constexpr double resolution_check_tbar = 2.0;
inline constexpr int most_refinement = 8;
inline constexpr int most_resolution_reruns = 2;

/// The coupled run and its damping: the history, its tables and snapshots, peaks, the stop, the
/// model's convergence and analysis::response_damping, without the kind's other figures (what a
/// flutter search's trials need). An Euler dual-time response whose first 2 tbar show fewer than
/// numerics.min_steps_per_cycle steps per cycle runs again at enough steps per tbar (at most twice,
/// at most 8 times numerics.steps_per_tbar), noted; one that ends with fewer is noted.
ResponseResult simulate_response(const simulation::Case& c, const RunControl& control,
                                 simulation::SteadyStartCache* start = nullptr);

/// The kind: simulate_response and then the damping, the shock excursion and (Theodorsen) the exact
/// eigenvalue. `start`: a steady Euler start shared with other runs of the same case at other speeds
/// (optional).
ResponseResult run_response(const simulation::Case& c, const RunControl& control,
                            simulation::SteadyStartCache* start = nullptr);
}  // namespace flutterlab::runs
