#pragma once
// The coupled time loop: the typical section and an aerodynamic model advanced together, with a
// driven or free flap, a sensor, sampled hooks for a controller, perturbations and the recorded
// history. Verbs of coupling libraries (preCICE, Drake's AdvanceTo, PyFR's advance_to):
//
//   CoupledRun run(make_aerodynamic_model(c, FlapMode::free), options);
//   run.initialize(initial_state(c));        // records the history's first row at tbar = 0
//   while (!run.is_finished()) run.step();   // or run.advance_to(tbar) / run.advance_to_end()
//   TimeHistory h = run.take_history();
//
// Time: tau = omega_alpha t inside; tbar = tau / (2 pi) (one uncoupled pitch period) at the
// interface. Angles: radians inside, degrees in the history.
//
// The history (TimeHistory of run_result.hpp; the CSV header and JSON keys, in this order) is the
// contract. One row at tbar = 0 (initialize), then one after every step (beyond
// CoupledRunOptions::max_history_rows, every k-th; output.history_stride thins the result's history
// after the analysis: runs::thin_history):
//   tbar               tau / (2 pi)
//   xi                 plunge h / b, positive down
//   alpha_deg          pitch about the elastic axis, nose up, deg
//   beta_deg           flap about the hinge, trailing edge down, deg
//   beta_cmd_deg       the last flap command (set_flap_command), deg; 0 when nothing commands the flap
//   cl                 lift coefficient L / (q_inf c), positive up
//   cm                 moment coefficient about the elastic axis M / (q_inf c^2), nose up
//   ch                 hinge moment coefficient H / (q_inf c^2) times delta_n (the corrected Ch that
//                      loads the flap), trailing edge down
//   sensor             the sensor readout of the station's vertical acceleration d2(z/b)/d(tau)2,
//                      positive down (raw unless a readout scales or filters it)
//   power_coefficient  ch * d(beta)/d(tbar), beta in radians (the paper's Fig. 10); d(beta)/d(tbar)
//                      = 2 pi beta'; a driven flap's rate is the mean of the steps' on either side of
//                      the instant (the last row: the step before), so the trapezoid of this column
//                      is that of ch d(beta)
//
// A closed loop (engine/runs/closed_loop.cpp) plugs in through three hooks and never
// reaches into the loop:
//   set_sensor_readout(f):  f(acceleration, tau) -> sensor output, called after every step (and at
//                           initialize) with the vertical acceleration of the sensor station,
//                           d2(z/b)/d(tau)2, z positive down; e.g. scale + filter. Default: identity.
//   set_sample_hook(Te, f): f(run, k) at every sample instant tau = k Te, k = 0, 1, ..., before the
//                           step that starts there; time steps are shortened so Te is a whole
//                           number of steps. The hook reads run.sensor(), run.state(), run.loads()
//                           and calls run.set_flap_command(beta_cmd_rad).
//   set_flap_drive(f):      (driven flap only) f(tau, dtau, beta_cmd_rad) -> FlapMotion at the start
//                           of each step; the flap follows beta + beta_rate s + beta_accel s^2/2 over
//                           the step (an actuator returns its own angle and slew rate). Without a
//                           drive a driven flap holds its angle and rate.
// Perturbations: apply_plunge_velocity_step(delta_xi_rate) now, or schedule_plunge_velocity_step
// (tbar, delta) at the first step boundary at or after tbar (the paper's -0.01 b omega_alpha step is
// delta_xi_rate = -0.01). The flow's history (lag states, flow field) is kept across the jump.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/case/case.hpp"
#include "engine/core/progress.hpp"
#include "engine/simulation/run_outputs.hpp"
#include "engine/simulation/run_result.hpp"
#include "engine/structure/section_dynamics.hpp"
#include "engine/structure/section_state.hpp"
#include "engine/structure/typical_section.hpp"

namespace flutterlab::flow {
struct FlowSnapshot;
struct SteadyResult;
}  // namespace flutterlab::flow

namespace flutterlab::simulation {

/// What moves the air around the section. An aerodynamic model advances the flow AND the section
/// together over a step, because the coupling is inside the step: Theodorsen's apparent mass puts
/// q'' into the loads (solved monolithically), and the paper's Euler scheme advances the structure
/// (Eq. 9) with the same Runge-Kutta stages as the flow (or within each dual-time sub-iteration).
/// An Euler model holds the flow solver and a structure::SectionDynamics. Explicit scheme: in the
/// solver's per-stage callback it turns the stage's loads into SectionDynamics::generalized_load,
/// advances the section with SectionDynamics::rk_stage(start, previous_stage, load, alpha_k dtau)
/// and hands the new pose (and its velocities) back to the mesh. Dual time: in the per-sub-iteration
/// callback it calls SectionDynamics::bdf2_step(now, previous, load, dtau) with the latest loads
/// (strongly coupled), accepting the last one at the end of the physical step. A driven flap's
/// FlapTrajectory gives the flap's motion at each stage time. The loop below does not know which
/// model it drives.
class AerodynamicModel {
 public:
  virtual ~AerodynamicModel() = default;
  /// The word of the case document: "theodorsen", "euler", "euler_rom", "none" (wind off).
  virtual std::string_view name() const = 0;
  /// The structure it advances (parameters, Ubar, free or driven flap).
  virtual const structure::SectionDynamics& section() const = 0;
  /// The step the model wants, in tau (stability, accuracy, output resolution).
  virtual double preferred_dtau() const = 0;
  /// Starts at `state` with a flow that has no history (wake lag states zero; steady flow).
  virtual void initialize(const structure::SectionState& state) = 0;
  /// Advances flow and section by dtau. Driven flap: its trajectory over the step; else null.
  virtual void step(double dtau, const structure::FlapTrajectory* flap) = 0;
  /// An impulsive change of the section's velocities q' (the flow's state is kept).
  virtual void set_section_rates(const Eigen::Vector3d& q_rate) = 0;
  /// The section's motion now: q, q', q''.
  virtual const structure::SectionState& section_state() const = 0;
  /// Aerodynamic coefficients now (Ch before the hinge correction delta_n).
  virtual structure::AeroCoefficients loads() const = 0;
  /// Shock positions x / c (body frame) on the upper and lower surface now, NaN where there is none;
  /// false for models without a flow field (Theodorsen, wind off).
  virtual bool shock_positions(double& upper, double& lower) const {
    (void)upper, (void)lower;
    return false;
  }
  /// The model's iterative convergence so far, or the reduced-order model it used, and their notes
  /// (Euler dual time: inner_convergence.hpp); nothing for models without either.
  virtual void record_convergence(ModelReport& report, std::vector<std::string>& notes) const {
    (void)report, (void)notes;
  }
  /// The surface pressure now, from the trailing edge round the lower surface and back (x / c, Cp,
  /// upper or lower) in the body frame; empty for models without a flow field.
  virtual std::vector<SurfacePressurePoint> surface_pressure() const { return {}; }
  /// The flow field now; none for models without one.
  virtual std::optional<FlowField> flow_field() const { return std::nullopt; }
};

/// Steps per tbar of the Theodorsen and wind-off models (their preferred_dtau is 2 pi / this): the
/// update is exact for any step; this resolves the histories and the sensor.
inline constexpr int linear_model_steps_per_tbar = 100;
/// Theodorsen's aerodynamics in time: R. T. Jones' two-lag finite-state form, advanced exactly
/// (matrix exponential) over each step (engine/linear_aero/wagner_finite_state.hpp).
std::unique_ptr<AerodynamicModel> make_theodorsen_model(const structure::SectionParameters& s, double ubar,
                                                        structure::FlapMode flap);
/// No air (the structure alone): for energy and natural-frequency checks.
std::unique_ptr<AerodynamicModel> make_wind_off_model(const structure::SectionParameters& s,
                                                      structure::FlapMode flap);
/// The steady Euler start of a family of cases that differ only in speed.ubar, the controller and
/// the actuator (the trials of one flutter search, the runs of a suppression map): the first Euler
/// model made with it solves the start and keeps it here, the others start from it when their
/// initial pose (xi, alpha, beta) is the same. The steady flow depends on none of these, so this
/// only saves the steady solves.
struct ObtainedRom;
struct SolvedSteadyStart;  // the flow and how far its steady solve went (euler_setup.hpp)
struct SteadyStartCache {
  std::shared_ptr<const SolvedSteadyStart> flow;
  std::shared_ptr<const ObtainedRom> rom;  // euler_rom: the family's reduced-order model (aero_rom_run.hpp)
};

/// The model the case asks for (flow.aero_model). Euler (engine/simulation/euler_aero_model.hpp)
/// solves its steady start here (or takes it from `start`), checking `control` for cancellation.
std::unique_ptr<AerodynamicModel> make_aerodynamic_model(const Case& c, structure::FlapMode flap,
                                                         const RunControl& control = {},
                                                         SteadyStartCache* start = nullptr);

/// The flap of a free response (kinds response, flutter, flutter_sweep): free, or driven and held
/// at its initial angle when structure.flap is "locked" (the 2-DOF plunge-pitch section).
structure::FlapMode response_flap_mode(const Case& c);
/// The case's initial disturbance (initial.*) as a section state, radians.
structure::SectionState initial_state(const Case& c);
/// |alpha| at which a closed loop (either aerodynamic model) or an Euler response stops when
/// timeline.stop_alpha_deg is 0 (deg): far beyond what a controller could recover, and near where the
/// inviscid flow about the pitching section fails (about 13-14 deg at M 0.85). A Theodorsen closed loop
/// that has lost the flutter would otherwise grow to thousands of degrees, far outside the small
/// motions the linear model describes.
inline constexpr double default_stop_alpha_deg = 15.0;
/// Which run asks for its stop angle (stop_alpha_rad).
enum class StoppingRun { response, closed_loop };
/// The run's CoupledRunOptions::stop_alpha_rad: timeline.stop_alpha_deg, or when that is 0
/// default_stop_alpha_deg for every closed loop and for Euler responses. A Theodorsen response runs to
/// timeline.tbar_end (its growth rate is the answer; the linear model has no amplitude limit).
double stop_alpha_rad(const Case& c, StoppingRun run);
/// The paper's accelerometer scaling: an acceleration d2(z/b)/d(tau)2 times 100 c gamma / a_inf^2
/// is 200 gamma (M / Ubar)^2 times it (b omega_alpha = M a_inf / Ubar).
double paper_accelerometer_scale(double mach, double ubar);

/// Steps between the rows of a history of `steps` steps kept to `max_rows` rows: k = ceil(steps /
/// max_rows), at least 1 (CoupledRunOptions::max_history_rows; kind forced keeps the same rule).
inline long history_record_stride(double steps, long max_rows) {
  return std::max(1L, static_cast<long>(std::ceil(steps / static_cast<double>(std::max(1L, max_rows)))));
}

struct CoupledRunOptions {
  double tbar_end = 30.0;        // is_finished() once tbar reaches this
  double dtau = 0.0;             // time step in tau; 0 = the model's preferred step
  double sensor_x_over_c = 0.5;  // accelerometer station, fraction of chord from the leading edge
  bool record_history = true;
  // The history in memory: one row a step up to this many rows over the run (tbar_end); beyond it
  // every k-th step, k = ceil(steps / max_history_rows), the first and the last always
  // (TimeHistory::step_stride says k). A row is 10 doubles, 80 bytes, and an Euler run's shocks row
  // about as much again (3 doubles in a vector of its own): a million rows, about 160 MB, is 8,300
  // tbar at 120 steps per tbar, 370 tbar of the explicit scheme at its 2,720 on the coarse mesh.
  long max_history_rows = 1'000'000;
  double stop_alpha_rad = 0.0;  // > 0: is_finished() once |alpha| exceeds this (a response that has grown)
  double surface_every_tbar = 0.0;  // > 0: the table "surface_history" of Cp(x/c) every this many tbar
  std::vector<double> field_snapshots_tbar;  // flow fields at the first step at or after each instant
  // With stop_alpha_rad > 0, a step that fails once |alpha| has passed half of it also ends the run,
  // at the last step that succeeded: a response that has grown that far has answered (it is unstable,
  // the loop has lost it). Failing means a DivergenceError of the flow or of the sample hook (the
  // controller), or a state that stopped being numbers (below). Below half of it, or without a stop
  // angle, the run throws DivergenceError saying what failed and at which tbar.
};

/// The loop. Not copyable; owns its aerodynamic model.
class CoupledRun {
 public:
  using SensorReadout = std::function<double(double acceleration, double tau)>;
  using SampleHook = std::function<void(CoupledRun& run, long sample_index)>;
  using FlapDrive = std::function<structure::FlapMotion(double tau, double dtau, double beta_command)>;

  CoupledRun(std::unique_ptr<AerodynamicModel> model, const CoupledRunOptions& options);

  // --- hooks (set before initialize) ---
  void set_sensor_readout(SensorReadout readout);
  /// period in tau (e.g. 0.4 pi); fixes the time step to period / ceil(period / dtau).
  void set_sample_hook(double period_tau, SampleHook hook);
  void set_flap_drive(FlapDrive drive);

  // --- the verbs ---
  /// Starts at `state` (driven flap: q(2), q_rate(2), q_accel(2) are the flap's) at tau = 0.
  void initialize(const structure::SectionState& state);
  /// One time step (sample hook first when tau is a sample instant, then the drive, then the model).
  /// After it the section's q, q', q'', the loads, the flap command and the sensor output are finite:
  /// where one is not (NaN or inf), the step throws DivergenceError naming it and the tbar, or ends the
  /// run by the rule of CoupledRunOptions::stop_alpha_rad.
  void step();
  /// Steps until tbar (the end of the step that reaches it), checking cancellation every step.
  void advance_to(double tbar, const RunControl& control = {});
  void advance_to_end(const RunControl& control = {}) { advance_to(options_.tbar_end, control); }
  /// tbar_end reached, |alpha| beyond CoupledRunOptions::stop_alpha_rad (see stopped_by_amplitude),
  /// or a step failed beyond half of it (stopped_by_divergence).
  bool is_finished() const;
  bool stopped_by_amplitude() const;
  bool stopped_by_divergence() const { return !divergence_.empty(); }
  /// Whether the run stopped by amplitude or by divergence, and a note saying where if it did.
  RunStop record_amplitude_stop(std::vector<std::string>& notes) const;

  // --- actions from outside ---
  void set_flap_command(double beta_command_rad) { beta_command_ = beta_command_rad; }
  void apply_plunge_velocity_step(double delta_xi_rate);
  void schedule_plunge_velocity_step(double tbar, double delta_xi_rate);

  // --- what can be read ---
  double tau() const { return tau_; }
  double tbar() const;
  double dtau() const { return dtau_; }
  long n_steps() const { return n_steps_; }
  const structure::SectionState& state() const { return model_->section_state(); }
  /// Aerodynamic coefficients with the hinge correction applied to ch (delta_n Ch): what loads the
  /// flap and what the power uses.
  structure::AeroCoefficients loads() const;
  /// Vertical acceleration d2(z/b)/d(tau)2 of the sensor station, positive down.
  double station_acceleration() const;
  /// The sensor readout's last value (the acceleration itself without a readout).
  double sensor() const { return sensor_; }
  double flap_command() const { return beta_command_; }
  const AerodynamicModel& model() const { return *model_; }
  const TimeHistory& history() const { return history_; }
  TimeHistory take_history() { return std::move(history_); }
  /// With a model that has shocks (Euler): the table "shocks" (tbar, upper_x_over_c,
  /// lower_x_over_c) at the history's instants; empty otherwise.
  const ResultTable& shocks() const { return shocks_; }
  /// With options surface_every_tbar and a model with a flow field: the table "surface_history"
  /// (tbar, x_over_c, cp, upper), one block of rows per sampled instant; empty otherwise.
  const ResultTable& surface_history() const { return surface_history_; }
  /// The flow fields at options field_snapshots_tbar (those the run reached).
  std::vector<FieldSnapshot> take_snapshots() { return std::move(snapshots_); }

 private:
  enum class DivergenceSource { flow, controller, state };
  void record();
  void centre_last_power(double rate_after);
  void record_flow_pictures();
  void update_sensor();
  /// A step failed: below half the stop angle (or without one) throws DivergenceError, else ends the
  /// run (stopped_by_divergence) keeping the message for the note.
  void end_or_throw_divergence(DivergenceSource source, const std::string& message);
  /// The parts of the model's motion, loads and the flap command that are not finite ("" if none).
  std::string non_finite_motion() const;

  std::unique_ptr<AerodynamicModel> model_;
  CoupledRunOptions options_;
  double dtau_ = 0.0;
  double tau_ = 0.0;
  long n_steps_ = 0;
  long record_stride_ = 1;        // steps between the history's rows (max_history_rows)
  long last_recorded_step_ = -1;  // the step of the history's last row
  double sensor_x_ = 0.0;         // station in semichords from midchord
  SensorReadout readout_;
  SampleHook sample_hook_;
  double sample_period_tau_ = 0.0;
  long steps_per_sample_ = 0;
  long next_sample_ = 0;
  FlapDrive drive_;
  double beta_command_ = 0.0;
  double sensor_ = 0.0;
  struct PendingStep {
    double tau;
    double delta_xi_rate;
  };
  std::vector<PendingStep> pending_;
  TimeHistory history_;
  ResultTable shocks_;
  ResultTable surface_history_;
  double next_surface_tbar_ = 0.0;
  std::vector<FieldSnapshot> snapshots_;
  std::size_t next_snapshot_ = 0;
  bool initialized_ = false;
  double peak_abs_alpha_ = 0.0;  // over the steps taken
  std::string divergence_;       // the failure that ended the run (stopped_by_divergence)
  DivergenceSource divergence_source_ = DivergenceSource::flow;
};

}  // namespace flutterlab::simulation
