#include "engine/runs/forced.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "engine/analysis/first_harmonic.hpp"
#include "engine/simulation/euler_setup.hpp"
#include "engine/simulation/inner_convergence.hpp"

namespace flutterlab::runs {
using simulation::Case;
using simulation::euler_inner_iterations;
using simulation::euler_mesh_options;
using simulation::euler_solver_options;
using simulation::euler_steady_controls;
using simulation::flow_field;
using simulation::InnerConvergenceTally;
using simulation::MotionSpec;
using simulation::TimeHistory;
using simulation::TimeScheme;

// Kind forced: prescribed pitch, plunge and flap oscillation (case.motion),
//   x(t) = mean + amplitude sin(omega t),  omega = k V / b = 2 k M  (t in c / a_inf),
// started from the steady flow at the mean position. History time tbar is in cycles of the motion
// (t / T, T = 2 pi / omega); cm about the motion's pitch axis, ch about the hinge.
ForcedResult run_forced(const Case& c, const RunControl& control, long max_history_rows) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const MotionSpec& m = c.motion;
  const double omega = 2.0 * m.reduced_frequency * c.flow.mach;
  const double period = 2.0 * pi / omega;
  auto pose_at = [&](double t) {
    mesh::SectionPose p;
    const double s = std::sin(omega * t);
    p.alpha = (m.pitch_mean_deg + m.pitch_amplitude_deg * s) * deg_to_rad;
    p.xi = m.plunge_amplitude * s;
    p.beta = (m.flap_mean_deg + m.flap_amplitude_deg * s) * deg_to_rad;
    return p;
  };

  // 1. Steady flow at the mean position.
  const geometry::Airfoil airfoil = geometry::Airfoil::from_name(c.airfoil.name);
  flow::EulerSolver solver(airfoil, euler_mesh_options(c),
                           euler_solver_options(c, m.pitch_axis_x_over_c, control));
  solver.set_pose(pose_at(0.0));
  const flow::SteadyResult start = solver.solve_steady(euler_steady_controls(c, 6.0), control);

  // 2. Time step: a whole number of steps per cycle.
  const bool dual = c.numerics.scheme == TimeScheme::dual_time;
  const int steps_per_cycle =
      dual ? c.numerics.steps_per_tbar : static_cast<int>(std::ceil(period / solver.explicit_time_step()));
  const double dt = period / steps_per_cycle;
  const long n_steps = std::lround(m.cycles * steps_per_cycle);

  ForcedResult r;
  TimeHistory h;
  // The history: every k-th step beyond max_history_rows (and the last); the summary's loads: every
  // step of the last two cycles and one, by their step number (the same numbers as a history of
  // every step would give it).
  const long record_stride =
      simulation::history_record_stride(static_cast<double>(n_steps), max_history_rows);
  h.step_stride = static_cast<int>(record_stride);
  const long tail_first = std::max(0L, n_steps - 2L * steps_per_cycle - 1L);
  std::vector<double> cl_tail, cm_tail;
  auto record = [&](double t, long step) {
    const flow::SectionLoads l = solver.loads();
    if (step >= tail_first) {
      cl_tail.push_back(l.cl);
      cm_tail.push_back(l.cm_ea);
    }
    if (step % record_stride != 0 && step != n_steps) return;
    const mesh::SectionPose& p = solver.pose();
    h.tbar.push_back(t / period);
    h.xi.push_back(p.xi);
    h.alpha_deg.push_back(p.alpha * rad_to_deg);
    h.beta_deg.push_back(p.beta * rad_to_deg);
    h.beta_cmd_deg.push_back(nan);
    h.cl.push_back(l.cl);
    h.cm.push_back(l.cm_ea);
    h.ch.push_back(l.ch);
    h.sensor.push_back(nan);
    h.power_coefficient.push_back(nan);
  };
  record(0.0, 0);

  // 3. March in time.
  InnerConvergenceTally inner(euler_inner_iterations(c));
  for (long step = 1; step <= n_steps; ++step) {
    control.check_cancelled();
    const double t_new = step * dt;
    if (dual) {
      const mesh::SectionPose target = pose_at(t_new);
      inner.add(solver.step_dual_time(dt, euler_inner_iterations(c),
                                      [&](const flow::SubiterationInfo&) { return target; }));
    } else {
      solver.step_explicit(dt, [&](const flow::StageInfo& s) { return pose_at(s.t_stage); });
    }
    record(t_new, step);
    if (step % std::max(1, steps_per_cycle / 20) == 0) {
      Progress p;
      p.stage = dual ? "forced (dual time)" : "forced (explicit)";
      p.fraction = static_cast<double>(step) / n_steps;
      p.tbar = t_new / period;
      p.iteration = step;
      control.report(p);
    }
  }

  // 4. Summary: loop extremes and first harmonics of the last cycle; periodicity against the cycle
  //    before.
  //    Indices are step numbers (n samples, steps 0..n-1); the tail holds steps tail_first...
  const std::size_t n = static_cast<std::size_t>(n_steps) + 1,
                    per = static_cast<std::size_t>(steps_per_cycle);
  const std::size_t first_last = n > per ? n - per - 1 : 0, t0 = static_cast<std::size_t>(tail_first);
  auto cl_at = [&](std::size_t k) { return cl_tail[k - t0]; };
  auto extremes = [&](const std::vector<double>& v, double& lo, double& hi) {
    lo = *std::min_element(v.begin() + static_cast<long>(first_last - t0), v.end());
    hi = *std::max_element(v.begin() + static_cast<long>(first_last - t0), v.end());
  };
  double cl_lo, cl_hi, cm_lo, cm_hi;
  extremes(cl_tail, cl_lo, cl_hi);
  extremes(cm_tail, cm_lo, cm_hi);
  double periodicity = nan;
  if (n > 2 * per) {
    double worst = 0.0;
    for (std::size_t k = first_last; k < n; ++k) worst = std::max(worst, std::abs(cl_at(k) - cl_at(k - per)));
    periodicity = worst / std::max(1e-12, 0.5 * (cl_hi - cl_lo));
  }
  // The first harmonics of the last cycle against sin(2 pi tbar), the motion's: from every step, so
  // they do not depend on where the steps fall on the peaks as the extremes do.
  if (n > per) {
    std::vector<double> tbar_tail(cl_tail.size());
    for (std::size_t k = 0; k < tbar_tail.size(); ++k)
      tbar_tail[k] = static_cast<double>(k + t0) / steps_per_cycle;
    const std::complex<double> hl = analysis::first_harmonic(tbar_tail, cl_tail);
    const std::complex<double> hm = analysis::first_harmonic(tbar_tail, cm_tail);
    r.cl_harmonic_amplitude = std::abs(hl);
    r.cl_harmonic_phase_deg = std::arg(hl) * rad_to_deg;
    r.cm_harmonic_amplitude = std::abs(hm);
    r.cm_harmonic_phase_deg = std::arg(hm) * rad_to_deg;
  }
  r.cl_max = cl_hi;
  r.cl_min = cl_lo;
  r.cm_max = cm_hi;
  r.cm_min = cm_lo;
  r.cycles_run = static_cast<double>(n_steps) / steps_per_cycle;
  r.periodicity = periodicity;
  r.steps_per_cycle = static_cast<double>(steps_per_cycle);
  r.time_step = dt;
  r.start_residual_drop_orders = start.residual_drop_orders;
  inner.record(r.inner, r.notes);
  r.notes.push_back("forced runs: history tbar is time in cycles of the motion; cm is about the pitch axis");
  if (auto note = simulation::steady_restart_note(start, "the steady start")) r.notes.push_back(*note);
  if (auto note = simulation::steady_start_shortfall_note(start)) r.notes.push_back(*note);
  r.history = std::move(h);
  r.field = flow_field(solver, c.flow.mach);  // the flow at the end of the last cycle
  return r;
}

}  // namespace flutterlab::runs
