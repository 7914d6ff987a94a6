#include "engine/simulation/coupled_run.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/case/case_section.hpp"
#include "engine/core/errors.hpp"
#include "engine/linear_aero/wagner_finite_state.hpp"
#include "engine/simulation/euler_aero_model.hpp"
#include "engine/simulation/rom_aero_model.hpp"
#include "engine/simulation/table_views.hpp"

namespace flutterlab::simulation {
namespace {

using structure::FlapMode;

/// Theodorsen (Jones finite state) or wind off: both linear, advanced exactly over a step.
class LinearSectionModel final : public AerodynamicModel {
 public:
  LinearSectionModel(const structure::SectionParameters& s, double ubar, FlapMode flap,
                     linear_aero::SectionAero aero)
      : section_(s, ubar, flap), system_(s, ubar, flap, aero), aero_(aero) {}

  std::string_view name() const override {
    return aero_ == linear_aero::SectionAero::jones ? "theodorsen" : "none";
  }
  const structure::SectionDynamics& section() const override { return section_; }
  double preferred_dtau() const override { return 2.0 * pi / linear_model_steps_per_tbar; }
  void initialize(const structure::SectionState& state) override { system_.set_state(state); }
  void step(double dtau, const structure::FlapTrajectory* flap) override { system_.step(dtau, flap); }
  void set_section_rates(const Eigen::Vector3d& q_rate) override { system_.set_rates(q_rate); }
  const structure::SectionState& section_state() const override { return system_.state(); }
  structure::AeroCoefficients loads() const override { return system_.loads(); }

 private:
  structure::SectionDynamics section_;
  linear_aero::JonesSectionSystem system_;
  linear_aero::SectionAero aero_;
};

}  // namespace

std::unique_ptr<AerodynamicModel> make_theodorsen_model(const structure::SectionParameters& s, double ubar,
                                                        FlapMode flap) {
  return std::make_unique<LinearSectionModel>(s, ubar, flap, linear_aero::SectionAero::jones);
}

std::unique_ptr<AerodynamicModel> make_wind_off_model(const structure::SectionParameters& s, FlapMode flap) {
  return std::make_unique<LinearSectionModel>(s, 1.0, flap, linear_aero::SectionAero::none);
}

std::unique_ptr<AerodynamicModel> make_aerodynamic_model(const Case& c, FlapMode flap,
                                                         const RunControl& control, SteadyStartCache* start) {
  switch (c.flow.aero_model) {
    case AeroModel::theodorsen:
      return make_theodorsen_model(section_parameters(c), c.speed.ubar, flap);
    case AeroModel::euler:
      return make_euler_model(c, flap, control, start);
    case AeroModel::euler_rom:
      return make_rom_model(c, flap, family_rom(c, control, start));
  }
  throw InvalidInput("flow.aero_model", "unknown aerodynamic model");
}

structure::FlapMode response_flap_mode(const Case& c) {
  return c.structure.flap == FlapCondition::locked ? FlapMode::driven : FlapMode::free;
}

structure::SectionState initial_state(const Case& c) {
  structure::SectionState s;
  s.q << c.initial.xi, c.initial.alpha_deg * deg_to_rad, c.initial.beta_deg * deg_to_rad;
  s.q_rate << c.initial.xi_rate, c.initial.alpha_rate_deg * deg_to_rad, c.initial.beta_rate_deg * deg_to_rad;
  return s;
}

double stop_alpha_rad(const Case& c, StoppingRun run) {
  const bool default_stop = run == StoppingRun::closed_loop || c.flow.aero_model == AeroModel::euler;
  const double deg = c.timeline.stop_alpha_deg > 0.0 ? c.timeline.stop_alpha_deg
                     : default_stop                  ? default_stop_alpha_deg
                                                     : 0.0;
  return deg * deg_to_rad;
}

double paper_accelerometer_scale(double mach, double ubar) {
  return 200.0 * gamma_air * (mach / ubar) * (mach / ubar);
}

CoupledRun::CoupledRun(std::unique_ptr<AerodynamicModel> model, const CoupledRunOptions& options)
    : model_(std::move(model)), options_(options) {
  if (!model_) throw std::invalid_argument("CoupledRun: no aerodynamic model");
  std::sort(options_.field_snapshots_tbar.begin(), options_.field_snapshots_tbar.end());
  dtau_ = options_.dtau > 0.0 ? options_.dtau : model_->preferred_dtau();
  sensor_x_ = structure::semichord_station(options_.sensor_x_over_c);
}

void CoupledRun::set_sensor_readout(SensorReadout readout) { readout_ = std::move(readout); }

void CoupledRun::set_sample_hook(double period_tau, SampleHook hook) {
  if (!(period_tau > 0.0)) throw std::invalid_argument("CoupledRun: sample period must be > 0");
  if (initialized_) throw std::logic_error("CoupledRun: set the sample hook before initialize()");
  sample_period_tau_ = period_tau;
  sample_hook_ = std::move(hook);
  const double base = options_.dtau > 0.0 ? options_.dtau : model_->preferred_dtau();
  steps_per_sample_ = static_cast<long>(std::ceil(period_tau / base - 1e-9));
  if (steps_per_sample_ < 1) steps_per_sample_ = 1;
  dtau_ = period_tau / static_cast<double>(steps_per_sample_);
}

void CoupledRun::set_flap_drive(FlapDrive drive) {
  if (model_->section().flap_mode() == FlapMode::free)
    throw std::logic_error(
        "CoupledRun: a flap drive needs a model built with FlapMode::driven or spring_driven");
  drive_ = std::move(drive);
}

void CoupledRun::initialize(const structure::SectionState& state) {
  tau_ = 0.0;
  n_steps_ = 0;
  next_sample_ = 0;
  history_ = TimeHistory{};
  shocks_ = ResultTable{};
  surface_history_ = ResultTable{};
  next_surface_tbar_ = 0.0;
  snapshots_.clear();
  next_snapshot_ = 0;
  const double steps = std::ceil(2.0 * pi * options_.tbar_end / dtau_ - 1e-9);
  record_stride_ = history_record_stride(steps, options_.max_history_rows);
  history_.step_stride = static_cast<int>(record_stride_);
  last_recorded_step_ = -1;
  model_->initialize(state);
  initialized_ = true;
  update_sensor();
  record();
}

double CoupledRun::tbar() const { return tau_ / (2.0 * pi); }

bool CoupledRun::stopped_by_amplitude() const {
  return options_.stop_alpha_rad > 0.0 && !stopped_by_divergence() &&
         std::abs(model_->section_state().q(1)) > options_.stop_alpha_rad;
}

RunStop CoupledRun::record_amplitude_stop(std::vector<std::string>& notes) const {
  if (stopped_by_amplitude())
    notes.push_back("the run was stopped at tbar " + std::to_string(tbar()) + ", where |alpha| passed " +
                    std::to_string(options_.stop_alpha_rad * rad_to_deg) + " deg (timeline.stop_alpha_deg)");
  if (stopped_by_divergence()) {
    const char* what = divergence_source_ == DivergenceSource::flow         ? "the flow solution failed"
                       : divergence_source_ == DivergenceSource::controller ? "the controller failed"
                                                                            : "the coupled state failed";
    notes.push_back(
        "the run ends at tbar " + std::to_string(tbar()) + ": after |alpha| had reached " +
        std::to_string(peak_abs_alpha_ * rad_to_deg) + " deg (beyond half of timeline.stop_alpha_deg, " +
        std::to_string(options_.stop_alpha_rad * rad_to_deg) + " deg) " + what + " (" + divergence_ + ")");
  }
  return {stopped_by_amplitude(), stopped_by_divergence()};
}

bool CoupledRun::is_finished() const {
  return tbar() >= options_.tbar_end - 1e-9 * dtau_ || stopped_by_amplitude() || stopped_by_divergence();
}

void CoupledRun::apply_plunge_velocity_step(double delta_xi_rate) {
  Eigen::Vector3d rates = model_->section_state().q_rate;
  rates(0) += delta_xi_rate;
  model_->set_section_rates(rates);
  update_sensor();
}

void CoupledRun::schedule_plunge_velocity_step(double tbar, double delta_xi_rate) {
  pending_.push_back({2.0 * pi * tbar, delta_xi_rate});
}

void CoupledRun::step() {
  if (!initialized_) throw std::logic_error("CoupledRun: initialize() before step()");
  // 1. perturbations due now
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (it->tau <= tau_ + 1e-9 * dtau_) {
      apply_plunge_velocity_step(it->delta_xi_rate);
      it = pending_.erase(it);
    } else {
      ++it;
    }
  }
  // 2. sample: the controller reads the sensor and commands the flap
  if (sample_hook_ && n_steps_ == next_sample_ * steps_per_sample_) {
    try {
      sample_hook_(*this, next_sample_);
    } catch (const DivergenceError& e) {
      end_or_throw_divergence(DivergenceSource::controller, e.what());
      return;
    }
    ++next_sample_;
  }
  // 3. actuate and advance flow and section together
  try {
    if (model_->section().flap_mode() != FlapMode::free && drive_) {
      const structure::FlapTrajectory flap{drive_(tau_, dtau_, beta_command_)};
      centre_last_power(flap.start.beta_rate);
      model_->step(dtau_, &flap);
    } else {
      model_->step(dtau_, nullptr);
    }
  } catch (const DivergenceError& e) {
    end_or_throw_divergence(DivergenceSource::flow, e.what());
    return;
  }
  // 4. what the step produced must be numbers (a linear model that overflowed, a flap command that is
  //    not a number, loads of a flow that failed without noticing)
  if (const std::string bad = non_finite_motion(); !bad.empty()) {
    end_or_throw_divergence(DivergenceSource::state, bad + " became non-finite in the step from tbar " +
                                                         std::to_string(tbar()) + " to " +
                                                         std::to_string((n_steps_ + 1) * dtau_ / (2.0 * pi)));
    return;
  }
  peak_abs_alpha_ = std::max(peak_abs_alpha_, std::abs(model_->section_state().q(1)));
  ++n_steps_;
  tau_ = static_cast<double>(n_steps_) * dtau_;
  update_sensor();
  if (!std::isfinite(sensor_)) {
    const std::string what = "the sensor output became non-finite at tbar " + std::to_string(tbar());
    --n_steps_;  // the run ends (if it does) at the last step that succeeded
    tau_ = static_cast<double>(n_steps_) * dtau_;
    end_or_throw_divergence(DivergenceSource::state, what);
    return;
  }
  if (n_steps_ % record_stride_ == 0 || is_finished()) record();
}

void CoupledRun::end_or_throw_divergence(DivergenceSource source, const std::string& message) {
  if (!(options_.stop_alpha_rad > 0.0 && peak_abs_alpha_ >= 0.5 * options_.stop_alpha_rad)) {
    // The run's error. The flow's own message says where in the flow; this says when in the run.
    if (source == DivergenceSource::state) throw DivergenceError(message);
    throw DivergenceError(message + " (coupled run at tbar " + std::to_string(tbar()) + ")");
  }
  // The run ends at the last step that succeeded: tau and the history (its rows up to there) stay;
  // the model's state is not read again.
  divergence_ = message;
  divergence_source_ = source;
}

std::string CoupledRun::non_finite_motion() const {
  const structure::SectionState& s = model_->section_state();
  const structure::AeroCoefficients a = model_->loads();
  static const char* const names[3][3] = {{"xi", "xi rate", "xi acceleration"},
                                          {"alpha", "alpha rate", "alpha acceleration"},
                                          {"beta", "beta rate", "beta acceleration"}};
  std::string bad;
  auto check = [&](double x, const char* name) {
    if (!std::isfinite(x))
      bad += (bad.empty() ? "" : ", ") + std::string(name) + " (" + std::to_string(x) + ")";
  };
  for (int k = 0; k < 3; ++k) {
    check(s.q(k), names[k][0]);
    check(s.q_rate(k), names[k][1]);
    check(s.q_accel(k), names[k][2]);
  }
  check(a.cl, "cl");
  check(a.cm, "cm");
  check(a.ch, "ch");
  check(beta_command_, "the flap command");
  return bad;
}

void CoupledRun::advance_to(double tbar_target, const RunControl& control) {
  const double tau_target = 2.0 * pi * tbar_target;
  const double total = std::max(tau_target - tau_, dtau_);
  const double tau_start = tau_;
  long since_report = 0;
  double tau_reported = tau_;
  while (tau_ < tau_target - 1e-9 * dtau_ && !stopped_by_amplitude() && !stopped_by_divergence()) {
    control.check_cancelled();
    step();
    // every 500 steps or 1 % of the interval, whichever comes first (Euler steps are slow)
    if (++since_report >= 500 || tau_ - tau_reported >= 0.01 * total) {
      since_report = 0;
      tau_reported = tau_;
      control.report({std::min(1.0, (tau_ - tau_start) / total), "response", tbar(), n_steps_});
    }
  }
}

structure::AeroCoefficients CoupledRun::loads() const {
  structure::AeroCoefficients a = model_->loads();
  a.ch *= model_->section().parameters().hinge_correction;
  return a;
}

double CoupledRun::station_acceleration() const {
  const Eigen::RowVector3d row =
      structure::chord_point_displacement_row(model_->section().parameters(), sensor_x_);
  return row.dot(model_->section_state().q_accel);
}

void CoupledRun::update_sensor() {
  const double a = station_acceleration();
  sensor_ = readout_ ? readout_(a, tau_) : a;
}

// A driven flap's rate can jump at a step boundary (an actuator that starts or stops its slew there):
// the power of that instant takes the mean of the rates on either side, the state's (the step that
// ended) and the drive's (the step that starts). Then the trapezoid of the power over the steps is
// the trapezoid of Ch d(beta) over them, second order; the rate of one side alone makes it a one-sided
// rule, first order in the step (docs/engine.md, "The flap's power").
void CoupledRun::centre_last_power(double rate_after) {
  if (!options_.record_history || last_recorded_step_ != n_steps_ || history_.power_coefficient.empty() ||
      model_->section().flap_mode() != FlapMode::driven)
    return;
  const double rate_before = model_->section_state().q_rate(2);
  history_.power_coefficient.back() = history_.ch.back() * 2.0 * pi * 0.5 * (rate_before + rate_after);
}

void CoupledRun::record() {
  if (!options_.record_history) return;
  last_recorded_step_ = n_steps_;
  const structure::SectionState& s = model_->section_state();
  const structure::AeroCoefficients a = loads();
  history_.tbar.push_back(tbar());
  history_.xi.push_back(s.q(0));
  history_.alpha_deg.push_back(s.q(1) * rad_to_deg);
  history_.beta_deg.push_back(s.q(2) * rad_to_deg);
  history_.beta_cmd_deg.push_back(beta_command_ * rad_to_deg);
  history_.cl.push_back(a.cl);
  history_.cm.push_back(a.cm);
  history_.ch.push_back(a.ch);
  history_.sensor.push_back(sensor_);
  history_.power_coefficient.push_back(a.ch * 2.0 * pi * s.q_rate(2));
  double upper = 0.0, lower = 0.0;
  if (model_->shock_positions(upper, lower)) {
    if (shocks_.rows.empty()) {
      shocks_ = {"shocks", {"tbar", "upper_x_over_c", "lower_x_over_c"}, {}, {}};
      shocks_.views = {
          plot_view("Shock position against time, with the hinge line", axis("tbar", "τ̄ = ω_α t / 2π"),
                    {axis("upper_x_over_c", "upper shock x/c"), axis("lower_x_over_c", "lower shock x/c")})};
      shocks_.views[0].marks = {y_line_mark("hinge", "hinge_x_over_c")};
    }
    shocks_.rows.push_back({tbar(), upper, lower});
  }
  record_flow_pictures();
}

// The surface pressure every options_.surface_every_tbar (the first step at or after each instant) and the
// flow fields at options_.field_snapshots_tbar (the first step at or after).
void CoupledRun::record_flow_pictures() {
  const double t = tbar();
  const double eps = 1e-9 * std::max(1.0, std::abs(t));
  if (options_.surface_every_tbar > 0.0 && t + eps >= next_surface_tbar_) {
    const std::vector<SurfacePressurePoint> surface = model_->surface_pressure();
    if (!surface.empty()) {
      if (surface_history_.rows.empty()) {
        surface_history_ = {"surface_history", {"tbar", "x_over_c", "cp", "upper"}, {}, {}};
        TableView v = surface_cp_view("Surface pressure Cp against x/c, with the hinge line and the shocks");
        v.frame_column = "tbar";
        v.marks = {x_line_mark("hinge", "hinge_x_over_c"),
                   frame_x_line_mark("shock, upper", "shocks", "upper_x_over_c"),
                   frame_x_line_mark("shock, lower", "shocks", "lower_x_over_c")};
        surface_history_.views = {v};
      }
      for (const SurfacePressurePoint& p : surface)
        surface_history_.rows.push_back({t, p.x_over_c, p.cp, p.upper ? 1.0 : 0.0});
    }
    while (next_surface_tbar_ <= t + eps) next_surface_tbar_ += options_.surface_every_tbar;
  }
  const std::vector<double>& at = options_.field_snapshots_tbar;
  while (next_snapshot_ < at.size() && t + eps >= at[next_snapshot_]) {
    if (std::optional<FlowField> f = model_->flow_field()) snapshots_.push_back({t, std::move(*f)});
    ++next_snapshot_;
  }
}

}  // namespace flutterlab::simulation
