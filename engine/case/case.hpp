#pragma once
// The case document (docs/design.md 5) as plain structs: one run of any kind.
//
// Every field has a default here; the field table in case_fields.hpp names each one with its unit,
// range and description, and is the single source for parsing (server/json/case_json), validation
// (validate.hpp), documentation (`flutterlab fields`, GET /v1/case-fields, api_spec) and the web form.
// Angles are in degrees in the document; the numerics convert to radians.
// Time in the document is tbar = omega_alpha t / (2 pi) unless a name says otherwise (`_tau`).
#include <string>
#include <vector>

#include "engine/flow/multigrid_options.hpp"

namespace flutterlab::simulation {

enum class CaseKind {
  steady,
  forced,
  response,
  flutter,
  flutter_sweep,
  closed_loop,
  suppression_map,
  aero_rom
};
enum class AeroModel { euler, theodorsen, euler_rom };
enum class TimeScheme { explicit_rk, dual_time };         // words: "explicit", "dual_time"
enum class FlapCondition { free, locked };                // structure.flap
enum class ActuatorDrive { angle, spring };               // actuator.drive
enum class EstimatorInput { command, flap_angle };        // controller.estimator_input
enum class SubiterationStart { previous, extrapolated };  // numerics.subiteration_start

struct AirfoilSpec {
  std::string name = "NACA0012";  // NACA 4-digit ("NACA0012", "NACA2412") or "NACA64A006", "NACA64A010"
};

struct MeshSpec {
  std::string preset = "paper";           // coarse (64 x 16), paper (128 x 32), fine (256 x 64)
  int ni = 0;                             // points around; 0 = from the preset
  int nj = 0;                             // rings out to the far field; 0 = from the preset
  double farfield_chords = 25.0;          // radius of the far-field boundary, chords
  double trailing_edge_fan_chords = 0.0;  // mesh lines fanned out behind the trailing edge (o_mesh.hpp)
};

struct FlowSpec {
  double mach = 0.8;
  double alpha_deg = 0.0;  // incidence of the freestream, deg
  AeroModel aero_model = AeroModel::euler;
};

/// Solver numerics (Euler path).
struct NumericsSpec {
  TimeScheme scheme = TimeScheme::dual_time;  // unsteady scheme
  double cfl = 0.0;           // steady / pseudo-time Courant number of the RK5 stepping (0: automatic)
  double cfl_explicit = 5.0;  // explicit time-accurate RK5 stepping
  int max_iterations = 8000;  // steady runs: iteration cap
  double residual_drop_orders = 8.0;  // steady runs: stop when the density residual fell this much
  double k2 = 0.5;                    // JST 2nd-difference coefficient
  double k4 = 1.0 / 32.0;             // JST 4th-difference coefficient
  int steps_per_tbar = 40;            // dual time: physical steps per tbar
  int time_order = 2;                 // dual time: BDF order in physical time (2 or 3)
  int min_steps_per_cycle = 36;  // dual time, kinds response and flutter: steps per cycle of the response
  int subiterations = 50;        // dual time: most pseudo-time iterations per physical step
  double subiteration_drop_orders =
      2.0;  // dual time: iterate until the residual fell this much (0: always `subiterations`)
  int multigrid_levels = 4;  // grid levels of the steady and pseudo-time iterations (1: single grid)
  flow::MultigridCycle multigrid_cycle = flow::MultigridCycle::w;
  int subiteration_multigrid_levels = 2;  // dual time: levels of the cycles from the extrapolation (0: all)
  SubiterationStart subiteration_start = SubiterationStart::extrapolated;  // dual time: first iterate
  int threads = 0;  // threads of one run (0: what the runner gives, 1: serial); never changes the result
};

/// The typical section (paper Eqs. 1-13); lengths in semichords b from midchord.
struct StructureSpec {
  double a_h = -0.2;
  double x_alpha = 0.2;
  double r_alpha = 0.5385;
  double omega_h_over_omega_alpha = 0.3434;
  double mu = 60.0;
  double x_beta = 0.008;
  double r_beta = 0.06;
  double omega_beta_over_omega_alpha = 1.5;
  double c_beta = 0.5;            // hinge at 75 % chord
  double hinge_correction = 1.0;  // delta_n, scales Ch where it enters the structure and the power
  double damping_ratio = 0.0;     // modal viscous damping of each uncoupled mode
  FlapCondition flap =
      FlapCondition::free;  // response / flutter: free (3 DOF) or locked at its initial angle (2 DOF)
};

struct SpeedSpec {
  double ubar = 3.0;  // V / (b omega_alpha)
};

/// Prescribed motion for kind `forced`: x(t) = mean + amplitude sin(k s), s = V t / b.
struct MotionSpec {
  double pitch_mean_deg = 0.0;
  double pitch_amplitude_deg = 0.0;
  double pitch_axis_x_over_c = 0.25;  // pitch axis for the forced motion, fraction of chord
  double plunge_amplitude = 0.0;      // h / b
  double flap_mean_deg = 0.0;
  double flap_amplitude_deg = 0.0;
  double reduced_frequency = 0.1;  // k = omega b / V
  double cycles = 3.0;
};

/// Initial disturbance for kind `response` (and the structure's start in other kinds).
struct InitialSpec {
  double xi = 0.0;  // h / b
  double alpha_deg = 0.0;
  double beta_deg = 0.0;
  double xi_rate = 0.0;         // d(xi)/d(tau)
  double alpha_rate_deg = 0.0;  // d(alpha)/d(tau), deg
  double beta_rate_deg = 0.0;
};
/// Every initial field zero: a free response from this state has no motion to measure (the Euler
/// flow's round-off aside).
inline bool at_rest(const InitialSpec& i) {
  return i.xi == 0.0 && i.alpha_deg == 0.0 && i.beta_deg == 0.0 && i.xi_rate == 0.0 &&
         i.alpha_rate_deg == 0.0 && i.beta_rate_deg == 0.0;
}

/// Flap actuator (paper, "Active Control Studies"): first order + rate limit + position limit.
struct ActuatorSpec {
  double beta_max_deg = 2.0;
  double rate_deg_per_tbar =
      9.37;  // paper: 1 deg per (c sqrt(gamma) / a_inf) = pi Ubar / (M sqrt(gamma)) deg/tbar
  double time_constant_tau = 0.0;              // first-order lag; 0 = pure rate-limited slew
  ActuatorDrive drive = ActuatorDrive::angle;  // angle: prescribes beta; spring: anchors the hinge spring
};

/// Accelerometer and its anti-aliasing filter (paper: 10th-order sine Butterworth).
struct SensorSpec {
  double x_over_c = 0.5;                    // accelerometer station, fraction of chord
  double output_scale = 100.0;              // y = output_scale * gamma * (acceleration in a_inf^2 / c)
  int filter_order = 10;                    // 0 = no filter
  double filter_cutoff_over_nyquist = 1.0;  // cutoff / (pi / Te): anti-aliasing for the sampler
  int filter_steps_per_sample = 8;          // the digital filter runs this many times per Te
};

/// The adaptive controller (paper Eqs. 15-25) and the parameters the paper leaves to its Ref. 13.
struct ControllerSpec {
  double sample_period_tau = 1.2566370614359172;  // Te omega_alpha (paper: 0.4 pi)
  int learning_samples = 24;
  double learning_amplitude_deg = 0.8;  // random flap command during learning, uniform in +-this
  int arma_order_m = 4;                 // M: 2M AR + 2M MA coefficients
  double forgetting_factor = 0.98;      // lambda of Eq. (21)
  double initial_covariance = 1.0e6;    // V_0 = this * I
  double covariance_limit = 1.0e8;      // cap on the U-D factor d_j (anti wind-up); 0 = none
  double r_w = 0.01;                    // input weight, rad^-2 (Q = I)
  int delay_samples = 1;                // computational delay
  long long seed = 1;                   // of the learning period's random command
  EstimatorInput estimator_input = EstimatorInput::command;  // what the ARMA regressor takes as beta_k
};

/// Kind closed_loop: learning, engaged, the perturbation and the answer to it.
struct TimelineSpec {
  double tbar_end = 30.0;
  int perturbation_after_samples = 48;  // engaged samples before the perturbation
  double perturbation_xi_rate = -0.01;  // step in d(xi)/d(tau) = plunge velocity / (b omega_alpha)
  double power_at_tbar = 21.0;          // also report the power coefficient at this instant
  double stop_alpha_deg =
      0.0;  // kinds response, closed_loop: stop once |alpha| exceeds this (0: see case_fields)
};

/// Kind suppression_map: the grid (empty rate list = the actuator's rate).
struct MapSpec {
  std::vector<double> beta_max_deg = {1.0, 2.0, 3.0, 4.0};
  std::vector<double> sample_period_tau = {1.2566370614359172, 2.5132741228718345};
  std::vector<double> rate_deg_per_tbar;
  AeroModel aero_model = AeroModel::theodorsen;  // the map's runs (Euler: about a minute per point)
  int seeds = 1;  // learning seeds per point (controller.seed, +1, ...): the outcome depends on the learning
  int verify_points =
      0;  // with aero_model euler_rom: also run the best and worst points with full Euler (0 or 2)
};

/// The reduced-order model of the Euler loads (flow.aero_model euler_rom, kind aero_rom;
/// docs/engine.md "Reduced-order aerodynamics"): identified from pulse responses of the dual-time
/// Euler solver at the case's flight condition.
struct RomSpec {
  double amplitude_deg = 0.05;  // pulse of pitch and flap (plunge: the same number in rad as h / b)
  int steps_per_chord = 10;     // identification time steps per chord of travel: dt = 1 / (M this) c / a_inf
  double chords = 40.0;         // length of each pulse response, chords of travel
  double inner_drop_orders = 4.0;  // each step's pseudo-time iterations: residual drop
  int inner_max = 80;              // ... and their cap
  double tail_drop_orders =
      8.0;             // ... or until it is this far below the run's largest first residual (0: off)
  int max_order = 60;  // most states of the model
  double singular_value_tolerance = 1e-7;  // keep Hankel singular values above this times the largest
  double validation_amplitude_deg =
      0.5;  // the combined excitation the model is checked against (its checked range)
  double range_factor =
      2.0;  // a run whose pitch or flap exceeds this many times the checked range gets a note
};

struct SweepSpec {
  std::vector<double> mach;  // flutter_sweep: Mach numbers
};

struct OutputSpec {
  int history_stride = 1;                    // keep every n-th step in the histories
  double surface_every_tbar = 0.5;           // Euler time-marching runs: Cp(x/c) every this many tbar; 0 none
  std::vector<double> field_snapshots_tbar;  // Euler time-marching runs: flow fields at these instants
};

struct Case {
  CaseKind kind = CaseKind::steady;
  AirfoilSpec airfoil;
  MeshSpec mesh;
  FlowSpec flow;
  NumericsSpec numerics;
  StructureSpec structure;
  SpeedSpec speed;
  MotionSpec motion;
  InitialSpec initial;
  ActuatorSpec actuator;
  SensorSpec sensor;
  ControllerSpec controller;
  TimelineSpec timeline;
  MapSpec map;
  SweepSpec sweep;
  RomSpec rom;
  OutputSpec output;
};

}  // namespace flutterlab::simulation
