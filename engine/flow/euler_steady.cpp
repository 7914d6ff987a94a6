// EulerSolver, steady runs (docs/engine.md, "Euler engine" and "Multigrid and dual-time convergence").
// Steady: local time steps, residual smoothing, static mesh; one iteration is a five-stage step on
// the fine mesh followed by the multigrid's coarse-grid correction (multigrid.hpp) when there are
// coarse levels.
#include <algorithm>
#include <cmath>
#include <string>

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
  const double rms = pseudo_time_step(U_, fine, scratch_);
  if (!coarse_.empty()) {
    pseudo_time_residual(U_, fine, res_, L_);
    coarse_.correct(L_, U_, {}, coarse_.size());
  }
  return rms;
}

SteadyResult EulerSolver::solve_steady(const SteadyControls& c, const RunControl& control) {
  SteadyResult r;
  double first = 0.0, previous = 0.0;
  for (int it = 1; it <= c.max_iterations; ++it) {
    control.check_cancelled();
    steady_cfl_ = it <= c.cfl_ramp_iterations ? std::min(options_.cfl, c.cfl_start) +
                                                    (options_.cfl - std::min(options_.cfl, c.cfl_start)) *
                                                        (it - 1) / c.cfl_ramp_iterations
                                              : 0.0;
    const double rms = steady_iteration();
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
      p.fraction = std::clamp(std::max(static_cast<double>(it) / c.max_iterations,
                                       r.residual_drop_orders / c.residual_drop_orders),
                              0.0, 1.0);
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
