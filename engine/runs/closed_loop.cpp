// Kind closed_loop (paper, "Implementation of Adaptive Control Laws" and "Active Control Studies";
// docs/design.md 3.5). The plant is simulation::CoupledRun with a driven flap; the controller is
// control::AdaptiveController; they meet here through CoupledRun's three hooks:
//
//   sensor readout   vertical acceleration of the station d2(z/b)/d(tau)2, times the paper's
//                    100 c gamma / a_inf^2 (= 200 gamma (M/Ubar)^2 in these units), through the
//                    sine-Butterworth low-pass, which runs at filter_steps_per_sample ticks per Te;
//   sample hook      every Te: the controller takes the filtered output and returns the command;
//   flap drive       every time step: the actuator (rate limit, position limit, first-order lag)
//                    moves toward the command; the flap follows it linearly within the step.
//
// Timeline: learning (controller.learning_samples samples of random command), engaged, after
// timeline.perturbation_after_samples engaged samples a step in plunge velocity
// (timeline.perturbation_xi_rate, the paper's -0.01 b omega_alpha), then the answer to it until
// timeline.tbar_end.
//
// The parameters the paper does not give are case.hpp's defaults, the same in every preset (ARMA
// order M = 4, forgetting factor 0.98, V_0 = 1e6 I, d_j <= 1e8, the filter at 8 ticks per Te with
// its cutoff at pi / Te, learning amplitude 0.8 deg, a computational delay of one sample, actuator
// time constant 0); why each was chosen, and the measured sensitivity to each:
// docs/control.md, "The parameters the paper leaves open".
#include "engine/runs/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <memory>

#include "engine/analysis/closed_loop_summary.hpp"
#include "engine/case/case_fields.hpp"
#include "engine/control/actuator.hpp"
#include "engine/control/adaptive_controller.hpp"
#include "engine/control/sine_butterworth.hpp"
#include "engine/core/types.hpp"
#include "engine/simulation/coupled_run.hpp"
#include "engine/simulation/table_views.hpp"

namespace flutterlab::runs {
using simulation::ActuatorDrive;
using simulation::AerodynamicModel;
using simulation::axis;
using simulation::Case;
using simulation::CoupledRun;
using simulation::CoupledRunOptions;
using simulation::EstimatorInput;
using simulation::initial_state;
using simulation::make_aerodynamic_model;
using simulation::paper_accelerometer_scale;
using simulation::plot_view;
using simulation::PlotAxis;
using simulation::ResultTable;
using simulation::stop_alpha_rad;
using simulation::StoppingRun;
using simulation::surface_interval_tbar;
using simulation::TableView;
using simulation::x_line_mark;

namespace {

control::AdaptiveControllerSettings controller_settings(const Case& c) {
  control::AdaptiveControllerSettings s;
  s.order_m = c.controller.arma_order_m;
  s.estimator.forgetting_factor = c.controller.forgetting_factor;
  s.estimator.initial_covariance = c.controller.initial_covariance;
  s.estimator.covariance_limit = c.controller.covariance_limit;
  s.weights.r_w = c.controller.r_w;  // Q = I
  s.sample_period = c.controller.sample_period_tau;
  s.learning_samples = c.controller.learning_samples;
  s.learning_amplitude = c.controller.learning_amplitude_deg * deg_to_rad;
  s.seed = static_cast<std::uint64_t>(c.controller.seed);
  s.delay_samples = c.controller.delay_samples;
  s.command_limit = c.actuator.beta_max_deg * deg_to_rad;  // the controller knows the flap's travel
  s.measured_input = c.controller.estimator_input == EstimatorInput::flap_angle;
  return s;
}

control::ActuatorLimits actuator_limits(const Case& c) {
  return {c.actuator.beta_max_deg * deg_to_rad, c.actuator.rate_deg_per_tbar * deg_to_rad / (2.0 * pi),
          c.actuator.time_constant_tau};
}

}  // namespace

double closed_loop_time_step(const Case& c, double preferred_dtau) {
  const double tick = c.controller.sample_period_tau / c.sensor.filter_steps_per_sample;
  const long steps_per_tick = std::max(1L, static_cast<long>(std::ceil(tick / preferred_dtau - 1e-9)));
  return tick / static_cast<double>(steps_per_tick);
}

ClosedLoopResult run_closed_loop(const Case& c, const RunControl& control, const ClosedLoopOptions& loop) {
  const double Te = c.controller.sample_period_tau;
  const int filter_ticks = c.sensor.filter_steps_per_sample;

  // 1. The plant: the section with a driven flap, its aerodynamics, a time step that puts a whole
  //    number of steps in each filter tick (and so in each sample period).
  const structure::FlapMode flap_mode = c.actuator.drive == ActuatorDrive::spring
                                            ? structure::FlapMode::spring_driven
                                            : structure::FlapMode::driven;
  std::unique_ptr<AerodynamicModel> model = make_aerodynamic_model(c, flap_mode, control, loop.steady_start);
  const double tick = Te / filter_ticks;
  CoupledRunOptions options;
  options.tbar_end = c.timeline.tbar_end;
  options.dtau = closed_loop_time_step(c, model->preferred_dtau());
  options.sensor_x_over_c = c.sensor.x_over_c;
  // A loop that has lost the flutter is stopped (stop_alpha_rad), so the answer is "not suppressed",
  // not a divergence.
  options.stop_alpha_rad = stop_alpha_rad(c, StoppingRun::closed_loop);
  options.surface_every_tbar = surface_interval_tbar(c);
  options.field_snapshots_tbar = c.output.field_snapshots_tbar;
  CoupledRun run(std::move(model), options);

  // 2. Sensor: scale, then the filter at its ticks (held between ticks).
  const double scale = c.sensor.output_scale / 100.0 * paper_accelerometer_scale(c.flow.mach, c.speed.ubar);
  auto filter = std::make_shared<control::SecondOrderSections>();
  if (c.sensor.filter_order > 0)
    *filter = control::design_sine_butterworth(c.sensor.filter_order,
                                               c.sensor.filter_cutoff_over_nyquist * pi / filter_ticks);
  struct SensorState {
    long last_tick = -1;
    double output = 0.0;
  };
  auto sensor = std::make_shared<SensorState>();
  const bool filtered = c.sensor.filter_order > 0;
  run.set_sensor_readout([=](double acceleration, double tau) {
    const double y = scale * acceleration;
    if (!filtered) return y;
    const long k = std::lround(tau / tick);
    if (std::abs(tau - k * tick) > 1e-6 * tick || k <= sensor->last_tick) return sensor->output;
    if (sensor->last_tick < 0) filter->reset(y);
    sensor->output = filter->step(y);
    sensor->last_tick = k;
    return sensor->output;
  });

  // 3. Controller at every sample; a table of what it saw and did.
  auto controller = std::make_shared<control::AdaptiveController>(controller_settings(c));
  // Per sample: also the law's command before the position limit, the size of its gain, and the
  // identified model's least damped mode (growth per tbar and frequency / omega_alpha, from
  // s = ln z / Te in tau), so a user sees what the controller wanted and what it believed.
  ResultTable samples{
      "samples",
      {"sample", "tbar", "sensor", "command_deg", "applied_command_deg", "prediction_error",
       "unclipped_command_deg", "gain_norm", "model_growth_per_tbar", "model_frequency_ratio"},
      {},
      {}};
  double peak_unclipped = 0.0;  // engaged samples
  const double nan = std::numeric_limits<double>::quiet_NaN();
  run.set_sample_hook(Te, [&](CoupledRun& r, long k) {
    const double y = r.sensor();
    const double applied = controller->update(y, r.state().q(2));  // the flap angle now
    if (k >= c.controller.learning_samples)
      peak_unclipped = std::max(peak_unclipped, std::abs(controller->last_unclipped_command()));
    r.set_flap_command(applied);
    if (!loop.samples_table) return;
    const std::complex<double> z = controller->least_damped_model_pole();
    const std::complex<double> s_tau = std::abs(z) > 0.0 ? std::log(z) / Te : std::complex<double>(nan, nan);
    const double gain_norm = controller->gain().G.size() > 0 ? controller->gain().G.norm() : 0.0;
    samples.rows.push_back({static_cast<double>(k), r.tbar(), y, controller->last_command() * rad_to_deg,
                            applied * rad_to_deg, controller->last_prediction_error(),
                            controller->last_unclipped_command() * rad_to_deg, gain_norm,
                            2.0 * pi * s_tau.real(), s_tau.imag()});
  });

  // 4. Actuator: exact over each step; the flap follows the chord of its path within the step.
  control::Actuator actuator(actuator_limits(c), c.initial.beta_deg * deg_to_rad);
  const control::ActuatorLimits limits = actuator.limits();
  const double tau_engaged = c.controller.learning_samples * Te;
  long engaged_steps = 0, rate_limited_steps = 0, position_limited_steps = 0;
  run.set_flap_drive([&](double tau, double dtau, double command) {
    const double beta0 = actuator.position();
    const double beta1 = actuator.advance(command, dtau);
    const double rate = (beta1 - beta0) / dtau;
    if (tau >= tau_engaged - 1e-9) {
      ++engaged_steps;
      if (std::abs(rate) >= limits.rate_limit * (1.0 - 1e-9)) ++rate_limited_steps;
      if (std::abs(beta1) >= limits.position_limit * (1.0 - 1e-9)) ++position_limited_steps;
    }
    return structure::FlapMotion{beta0, rate, 0.0};
  });

  // 5. Timeline: start (at rest unless initial.* says otherwise), perturbation, run to the end.
  structure::SectionState start = initial_state(c);
  start.q(2) = actuator.position();
  start.q_rate(2) = 0.0;
  const long perturbation_sample = c.controller.learning_samples + c.timeline.perturbation_after_samples;
  const double tbar_perturbation = perturbation_sample * Te / (2.0 * pi);
  if (c.timeline.perturbation_xi_rate != 0.0 && tbar_perturbation < c.timeline.tbar_end)
    run.schedule_plunge_velocity_step(tbar_perturbation, c.timeline.perturbation_xi_rate);
  run.initialize(start);
  const double tbar_learning_end = tau_engaged / (2.0 * pi);
  const char* reported = "";
  while (!run.is_finished()) {
    control.check_cancelled();
    run.step();
    // Every 20 steps and at each change of stage (a caller throttles what it shows).
    const char* stage = run.tau() < tau_engaged          ? "learning"
                        : run.tbar() < tbar_perturbation ? "control"
                                                         : "perturbation";
    if (run.n_steps() % 20 == 0 || stage != reported) {
      control.report({std::min(1.0, run.tbar() / c.timeline.tbar_end), stage, run.tbar(), run.n_steps()});
      reported = stage;
    }
  }

  ClosedLoopResult result;
  result.history = run.take_history();
  if (loop.samples_table) {
    const PlotAxis t = axis("tbar", "τ̄ = ω_α t / 2π");
    samples.views = {plot_view("Flap command per sample: asked for, sent and applied", t,
                               {axis("unclipped_command_deg", "unclipped command", "deg"),
                                axis("command_deg", "command", "deg"),
                                axis("applied_command_deg", "applied command", "deg")}),
                     plot_view("Identification: prediction error per sample", t,
                               {axis("prediction_error", "prediction error")}),
                     plot_view("Identified model's least damped mode: growth rate", t,
                               {axis("model_growth_per_tbar", "growth rate", "1/tbar")}),
                     plot_view("Identified model's least damped mode: frequency", t,
                               {axis("model_frequency_ratio", "ω / ω_α")}),
                     plot_view("LQ gain norm per sample", t, {axis("gain_norm", "|G|")})};
    for (TableView& v : samples.views)
      v.marks = {x_line_mark("learning end", "learning_end_tbar"),
                 x_line_mark("perturbation", "perturbation_tbar")};
    result.tables.push_back(std::move(samples));
  }
  if (!run.shocks().rows.empty()) result.tables.push_back(run.shocks());
  if (!run.surface_history().rows.empty()) result.tables.push_back(run.surface_history());
  result.snapshots = run.take_snapshots();
  result.field = run.model().flow_field();  // Euler: the final flow, for VTK
  result.aero_model = c.flow.aero_model;
  result.learning_end_tbar = tbar_learning_end;
  result.perturbation_tbar = tbar_perturbation;
  result.sample_period_tbar = Te / (2.0 * pi);
  result.flap_travel_per_sample_deg = c.actuator.rate_deg_per_tbar * Te / (2.0 * pi);
  const double engaged = std::max<long>(1, engaged_steps);
  result.fraction_rate_limited = rate_limited_steps / engaged;
  result.fraction_at_position_limit = position_limited_steps / engaged;
  // Did the law ever ask for more than the flap may give? (Figs. 3-5: a position limit matters only
  // if it is demanded.)
  result.peak_unclipped_command_deg = peak_unclipped * rad_to_deg;
  result.command_exceeded_limit = peak_unclipped > c.actuator.beta_max_deg * deg_to_rad;
  result.time_step_tau = options.dtau;
  result.stop = run.record_amplitude_stop(result.notes);
  run.model().record_convergence(result.model, result.notes);
  for (const std::string& n : controller->notes()) result.notes.push_back(n);
  if (c.actuator.drive == ActuatorDrive::angle && c.structure.hinge_correction != 1.0)
    result.notes.push_back("structure.hinge_correction " + std::to_string(c.structure.hinge_correction) +
                           " scales only the reported hinge moment and power: with actuator.drive angle the "
                           "actuator sets the flap angle whatever the hinge moment, so the motion is that of "
                           "hinge_correction 1 (actuator.drive spring lets the hinge moment move the flap)");
  if (c.timeline.tbar_end - tbar_perturbation < 5.0)
    result.notes.push_back("the run ends less than 5 tbar after the perturbation (at tbar " +
                           std::to_string(tbar_perturbation) +
                           "): extend timeline.tbar_end to see the answer to it");
  result.summary = analysis::closed_loop_summary(c, tbar_perturbation, result);
  return result;
}

}  // namespace flutterlab::runs
