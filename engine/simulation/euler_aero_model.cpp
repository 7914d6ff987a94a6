#include "engine/simulation/euler_aero_model.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>

#include "engine/case/case_section.hpp"
#include "engine/core/errors.hpp"
#include "engine/flow/euler_solver.hpp"
#include "engine/simulation/euler_setup.hpp"
#include "engine/simulation/inner_convergence.hpp"

namespace flutterlab::simulation {
namespace {

using structure::FlapMode;
using structure::SectionState;

class EulerAeroModel final : public AerodynamicModel {
 public:
  EulerAeroModel(const Case& c, FlapMode flap, const RunControl& control, SteadyStartCache* start)
      : section_(section_parameters(c), c.speed.ubar, flap),
        solver_(geometry::Airfoil::from_name(c.airfoil.name), euler_mesh_options(c),
                euler_solver_options(c, 0.5 * (1.0 + c.structure.a_h), control)),
        control_(control),
        dual_(c.numerics.scheme == TimeScheme::dual_time),
        steps_per_tbar_(c.numerics.steps_per_tbar),
        inner_(euler_inner_iterations(c)),
        tally_(inner_),
        // dt (c / a_inf) = dtau / omega_alpha, omega_alpha = 2 M / Ubar.
        t_per_tau_(c.speed.ubar / (2.0 * c.flow.mach)),
        mach_(c.flow.mach) {
    if (!(c.flow.mach > 0.0)) throw InvalidInput("flow.mach", "the Euler coupling needs a Mach number > 0");
    if (!(c.speed.ubar > 0.0))
      throw InvalidInput("speed.ubar", "the Euler coupling needs a reduced speed > 0");
    steady_ = euler_steady_controls(c, 6.0);
    const mesh::SectionPose pose = pose_of(initial_state(c));
    const SolvedSteadyStart* shared = start ? start->flow.get() : nullptr;
    if (shared && mesh::same_position(shared->flow.pose, pose)) {
      solver_.restore(shared->flow);
      start_convergence_ = shared->convergence;
      remember_start(pose);
    } else {
      solve_start(pose);
      if (start)
        start->flow = std::make_shared<const SolvedSteadyStart>(
            SolvedSteadyStart{solver_.snapshot(), start_convergence_});
    }
  }

  std::string_view name() const override { return "euler"; }
  const structure::SectionDynamics& section() const override { return section_; }

  double preferred_dtau() const override {
    return euler_preferred_dtau(dual_, steps_per_tbar_, stable_dtau_);
  }

  void initialize(const SectionState& state) override {
    const mesh::SectionPose pose = pose_of(state);
    if (mesh::same_position(pose, start_pose_)) {
      solver_.set_pose(start_pose_);  // also forgets the dual-time history
      solver_.state() = start_flow_;
    } else {
      solve_start(pose);
    }
    state_ = state;
    previous_ = state;
    previous2_ = state;
    steps_ = 0;
    flap_now_ = {state.q(2), section_.flap_mode() == FlapMode::spring_driven ? 0.0 : state.q_rate(2), 0.0};
    loads_ = coefficients(solver_.loads());
    update_accelerations(section_.flap_mode() != FlapMode::free ? &flap_now_ : nullptr);
  }

  void step(double dtau, const structure::FlapTrajectory* flap) override {
    // A driven flap without a trajectory holds its angle and rate.
    structure::FlapTrajectory held{{flap_now_.beta, flap_now_.beta_rate, 0.0}};
    const structure::FlapTrajectory* trajectory = nullptr;
    if (section_.flap_mode() == FlapMode::driven) {
      trajectory = flap ? flap : &held;
      state_.q(2) = trajectory->start.beta;
      if (trajectory->start.beta_rate != state_.q_rate(2)) flap_rate_jump(trajectory->start);
    } else if (section_.flap_mode() == FlapMode::spring_driven) {
      trajectory = flap ? flap : &held;  // the spring's anchor; the flap moves by its own equation
    }
    if (dual_) {
      step_dual_time(dtau, trajectory);
    } else {
      const int n = euler_explicit_substeps(dtau, stable_dtau_);
      const double h = dtau / n;
      for (int k = 0; k < n; ++k) {
        if (k > 0) control_.check_cancelled();
        step_explicit(k * h, h, trajectory);
      }
    }
    if (trajectory) flap_now_ = trajectory->at(dtau);
    loads_ = coefficients(solver_.loads());
    update_accelerations(trajectory ? &flap_now_ : nullptr);
  }

  void set_section_rates(const Eigen::Vector3d& q_rate) override {
    velocity_jump(q_rate - state_.q_rate);
    update_accelerations(section_.flap_mode() != FlapMode::free ? &flap_now_ : nullptr);
  }

  const SectionState& section_state() const override { return state_; }
  structure::AeroCoefficients loads() const override { return loads_; }
  void record_convergence(ModelReport& report, std::vector<std::string>& notes) const override {
    tally_.record(report.inner, notes);
    if (auto note = steady_restart_note(start_convergence_, "the steady start")) notes.push_back(*note);
    if (auto note = steady_start_shortfall_note(start_convergence_)) notes.push_back(*note);
  }
  bool shock_positions(double& upper, double& lower) const override {
    const flow::ShockPositions s = flow::find_shocks(solver_.surface(), mach_);
    upper = s.upper;
    lower = s.lower;
    return true;
  }
  std::vector<SurfacePressurePoint> surface_pressure() const override {
    std::vector<SurfacePressurePoint> out;
    for (const flow::SurfacePoint& p : solver_.surface()) out.push_back({p.x_over_c, p.cp, p.upper});
    return out;
  }
  std::optional<FlowField> flow_field() const override { return simulation::flow_field(solver_, mach_); }

 private:
  static flow::SteadyResult converged_start() {
    flow::SteadyResult s;
    s.converged = true;
    return s;
  }
  static structure::AeroCoefficients coefficients(const flow::SectionLoads& l) {
    return {l.cl, l.cm_ea, l.ch};
  }

  mesh::SectionPose pose_of(const SectionState& s) const {
    mesh::SectionPose p;
    p.xi = s.q(0);
    p.alpha = s.q(1);
    p.beta = s.q(2);
    p.xi_rate = s.q_rate(0) / t_per_tau_;  // d/dt in c / a_inf
    p.alpha_rate = s.q_rate(1) / t_per_tau_;
    p.beta_rate = s.q_rate(2) / t_per_tau_;
    return p;
  }

  void solve_start(const mesh::SectionPose& pose) {
    solver_.set_uniform_flow();
    solver_.set_pose(pose);
    // The steady start is named as such and held at the run's beginning (its fraction is the run's 0).
    start_convergence_ = solver_.solve_steady(steady_, control_.part(0.0, 0.0, "steady start", false));
    remember_start(pose);
  }
  void remember_start(const mesh::SectionPose& pose) {
    start_pose_ = pose;
    start_flow_ = solver_.state();
    stable_dtau_ = solver_.explicit_time_step() / t_per_tau_;
  }

  void update_accelerations(const structure::FlapMotion* flap) {
    state_.q_accel = section_.accelerations(state_, section_.generalized_load(loads_), flap);
  }

  // An impulsive change of the velocities: the BDF's previous levels are shifted as if the new
  // velocity had held over the last steps (q^{n-k} -= k dtau delta, q'^{n-k} += delta), so the
  // jump enters neither the next step's q'' nor its displacement.
  void velocity_jump(const Eigen::Vector3d& delta) {
    state_.q_rate += delta;
    previous_.q_rate += delta;
    previous_.q -= last_dtau_ * delta;
    previous2_.q_rate += delta;
    previous2_.q -= 2.0 * last_dtau_ * delta;
  }

  // A driven flap's rate jump: the free coordinates' generalized momentum rows of M q' stay
  // continuous, M_ff dq'_f + M_fb dbeta' = 0.
  void flap_rate_jump(const structure::FlapMotion& start) {
    const Mat3& M = section_.M();
    Eigen::Vector3d delta;
    delta(2) = start.beta_rate - state_.q_rate(2);
    delta.head<2>() = -M.topLeftCorner<2, 2>().inverse() * (M.topRightCorner<2, 1>() * delta(2));
    velocity_jump(delta);
  }

  void step_explicit(double s0, double h, const structure::FlapTrajectory* flap) {
    const SectionState start = state_;
    SectionState stage = state_;
    solver_.step_explicit(h * t_per_tau_, [&](const flow::StageInfo& info) {
      const double c = info.alpha * h;
      const Eigen::Vector3d load = section_.generalized_load(coefficients(info.loads));
      if (flap) {
        const structure::FlapMotion at = flap->at(s0 + c);
        stage = section_.rk_stage(start, stage, load, c, &at);
      } else {
        stage = section_.rk_stage(start, stage, load, c);
      }
      return pose_of(stage);
    });
    state_ = stage;  // the last stage (alpha = 1) is the new level; q'' is set from the new loads
  }

  void step_dual_time(double dtau, const structure::FlapTrajectory* flap) {
    const structure::FlapMotion at_new = flap ? flap->at(dtau) : structure::FlapMotion{};
    const structure::FlapMotion* flap_new = flap ? &at_new : nullptr;
    // Re-measure the flow's per-sub-iteration response at the first (BDF1) and second (BDF2) step
    // and once per tbar after that.
    if (steps_ < 2 || steps_ % std::max(1, steps_per_tbar_) == 0)
      predictor_.J = subiteration_load_response(dtau);
    ++steps_;
    SectionState next = state_;  // the estimate of the new level; before the first sub-iteration, q_n
    structure::LoadPredictor predictor = predictor_;
    const int order = solver_.next_dual_time_order();  // BDF1, BDF2, then numerics.time_order
    tally_.add(solver_.step_dual_time(dtau * t_per_tau_, inner_, [&](const flow::SubiterationInfo& info) {
      const Eigen::Vector3d load = section_.generalized_load(coefficients(info.loads));
      predictor.q_about = iterate_coordinates(info.origin, state_, previous_, next);
      // The structure takes the flow's order at this step.
      next = order >= 3 ? section_.bdf3_step(state_, previous_, previous2_, load, dtau, flap_new, &predictor)
             : order == 2
                 ? section_.bdf2_step(state_, previous_, load, dtau, flap_new, &predictor)
                 : section_.bdf2_step(state_, state_, load, 1.5 * dtau, flap_new, &predictor);  // BDF1
      return pose_of(next);
    }));
    previous2_ = previous_;
    previous_ = state_;
    state_ = next;
    last_dtau_ = dtau;
  }

  // dQ/dq of the loads after one pseudo-time sub-iteration toward a perturbed pose (finite
  // differences of EulerSolver::trial_subiteration about the current pose). Plain Gauss-Seidel
  // sub-iterations converge only while this response times the structure's compliance over a step,
  // (4 dtau^2 / 9) M^-1, stays below one; the light flap of the paper's sections (r_beta^2 = 0.0036)
  // exceeds it at M 0.3 from Ubar ~2.7 (a flap angle that flips sign and grows every sub-iteration).
  // In the structure's BDF2 solve this response is the predictor's J (a Newton-like step with the
  // measured Jacobian); at convergence the predictor changes nothing.
  Mat3 subiteration_load_response(double dtau) {
    const double dt = dtau * t_per_tau_, h = 1e-4;
    const mesh::SectionPose base = pose_of(state_);
    const Eigen::Vector3d q0 = section_.generalized_load(coefficients(solver_.trial_subiteration(dt, base)));
    Mat3 J;
    for (int j = 0; j < 3; ++j) {
      mesh::SectionPose p = base;
      (j == 0 ? p.xi : j == 1 ? p.alpha : p.beta) += h;
      J.col(j) = (section_.generalized_load(coefficients(solver_.trial_subiteration(dt, p))) - q0) / h;
    }
    return J;
  }

  structure::SectionDynamics section_;
  flow::EulerSolver solver_;
  RunControl control_;
  bool dual_;
  int steps_per_tbar_;
  flow::InnerIterations inner_;
  InnerConvergenceTally tally_;
  double t_per_tau_;
  double mach_;
  flow::SteadyControls steady_;
  mesh::SectionPose start_pose_;
  std::vector<flow::Conserved> start_flow_;
  // Of the start's steady solve (initialize's, if it solved again); a start taken from elsewhere
  // without one counts as converged.
  flow::SteadyResult start_convergence_ = converged_start();
  double stable_dtau_ = 0.0;

  SectionState state_, previous_, previous2_;  // the levels n, n-1 and (BDF3) n-2
  double last_dtau_ = 0.0;
  structure::FlapMotion flap_now_;
  structure::AeroCoefficients loads_;
  structure::LoadPredictor predictor_;
  long steps_ = 0;  // dual-time steps since initialize
};

}  // namespace

Eigen::Vector3d iterate_coordinates(flow::IterateOrigin origin, const structure::SectionState& now,
                                    const structure::SectionState& previous,
                                    const structure::SectionState& last) {
  switch (origin) {
    case flow::IterateOrigin::previous_level:
      return now.q;
    case flow::IterateOrigin::extrapolation:
      return 2.0 * now.q - previous.q;
    case flow::IterateOrigin::iterated:
      break;
  }
  return last.q;
}

double euler_preferred_dtau(bool dual_time, int steps_per_tbar, double stable_dtau) {
  if (dual_time) return 2.0 * pi / std::max(1, steps_per_tbar);
  // A whole number of explicit steps per tbar, none above the stable step.
  return 2.0 * pi / std::ceil(2.0 * pi / stable_dtau - 1e-9);
}

int euler_explicit_substeps(double dtau, double stable_dtau) {
  return std::max(1, static_cast<int>(std::ceil(dtau / stable_dtau - 1e-9)));
}

std::unique_ptr<AerodynamicModel> make_euler_model(const Case& c, FlapMode flap, const RunControl& control,
                                                   SteadyStartCache* start) {
  return std::make_unique<EulerAeroModel>(c, flap, control, start);
}

}  // namespace flutterlab::simulation
