#pragma once
// Kind forced: prescribed pitch, plunge and flap oscillation; load histories and loop extremes.
#include "engine/case/case.hpp"
#include "engine/core/progress.hpp"
#include "engine/runs/results.hpp"
#include "engine/simulation/coupled_run.hpp"

namespace flutterlab::runs {
/// The history keeps every step up to `max_history_rows` steps, beyond that every k-th (k =
/// ceil(steps / max_history_rows), the first and the last always; TimeHistory::step_stride says
/// k), as a coupled run's does (CoupledRunOptions::max_history_rows). The summary is computed from
/// every step of the last two cycles either way.
ForcedResult run_forced(const simulation::Case& c, const RunControl& control,
                        long max_history_rows = simulation::CoupledRunOptions{}.max_history_rows);
}  // namespace flutterlab::runs
