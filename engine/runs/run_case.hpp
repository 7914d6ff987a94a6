#pragma once
// Runs a case of any kind: the one entry point the CLI, the server's workers and the tests use.
// Takes a validated case (engine/case/validate.hpp), so it does not check it again, and dispatches
// on its kind.
#include "engine/case/validate.hpp"
#include "engine/core/progress.hpp"
#include "engine/simulation/run_result.hpp"

namespace flutterlab::runs {
/// Runs the case and checks that the result's numbers mean something (check_result_numbers).
simulation::RunResult run_case(const simulation::ValidatedCase& validated, const RunControl& control = {});

/// Every history column is finite, or NaN throughout (a column the kind does not record, e.g. the
/// sensor of a forced run), and no summary number is infinite: otherwise throws DivergenceError naming
/// the column (and the tbar) or the summary. A NaN summary means "not available" (null in JSON): for
/// the names that are unavailable by design where the quantity does not exist (tbar_half of a loop
/// that did not suppress, the shock positions where there is no shock, ...) nothing is added; any
/// other gets a note saying it could not be computed.
void check_result_numbers(simulation::RunResult& r);

/// output.history_stride: keeps the history's first row, every stride-th step's (of a history with
/// TimeHistory::step_stride k, every (stride / k)-th row) and the last, and of the
/// table "shocks" (its rows at the history's instants) the rows at the instants kept and at those of
/// the table "surface_history" (whose view marks the shocks). The runs record
/// and analyse every time step; only what the result carries is thinned, so no summary depends on
/// the stride.
void thin_history(simulation::RunResult& r, int stride);
}  // namespace flutterlab::runs
