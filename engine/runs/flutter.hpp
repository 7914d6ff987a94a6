#pragma once
// Kind flutter: one flutter point at the case's Mach (exact with Theodorsen, bracketed by coupled
// responses with Euler, the eigenvalues of the coupled model with euler_rom).
#include "engine/analysis/flutter_boundary.hpp"
#include "engine/case/case.hpp"
#include "engine/core/progress.hpp"
#include "engine/runs/results.hpp"
#include "engine/simulation/coupled_run.hpp"

namespace flutterlab::runs {
/// The most trial responses of an Euler flutter search (analysis::BracketOptions::max_evaluations).
inline constexpr int flutter_trials_at_most = 12;
/// The trials' initial pitch (deg) of an Euler flutter search whose case starts at rest (every
/// initial field 0, where a response has no motion to fit): the paper's 1 deg.
inline constexpr double flutter_trial_alpha_deg = 1.0;

FlutterResult run_flutter(const simulation::Case& c, const RunControl& control);

/// A response of the case at a trial Ubar (kind response through the coupled loop) reduced to its
/// growth rate and frequency: the `response` argument of analysis::bracket_flutter_speed.
/// `start` (optional) shares one steady Euler start among the trials of a search (all of case c).
analysis::ResponseEstimate response_estimate(const simulation::Case& c, double ubar,
                                             const RunControl& control = {},
                                             simulation::SteadyStartCache* start = nullptr);
}  // namespace flutterlab::runs
