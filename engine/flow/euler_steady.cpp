// EulerSolver, steady runs (docs/engine.md, "Euler engine" and "Multigrid and dual-time convergence").
// Steady: local time steps, residual smoothing, static mesh; one iteration is a five-stage step on
// the fine mesh followed by the multigrid's coarse-grid correction (multigrid.hpp) when there are
// coarse levels.
#include <algorithm>
#include <cmath>
#include <string>

#include "common/number_text.hpp"
#include "engine/core/errors.hpp"
#include "engine/flow/euler_solver.hpp"

namespace flutterlab::flow {

PseudoTimeProblem EulerSolver::steady_problem() const {
  PseudoTimeProblem p;
  p.residual = &residual_;
  p.geometry = &static_geometry_;
  p.V = &V_;
  p.smoothing = &smoothing_;
  p.cfl = steady_cfl_ > 0.0 ? steady_cfl_ : options_.cfl;
  p.hybrid = !coarse_.empty() && options_.multigrid.hybrid_smoother;
  return p;
}

double EulerSolver::steady_iteration() {
  update_farfield_vortex();
  const PseudoTimeProblem fine = steady_problem();
  if (coarse_.empty()) return pseudo_time_step(U_, fine, scratch_);
  const double rms = pseudo_time_step_and_residual(U_, fine, scratch_, res_, L_);
  const std::size_t depth = steady_coarse_levels_ < 0
                                ? coarse_.size()
                                : std::min(coarse_.size(), static_cast<std::size_t>(steady_coarse_levels_));
  if (depth > 0) coarse_.correct(L_, U_, {}, depth);
  return rms;
}

std::string steady_restart_text(const SteadyRestart& x) {
  return "from " + general_text(x.cfl_start, 6) + " over " + std::to_string(x.ramp_iterations) +
         " iterations" +
         (x.coarse_levels < 0    ? std::string()
          : x.coarse_levels == 0 ? " on the fine grid alone, to " + general_text(x.cfl, 6)
                                 : " on " + std::to_string(x.coarse_levels + 1) + " grid levels");
}

SteadyResult EulerSolver::solve_steady(const SteadyControls& c, const RunControl& control) {
  steady_progress_floor_ = 0.0;
  if (c.cfl_ramp_iterations > 0) return iterate_steady(c, control);
  // The impulsive start of a strongly pitched or deflected section (the 64A006 at M 0.85 with 6 deg
  // of pitch) can diverge in the first iterations at the full Courant number: start again from the
  // same flow with the Courant number ramped up.
  const FlowSnapshot entry = snapshot();
  try {
    return iterate_steady(c, control);
  } catch (const DivergenceError& first) {
    const int diverged_at = steady_iterations_done_;
    std::string tried;
    int attempts = 0;
    for (const SteadyRestart& x : steady_restarts) {
      if (x.coarse_levels >= 0 && static_cast<std::size_t>(x.coarse_levels) >= coarse_.size())
        continue;  // no fewer levels than the first attempt had
      restore(entry);
      ++attempts;
      SteadyControls ramped = c;
      ramped.cfl_start = x.cfl_start;
      ramped.cfl_ramp_iterations = x.ramp_iterations;
      // The attempt's levels and Courant number, back to the solver's however it ends.
      struct AttemptSettings {
        int& levels;
        double& cfl;
        ~AttemptSettings() {
          levels = -1;
          cfl = 0.0;
        }
      } in_use{steady_coarse_levels_, steady_cfl_limit_};
      steady_coarse_levels_ = x.coarse_levels;
      steady_cfl_limit_ = x.cfl > 0.0 ? std::min(x.cfl, options_.cfl) : 0.0;
      try {
        SteadyResult r = iterate_steady(ramped, control);
        r.restarts = attempts;
        r.restart_levels = 1 + (x.coarse_levels < 0 ? static_cast<int>(coarse_.size()) : x.coarse_levels);
        r.diverged_at_iteration = diverged_at;
        r.restart = x;
        r.restart.cfl = steady_cfl_limit_;  // what it ramped to: at most the solver's own
        return r;
      } catch (const DivergenceError&) {
        tried += (tried.empty() ? "" : ", ") + steady_restart_text(x);
      }
    }
    restore(entry);
    throw DivergenceError(std::string(first.what()) +
                          " (and again from the same start with the Courant number ramped " + tried + ")");
  }
}

SteadyResult EulerSolver::iterate_steady(const SteadyControls& c, const RunControl& control) {
  SteadyResult r;
  steady_iterations_done_ = 0;
  double first = 0.0, previous = 0.0;
  for (int it = 1; it <= c.max_iterations; ++it) {
    control.check_cancelled();
    const double cfl = steady_cfl_limit_ > 0.0 ? steady_cfl_limit_ : options_.cfl;
    steady_cfl_ = it <= c.cfl_ramp_iterations
                      ? std::min(cfl, c.cfl_start) +
                            (cfl - std::min(cfl, c.cfl_start)) * (it - 1) / c.cfl_ramp_iterations
                      : steady_cfl_limit_;
    const double rms = steady_iteration();
    steady_iterations_done_ = it;
    if (it == 1) first = rms;
    if (it > 1 && rms > previous) ++r.growing;
    previous = rms;
    r.iterations = it;
    r.history.emplace_back(it, rms);
    r.residual_drop_orders = first > 0.0 && rms > 0.0 ? std::log10(first / rms) : 0.0;
    if (!std::isfinite(rms) || it % 10 == 0) check_state("in steady iteration " + std::to_string(it));
    if (it % c.report_every == 0) {
      Progress p;
      p.stage = "steady";
      p.iteration = it;
      // A restarted solve's progress continues from where the diverged attempt's had reached.
      p.fraction =
          std::clamp(std::max({static_cast<double>(it) / c.max_iterations,
                               r.residual_drop_orders / c.residual_drop_orders, steady_progress_floor_}),
                     0.0, 1.0);
      steady_progress_floor_ = p.fraction;
      control.report(p);
    }
    if (r.residual_drop_orders >= c.residual_drop_orders || rms == 0.0) {
      r.converged = true;
      break;
    }
  }
  check_state("at the end of the steady iterations");
  return r;
}

}  // namespace flutterlab::flow
