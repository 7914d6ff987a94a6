#include "engine/case/case_fields.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/number_text.hpp"
#include "engine/geometry/airfoil.hpp"

namespace flutterlab::simulation {
namespace {

template <class E>
using Words = std::vector<std::pair<std::string_view, E>>;

const Words<CaseKind>& case_kind_words() {
  static const Words<CaseKind> w = {{"steady", CaseKind::steady},
                                    {"forced", CaseKind::forced},
                                    {"response", CaseKind::response},
                                    {"flutter", CaseKind::flutter},
                                    {"flutter_sweep", CaseKind::flutter_sweep},
                                    {"closed_loop", CaseKind::closed_loop},
                                    {"suppression_map", CaseKind::suppression_map},
                                    {"aero_rom", CaseKind::aero_rom}};
  return w;
}
const Words<AeroModel>& aero_model_words() {
  static const Words<AeroModel> w = {{"euler", AeroModel::euler},
                                     {"theodorsen", AeroModel::theodorsen},
                                     {"euler_rom", AeroModel::euler_rom}};
  return w;
}
const Words<FlapCondition>& flap_condition_words() {
  static const Words<FlapCondition> w = {{"free", FlapCondition::free}, {"locked", FlapCondition::locked}};
  return w;
}
const Words<ActuatorDrive>& actuator_drive_words() {
  static const Words<ActuatorDrive> w = {{"angle", ActuatorDrive::angle}, {"spring", ActuatorDrive::spring}};
  return w;
}
const Words<EstimatorInput>& estimator_input_words() {
  static const Words<EstimatorInput> w = {{"command", EstimatorInput::command},
                                          {"flap_angle", EstimatorInput::flap_angle}};
  return w;
}
const Words<flow::MultigridCycle>& multigrid_cycle_words() {
  static const Words<flow::MultigridCycle> w = {{"v", flow::MultigridCycle::v},
                                                {"w", flow::MultigridCycle::w}};
  return w;
}
const Words<SubiterationStart>& subiteration_start_words() {
  static const Words<SubiterationStart> w = {{"previous", SubiterationStart::previous},
                                             {"extrapolated", SubiterationStart::extrapolated}};
  return w;
}
const Words<TimeScheme>& time_scheme_words() {
  static const Words<TimeScheme> w = {{"explicit", TimeScheme::explicit_rk},
                                      {"dual_time", TimeScheme::dual_time}};
  return w;
}

template <class E>
std::string_view word_of(const Words<E>& words, E value) {
  for (const auto& [word, v] : words)
    if (v == value) return word;
  return "?";
}
template <class E>
std::optional<E> parse_word(const Words<E>& words, std::string_view word) {
  for (const auto& [w, v] : words)
    if (w == word) return v;
  return std::nullopt;
}
template <class E>
std::vector<std::string> words_list(const Words<E>& words) {
  std::vector<std::string> out;
  for (const auto& [w, v] : words) out.emplace_back(w);
  return out;
}

// --- builders: one line per field in the table below ---------------------------------------------
struct Range {
  std::optional<double> min, max;
  bool exclusive_min = false, exclusive_max = false;
};
Range between(double lo, double hi) { return {lo, hi, false, false}; }
Range above_to(double lo, double hi) { return {lo, hi, true, false}; }

template <class S, class T>
FieldSpec number(std::string path, S Case::*section, T S::*member, std::string unit, Range r,
                 std::string description) {
  FieldSpec f;
  f.path = std::move(path);
  f.type = std::is_integral_v<T> ? FieldType::integer : FieldType::number;
  f.unit = std::move(unit);
  f.description = std::move(description);
  f.minimum = r.min;
  f.maximum = r.max;
  f.exclusive_minimum = r.exclusive_min;
  f.exclusive_maximum = r.exclusive_max;
  if constexpr (std::is_integral_v<T>) {
    f.get = [=](const Case& c) { return FieldValue(static_cast<long long>(c.*section.*member)); };
    f.set = [=](Case& c, const FieldValue& v) {
      c.*section.*member = static_cast<T>(std::get<long long>(v));
    };
  } else {
    f.get = [=](const Case& c) { return FieldValue(static_cast<double>(c.*section.*member)); };
    f.set = [=](Case& c, const FieldValue& v) { c.*section.*member = std::get<double>(v); };
  }
  return f;
}

template <class S>
FieldSpec text(std::string path, S Case::*section, std::string S::*member, std::vector<std::string> choices,
               std::string description) {
  FieldSpec f;
  f.path = std::move(path);
  f.type = choices.empty() ? FieldType::text : FieldType::choice;
  f.choices = std::move(choices);
  f.description = std::move(description);
  f.get = [=](const Case& c) { return FieldValue(c.*section.*member); };
  f.set = [=](Case& c, const FieldValue& v) { c.*section.*member = std::get<std::string>(v); };
  return f;
}

template <class S, class E>
FieldSpec choice(std::string path, S Case::*section, E S::*member, const Words<E>& words,
                 std::string description) {
  FieldSpec f;
  f.path = std::move(path);
  f.type = FieldType::choice;
  f.choices = words_list(words);
  f.description = std::move(description);
  f.get = [=, &words](const Case& c) { return FieldValue(std::string(word_of(words, c.*section.*member))); };
  f.set = [=, &words](Case& c, const FieldValue& v) {
    c.*section.*member = *parse_word(words, std::get<std::string>(v));
  };
  return f;
}

template <class S>
FieldSpec number_list(std::string path, S Case::*section, std::vector<double> S::*member, std::string unit,
                      Range r, std::string description) {
  FieldSpec f;
  f.path = std::move(path);
  f.type = FieldType::number_list;
  f.unit = std::move(unit);
  f.description = std::move(description);
  f.minimum = r.min;
  f.maximum = r.max;
  f.exclusive_minimum = r.exclusive_min;
  f.exclusive_maximum = r.exclusive_max;
  f.get = [=](const Case& c) { return FieldValue(c.*section.*member); };
  f.set = [=](Case& c, const FieldValue& v) { c.*section.*member = std::get<std::vector<double>>(v); };
  return f;
}

std::vector<FieldSpec> make_case_fields() {
  std::vector<FieldSpec> f;
  // kind: a pseudo-section so the builders apply; Case::kind is top level.
  {
    FieldSpec k;
    k.path = "kind";
    k.type = FieldType::choice;
    k.choices = words_list(case_kind_words());
    k.description =
        "What to run: steady flow, forced motion, open-loop free response, one flutter point, a "
        "flutter sweep over Mach, a closed-loop (controlled) run, a suppression map, or the identification "
        "of a reduced-order model of the Euler loads (aero_rom).";
    k.get = [](const Case& c) { return FieldValue(std::string(to_string(c.kind))); };
    k.set = [](Case& c, const FieldValue& v) { c.kind = *parse_case_kind(std::get<std::string>(v)); };
    f.push_back(std::move(k));
  }

  // --- airfoil, mesh, flow, numerics (the Euler engine) ---
  f.push_back(text("airfoil.name", &Case::airfoil, &AirfoilSpec::name, {},
                   "Section shape: a NACA 4-digit name (NACA0012, NACA2412) or NACA64A006 / NACA64A010."));
  f.push_back(text("mesh.preset", &Case::mesh, &MeshSpec::preset, {"coarse", "paper", "fine"},
                   "O-mesh size: coarse 64 x 16, paper 128 x 32 (about 4,100 nodes), fine 256 x 64."));
  f.push_back(number("mesh.ni", &Case::mesh, &MeshSpec::ni, "points", between(0, 1024),
                     "Points around the airfoil; 0 takes the preset's value."));
  f.push_back(number("mesh.nj", &Case::mesh, &MeshSpec::nj, "rings", between(0, 512),
                     "Rings from the airfoil to the far field; 0 takes the preset's value."));
  f.push_back(number("mesh.farfield_chords", &Case::mesh, &MeshSpec::farfield_chords, "chords",
                     between(2, 200), "Radius of the far-field boundary."));
  f.push_back(number("mesh.trailing_edge_fan_chords", &Case::mesh, &MeshSpec::trailing_edge_fan_chords,
                     "chords", between(0, 0.5),
                     "Arc length from the trailing edge over which the mesh lines turn from the surface "
                     "normal towards the trailing edge's bisector, filling the fan behind a sharp "
                     "trailing edge with lines; the LE / TE spacing then halves with each doubling of "
                     "mesh.ni, so the mesh refines there. 0: the lines leave along the surface normal "
                     "and the fan is two cells wide on every mesh, which biases transonic lift high "
                     "(NACA 0012 M 0.80: +3 % on the paper mesh; docs/engine.md, Grid convergence). "
                     "0.05 is the value measured. With the fan the multigrid smooths its residuals "
                     "more (the cells at the trailing edge are slivers); it converged steady runs "
                     "up to 1,024 x 256 and dual-time runs up to 256 x 64, the meshes tried."));
  f.push_back(
      number("flow.mach", &Case::flow, &FlowSpec::mach, "", above_to(0.0, 0.95), "Freestream Mach number."));
  f.push_back(number("flow.alpha_deg", &Case::flow, &FlowSpec::alpha_deg, "deg", between(-20, 20),
                     "Mean incidence of the freestream."));
  f.push_back(choice("flow.aero_model", &Case::flow, &FlowSpec::aero_model, aero_model_words(),
                     "Aerodynamics: 2-D Euler on a moving mesh, Theodorsen's incompressible theory "
                     "(finite-state in time), or euler_rom: a reduced-order model identified from the Euler "
                     "solver at the case's flight condition (rom.*), stored and reused."));
  f.push_back(choice("numerics.scheme", &Case::numerics, &NumericsSpec::scheme, time_scheme_words(),
                     "Unsteady time stepping: the paper's explicit 5-stage Runge-Kutta, or dual time "
                     "(BDF2 with pseudo-time sub-iterations)."));
  f.push_back(number("numerics.cfl", &Case::numerics, &NumericsSpec::cfl, "", between(0.0, 20.0),
                     "Courant number of the steady and pseudo-time Runge-Kutta stepping (local time steps, "
                     "dt = cfl V / sum of the dual faces' spectral radii, with implicit residual smoothing). "
                     "0: automatic, 12 with multigrid and 6 on a single grid (the single grid stalls above "
                     "about 7)."));
  f.push_back(number("numerics.cfl_explicit", &Case::numerics, &NumericsSpec::cfl_explicit, "",
                     above_to(0.0, 8.0),
                     "Courant number of the explicit time-accurate Runge-Kutta stepping (one global step)."));
  f.push_back(number("numerics.max_iterations", &Case::numerics, &NumericsSpec::max_iterations, "iterations",
                     between(1, 200000), "Steady runs: most iterations."));
  f.push_back(number("numerics.residual_drop_orders", &Case::numerics, &NumericsSpec::residual_drop_orders,
                     "orders", above_to(0.0, 15.0),
                     "Steady runs: stop when the density residual fell this much."));
  f.push_back(number("numerics.k2", &Case::numerics, &NumericsSpec::k2, "", between(0, 2),
                     "JST second-difference (shock) dissipation coefficient."));
  f.push_back(number("numerics.k4", &Case::numerics, &NumericsSpec::k4, "", between(0, 0.1),
                     "JST fourth-difference (background) dissipation coefficient."));
  f.push_back(number("numerics.steps_per_tbar", &Case::numerics, &NumericsSpec::steps_per_tbar, "steps",
                     between(4, 10000),
                     "Dual time: physical time steps per tbar (kind forced: per cycle of the motion)."));
  f.push_back(number(
      "numerics.time_order", &Case::numerics, &NumericsSpec::time_order, "", between(2, 3),
      "Dual time: the order of the backward differentiation formula in physical time, flow and "
      "structure: 2 (BDF2, A-stable) or 3 (BDF3, A(86 deg)-stable; its first two steps BDF1 and BDF2). "
      "A forced motion's loads converge at third order with BDF3 (AGARD CT5 on the paper mesh: the "
      "first-harmonic Cl within 0.02 % of the converged answer at 20 steps per cycle, BDF2 1.15 %), and "
      "its frequency error is 0.02 % at 40 steps per cycle (BDF2 0.8 %); but it amplifies a free "
      "oscillation by about as much per cycle as BDF2 damps it (0.6 % at 40 steps), so a growth rate "
      "or a flutter speed is no better with it (docs/engine.md, Third-order time steps)."));
  f.push_back(
      number("numerics.min_steps_per_cycle", &Case::numerics, &NumericsSpec::min_steps_per_cycle, "steps",
             between(0, 1000),
             "Dual time, kinds response, flutter and flutter_sweep (Euler): the fewest time steps per "
             "cycle of the response's frequency. A response whose first 2 tbar show fewer at "
             "numerics.steps_per_tbar is run again from the start at enough steps per tbar (at "
             "most 8 times numerics.steps_per_tbar; the result's dtau and the flutter trials' "
             "steps_per_tbar say what was used), and a response that ends with fewer gets a note. "
             "BDF2 puts the frequency about (omega dt)^2 / 3 low: 1 % at 36 steps per cycle, 11 % at 9 "
             "(docs/engine.md, Time steps that resolve the response). 0: never run again."));
  f.push_back(number("numerics.subiterations", &Case::numerics, &NumericsSpec::subiterations, "iterations",
                     between(1, 500),
                     "Dual time: most pseudo-time iterations (multigrid cycles) per physical step; with "
                     "numerics.subiteration_drop_orders 0, exactly this many."));
  f.push_back(number("numerics.subiteration_drop_orders", &Case::numerics,
                     &NumericsSpec::subiteration_drop_orders, "orders", between(0, 12),
                     "Dual time: each step iterates until its density residual fell this many orders from "
                     "the step's first iteration (at most numerics.subiterations; 0: a fixed count). The "
                     "result reports the inner convergence (inner_* summary figures)."));
  f.push_back(number("numerics.multigrid_levels", &Case::numerics, &NumericsSpec::multigrid_levels, "levels",
                     between(1, 5),
                     "Grid levels of the FAS multigrid for the steady and pseudo-time iterations, the "
                     "fine mesh included (1: single grid). Each level has every other node of the one "
                     "above; levels below 16 x 5 nodes are left out."));
  f.push_back(choice("numerics.multigrid_cycle", &Case::numerics, &NumericsSpec::multigrid_cycle,
                     multigrid_cycle_words(),
                     "Multigrid cycle: v (each coarse level visited once per cycle) or w (twice)."));
  f.push_back(number("numerics.subiteration_multigrid_levels", &Case::numerics,
                     &NumericsSpec::subiteration_multigrid_levels, "levels", between(0, 5),
                     "Dual time: grid levels of the pseudo-time multigrid cycles of a step that starts from "
                     "the extrapolation (numerics.subiteration_start extrapolated), the fine mesh included, "
                     "at most numerics.multigrid_levels (1: the fine level alone, with the multigrid's "
                     "Courant number and smoother; 0: numerics.multigrid_levels); a step from U_n cycles on "
                     "numerics.multigrid_levels. In dual time the physical-time term damps the smooth errors "
                     "the coarse levels are for, so 2 levels take as many cycles per step as 4 where the "
                     "step resolves the motion, each cheaper (fig4 1.3x, CT5 at 40 steps 1.4x faster than 4 "
                     "levels from U_n, as close to the tightly converged flow). Below M 0.6 the 2 levels "
                     "leave the CT5 motion's small Cm amplitude 0.6-1.3 % off the converged one (0: 0.2 %): "
                     "docs/engine.md, The start and the levels of the dual-time cycles."));
  f.push_back(
      choice("numerics.subiteration_start", &Case::numerics, &NumericsSpec::subiteration_start,
             subiteration_start_words(),
             "Dual time: the first iterate of each step, extrapolated (2 U_n - U_n-1, the default) or "
             "previous (the last level U_n). A step where the extrapolation is the worse start (its "
             "residual above U_n's), and a step after one that stopped at numerics.subiterations "
             "short of its drop, start from U_n on every level. The drop of "
             "numerics.subiteration_drop_orders is measured from the residual of U_n either way "
             "(docs/engine.md, The start and the levels of the dual-time cycles)."));
  f.push_back(number("numerics.threads", &Case::numerics, &NumericsSpec::threads, "threads", between(0, 32),
                     "Threads of one Euler run: the residual, smoothing and updates split over grid rows, "
                     "and whole runs side by side (the reduced-order identification's pulse runs, the two "
                     "trials of each round of a full-Euler flutter search, the points of a sweep or map). "
                     "0: automatic: the cores the server's workers leave the job (every core for flutterlab "
                     "run), the grid loops split only while a probe once a second finds a loop's hand-out "
                     "under 0.6 us (the cores sharing a cache: 2 threads measured 1.33-1.46x of one; with "
                     "separate caches 0.65x, so then serial: docs/engine.md, Threads); 1: serial; 2 or more: "
                     "that many, always split, at most the machine's cores. The "
                     "result is the same to the bit for any count, so it is not part of the result cache "
                     "key."));

  // --- structure and speed ---
  f.push_back(number("structure.a_h", &Case::structure, &StructureSpec::a_h, "b", between(-3, 3),
                     "Elastic axis from midchord, semichords, positive aft; it may lie off the chord "
                     "(Isogai's case A: -2, half a chord ahead of the leading edge)."));
  f.push_back(number("structure.x_alpha", &Case::structure, &StructureSpec::x_alpha, "b", between(-2, 2),
                     "Static unbalance S_alpha / (m b), positive when the centre of mass is aft."));
  f.push_back(number("structure.r_alpha", &Case::structure, &StructureSpec::r_alpha, "b", above_to(0, 3),
                     "Radius of gyration about the elastic axis, semichords."));
  f.push_back(number("structure.omega_h_over_omega_alpha", &Case::structure,
                     &StructureSpec::omega_h_over_omega_alpha, "", above_to(0, 10),
                     "Uncoupled plunge to pitch frequency ratio."));
  f.push_back(number("structure.mu", &Case::structure, &StructureSpec::mu, "", above_to(0, 10000),
                     "Mass ratio m / (pi rho b^2)."));
  f.push_back(number("structure.x_beta", &Case::structure, &StructureSpec::x_beta, "b", between(-1, 1),
                     "Flap static moment about the hinge S_beta / (m b)."));
  f.push_back(number("structure.r_beta", &Case::structure, &StructureSpec::r_beta, "b", above_to(0, 1),
                     "Flap radius of gyration about the hinge, semichords."));
  f.push_back(number("structure.omega_beta_over_omega_alpha", &Case::structure,
                     &StructureSpec::omega_beta_over_omega_alpha, "", above_to(0, 100),
                     "Uncoupled flap to pitch frequency ratio."));
  f.push_back(number("structure.c_beta", &Case::structure, &StructureSpec::c_beta, "b", above_to(-1, 0.98),
                     "Flap hinge from midchord, semichords (0.5 = 75 % chord)."));
  f.push_back(choice("structure.flap", &Case::structure, &StructureSpec::flap, flap_condition_words(),
                     "Kinds response, flutter, flutter_sweep: the flap free (spring-restrained, 3 DOF) or "
                     "locked at initial.beta_deg (2 DOF: plunge and pitch, e.g. Isogai's section; its hinge "
                     "moment is still reported). Closed-loop runs drive it by the actuator."));
  f.push_back(number("structure.hinge_correction", &Case::structure, &StructureSpec::hinge_correction, "",
                     between(0, 1), "Hinge-moment correction factor delta_n applied to Ch."));
  f.push_back(number("structure.damping_ratio", &Case::structure, &StructureSpec::damping_ratio, "",
                     between(0, 1), "Viscous damping ratio of each uncoupled structural mode."));
  f.push_back(number("speed.ubar", &Case::speed, &SpeedSpec::ubar, "", above_to(0, 100),
                     "Reduced speed V / (b omega_alpha). Kinds flutter and flutter_sweep with aero_model "
                     "euler start their search from trials at 0.6 and 1 times it, so give a speed a little "
                     "above the expected flutter speed (docs/engine.md, The flutter search)."));

  // --- prescribed motion (kind forced) ---
  f.push_back(number("motion.pitch_mean_deg", &Case::motion, &MotionSpec::pitch_mean_deg, "deg",
                     between(-20, 20), "Forced motion: mean pitch angle."));
  f.push_back(number("motion.pitch_amplitude_deg", &Case::motion, &MotionSpec::pitch_amplitude_deg, "deg",
                     between(0, 20), "Forced motion: pitch amplitude."));
  f.push_back(number("motion.pitch_axis_x_over_c", &Case::motion, &MotionSpec::pitch_axis_x_over_c, "c",
                     between(-1, 2), "Forced motion: pitch axis, fraction of chord from the leading edge."));
  f.push_back(number("motion.plunge_amplitude", &Case::motion, &MotionSpec::plunge_amplitude, "h/b",
                     between(0, 2), "Forced motion: plunge amplitude in semichords."));
  f.push_back(number("motion.flap_mean_deg", &Case::motion, &MotionSpec::flap_mean_deg, "deg",
                     between(-30, 30), "Forced motion: mean flap angle."));
  f.push_back(number("motion.flap_amplitude_deg", &Case::motion, &MotionSpec::flap_amplitude_deg, "deg",
                     between(0, 30), "Forced motion: flap amplitude."));
  f.push_back(number("motion.reduced_frequency", &Case::motion, &MotionSpec::reduced_frequency, "",
                     above_to(0, 5), "Forced motion: reduced frequency k = omega b / V."));
  f.push_back(number("motion.cycles", &Case::motion, &MotionSpec::cycles, "cycles", above_to(0, 100),
                     "Forced motion: number of cycles to run."));

  // --- initial disturbance (kind response) ---
  f.push_back(number("initial.xi", &Case::initial, &InitialSpec::xi, "h/b", between(-1, 1),
                     "Initial plunge, semichords (positive down)."));
  f.push_back(number("initial.alpha_deg", &Case::initial, &InitialSpec::alpha_deg, "deg", between(-20, 20),
                     "Initial pitch (positive nose up). The disturbance of kind response and of an Euler "
                     "flutter search's trials: from rest (every initial field 0) a response has no motion to "
                     "fit, so such a search's trials start from 1 deg (with a note)."));
  f.push_back(number("initial.beta_deg", &Case::initial, &InitialSpec::beta_deg, "deg", between(-30, 30),
                     "Initial flap angle (positive trailing edge down)."));
  f.push_back(number("initial.xi_rate", &Case::initial, &InitialSpec::xi_rate, "1/tau", between(-1, 1),
                     "Initial plunge velocity d(h/b)/d(tau)."));
  f.push_back(number("initial.alpha_rate_deg", &Case::initial, &InitialSpec::alpha_rate_deg, "deg/tau",
                     between(-50, 50), "Initial pitch rate d(alpha)/d(tau)."));
  f.push_back(number("initial.beta_rate_deg", &Case::initial, &InitialSpec::beta_rate_deg, "deg/tau",
                     between(-50, 50), "Initial flap rate d(beta)/d(tau)."));

  // --- actuator, sensor, controller, timeline (kind closed_loop) ---
  // Parameters the paper does not give are chosen in engine/runs/closed_loop.cpp's header
  // comment (with sources); the presets fig3 ... fig8 all use the defaults.
  f.push_back(number("actuator.beta_max_deg", &Case::actuator, &ActuatorSpec::beta_max_deg, "deg",
                     above_to(0, 30),
                     "Flap position limit (paper: 4 deg in Figs. 3 and 5, 2 deg in Figs. 4, 6-8)."));
  f.push_back(
      number("actuator.rate_deg_per_tbar", &Case::actuator, &ActuatorSpec::rate_deg_per_tbar, "deg/tbar",
             above_to(0, 10000),
             "Flap rate limit. The paper's 1 deg per (c sqrt(gamma) / a_inf) is pi Ubar / (M sqrt(gamma)) "
             "deg/tbar: 9.37 at M 0.85, Ubar 3 (93 deg/s for a 10-ft chord)."));
  f.push_back(number("actuator.time_constant_tau", &Case::actuator, &ActuatorSpec::time_constant_tau, "tau",
                     between(0, 100),
                     "First-order actuator lag; 0 is a pure rate-limited slew (the paper's numbers)."));
  f.push_back(
      choice("actuator.drive", &Case::actuator, &ActuatorSpec::drive, actuator_drive_words(),
             "angle: the actuator output is the flap angle (an ideal position servo; delta_n then scales "
             "only the hinge moment and power); spring: it anchors the flap's hinge spring "
             "(K_beta (beta - beta_a)), so the flap is a DOF that the aerodynamic hinge moment also moves."));
  f.push_back(number("sensor.x_over_c", &Case::sensor, &SensorSpec::x_over_c, "c", between(0, 1),
                     "Accelerometer station, fraction of chord from the leading edge (paper: 0.5 for 64A006, "
                     "0.6 for 0012)."));
  f.push_back(number(
      "sensor.output_scale", &Case::sensor, &SensorSpec::output_scale, "", above_to(0, 1e6),
      "Controller output y = output_scale * gamma * vertical acceleration in a_inf^2 / c (paper: 100)."));
  f.push_back(number("sensor.filter_order", &Case::sensor, &SensorSpec::filter_order, "", between(0, 20),
                     "Order of the sine-Butterworth low-pass on the sensor (paper: 10); 0 = unfiltered."));
  f.push_back(
      number("sensor.filter_cutoff_over_nyquist", &Case::sensor, &SensorSpec::filter_cutoff_over_nyquist, "",
             above_to(0, 4),
             "Filter cutoff as a fraction of the controller's Nyquist frequency pi / Te (not in the paper; "
             "1 = anti-aliasing for the sampler)."));
  f.push_back(number("sensor.filter_steps_per_sample", &Case::sensor, &SensorSpec::filter_steps_per_sample,
                     "steps", between(2, 1000),
                     "The digital filter runs this many times per sampling period Te (not in the paper)."));
  f.push_back(number("controller.sample_period_tau", &Case::controller, &ControllerSpec::sample_period_tau,
                     "tau", above_to(0, 100),
                     "Sampling time Te omega_alpha (paper: 0.4 pi, and 0.8 pi in Fig. 5)."));
  f.push_back(number("controller.learning_samples", &Case::controller, &ControllerSpec::learning_samples,
                     "samples", between(1, 10000), "Learning period with random flap motion (paper: 24)."));
  f.push_back(number("controller.learning_amplitude_deg", &Case::controller,
                     &ControllerSpec::learning_amplitude_deg, "deg", between(0, 30),
                     "Largest random flap command during learning (paper: 0.8 deg)."));
  f.push_back(
      number("controller.arma_order_m", &Case::controller, &ControllerSpec::arma_order_m, "", between(1, 12),
             "ARMA order M: 2M autoregressive and 2M moving-average coefficients (not in the paper)."));
  f.push_back(number("controller.forgetting_factor", &Case::controller, &ControllerSpec::forgetting_factor,
                     "", above_to(0, 1),
                     "Forgetting factor lambda of the U-D least squares, Eq. (21) (not in the paper)."));
  f.push_back(number("controller.initial_covariance", &Case::controller, &ControllerSpec::initial_covariance,
                     "", above_to(0, 1e15),
                     "Initial covariance V_0 = this times I of the estimator (not in the paper)."));
  f.push_back(
      number("controller.covariance_limit", &Case::controller, &ControllerSpec::covariance_limit, "",
             between(0, 1e18),
             "Upper bound on the estimator's U-D factors d_j, against covariance wind-up; 0 = none."));
  f.push_back(number("controller.r_w", &Case::controller, &ControllerSpec::r_w, "1/rad^2", above_to(0, 1e6),
                     "Weight of the flap angle in the LQ index, Eq. (22) (paper: 0.01 with Q = I)."));
  f.push_back(number("controller.delay_samples", &Case::controller, &ControllerSpec::delay_samples, "samples",
                     between(0, 10),
                     "Computational delay: a command acts this many samples after its measurement."));
  f.push_back(number("controller.seed", &Case::controller, &ControllerSpec::seed, "",
                     between(0, 4294967295.0),
                     "Seed of the learning period's random flap command (a run is reproducible)."));
  f.push_back(
      choice("controller.estimator_input", &Case::controller, &ControllerSpec::estimator_input,
             estimator_input_words(),
             "The control input beta_k of the ARMA model (Eq. 15) that the estimator and the LQ state "
             "see: command, the command as computed (clipped to beta_max); flap_angle, once a command "
             "has been held for a sample, the flap angle it reached (the two differ where the rate "
             "limit kept the flap from the command)."));
  f.push_back(number("timeline.tbar_end", &Case::timeline, &TimelineSpec::tbar_end, "tbar", above_to(0, 2000),
                     "End of the simulated time, in pitch periods."));
  f.push_back(number("timeline.perturbation_after_samples", &Case::timeline,
                     &TimelineSpec::perturbation_after_samples, "samples", between(0, 100000),
                     "Engaged samples before the perturbation (paper: typically 48)."));
  f.push_back(number("timeline.perturbation_xi_rate", &Case::timeline, &TimelineSpec::perturbation_xi_rate,
                     "1/tau", between(-1, 1),
                     "Step in plunge velocity d(xi)/d(tau) = dh/dt / (b omega_alpha) (paper: -0.01)."));
  f.push_back(
      number("timeline.stop_alpha_deg", &Case::timeline, &TimelineSpec::stop_alpha_deg, "deg", between(0, 90),
             "Kinds response and closed_loop: stop once |alpha| exceeds this (the flutter has shown "
             "itself; a response's damping is fitted to the history so far, a closed loop is not "
             "suppressed); 0 = run to timeline.tbar_end, except that the trial responses of an Euler "
             "flutter search use 10 x |initial.alpha_deg| (at least 5 deg), closed loops (either "
             "aero_model) and other Euler responses 15 deg. A step that fails (the flow solution, the "
             "controller's estimate, or a state that is no longer finite) after |alpha| has passed half "
             "of it also ends the run there (summary stopped_by_divergence, a note with the failure); "
             "below that the failure is the run's error."));
  f.push_back(number("timeline.power_at_tbar", &Case::timeline, &TimelineSpec::power_at_tbar, "tbar",
                     between(0, 2000), "Also report the power coefficient at this instant (paper: 21)."));
  f.push_back(number_list("map.beta_max_deg", &Case::map, &MapSpec::beta_max_deg, "deg", above_to(0, 30),
                          "suppression_map: flap position limits of the grid."));
  f.push_back(number_list("map.sample_period_tau", &Case::map, &MapSpec::sample_period_tau, "tau",
                          above_to(0, 100), "suppression_map: sampling periods Te omega_alpha of the grid."));
  f.push_back(number_list("map.rate_deg_per_tbar", &Case::map, &MapSpec::rate_deg_per_tbar, "deg/tbar",
                          above_to(0, 10000),
                          "suppression_map: flap rate limits of the grid (empty = actuator's)."));
  f.push_back(choice("map.aero_model", &Case::map, &MapSpec::aero_model, aero_model_words(),
                     "suppression_map: aerodynamics of every run of the grid (replaces flow.aero_model); "
                     "theodorsen by default, since an Euler point costs about a minute."));
  f.push_back(
      number("map.seeds", &Case::map, &MapSpec::seeds, "runs", between(1, 50),
             "suppression_map: learning seeds per grid point (controller.seed, controller.seed + 1, ...); "
             "a point counts as suppressed when at least half of its runs suppress."));

  f.push_back(number(
      "map.verify_points", &Case::map, &MapSpec::verify_points, "points", between(0, 2),
      "suppression_map with aero_model euler_rom: run this many of the grid's points (the best, then the "
      "worst) again with full Euler and report the agreement (0: none)."));

  // --- the reduced-order model (aero_model euler_rom, kind aero_rom) ---
  f.push_back(number(
      "rom.amplitude_deg", &Case::rom, &RomSpec::amplitude_deg, "deg", above_to(0.0, 2.0),
      "Identification: the one-step pulse of pitch and of flap (the plunge pulse is the same number in "
      "radians as h / b), well inside the linear range."));
  f.push_back(
      number("rom.steps_per_chord", &Case::rom, &RomSpec::steps_per_chord, "steps", between(4, 40),
             "Identification: dual-time steps per chord of travel (dt = 1 / (M steps_per_chord) c / a_inf); "
             "10 gives 39 steps per period at k 0.8 (a period is pi / k chords of travel)."));
  f.push_back(number(
      "rom.chords", &Case::rom, &RomSpec::chords, "chords", between(5, 200),
      "Identification: length of each pulse response in chords of travel (the loads must have settled)."));
  f.push_back(
      number("rom.inner_drop_orders", &Case::rom, &RomSpec::inner_drop_orders, "orders", between(1, 8),
             "Identification: each step's pseudo-time iterations until the residual fell this much."));
  f.push_back(number("rom.inner_max", &Case::rom, &RomSpec::inner_max, "iterations", between(1, 500),
                     "Identification: the cap of each step's pseudo-time iterations."));
  f.push_back(number(
      "rom.tail_drop_orders", &Case::rom, &RomSpec::tail_drop_orders, "orders", between(0, 12),
      "Identification: a step also stops once its residual is this many orders below the largest first "
      "residual of its run (the pulse's step), so the small changes of the decaying tail cost few "
      "iterations; 0: every step to rom.inner_drop_orders of its own."));
  f.push_back(number("rom.max_order", &Case::rom, &RomSpec::max_order, "states", between(1, 200),
                     "The model's most states (ERA order; lowered while the model is unstable)."));
  f.push_back(number("rom.singular_value_tolerance", &Case::rom, &RomSpec::singular_value_tolerance, "",
                     above_to(0.0, 0.1),
                     "ERA keeps the Hankel singular values above this times the largest."));
  f.push_back(number(
      "rom.validation_amplitude_deg", &Case::rom, &RomSpec::validation_amplitude_deg, "deg",
      above_to(0.0, 10.0),
      "Identification: amplitude of the combined plunge, pitch and flap excitation the model is checked "
      "against with the full solver (the plunge in h / b is this in radians): the range it is checked for."));
  f.push_back(number(
      "rom.range_factor", &Case::rom, &RomSpec::range_factor, "", above_to(1.0, 1000.0),
      "A run with euler_rom whose pitch or flap exceeds this many times rom.validation_amplitude_deg gets "
      "a note: the model is linear about the mean flow and checked only that far."));

  // --- sweeps and output ---
  f.push_back(number_list("sweep.mach", &Case::sweep, &SweepSpec::mach, "", above_to(0, 0.95),
                          "flutter_sweep: the Mach numbers of the sweep."));
  f.push_back(
      number("output.history_stride", &Case::output, &OutputSpec::history_stride, "steps", between(1, 100000),
             "Keep every n-th time step in the result's history (the first and the last always) and the "
             "table shocks at the same instants. Runs record and analyse every step: no summary "
             "figure depends on it. A server refuses a result of more rows than its limit (GET /v1/health: "
             "limits.max_result_rows, 250,000 by default), saying the stride that fits."));
  f.push_back(number(
      "output.surface_every_tbar", &Case::output, &OutputSpec::surface_every_tbar, "tbar", between(0, 1000),
      "Euler response and closed_loop: keep the surface Cp(x/c) every this many tbar, at the first time "
      "step at or after each instant (0: none); widened to timeline.tbar_end / 400 where that is longer (at "
      "most 400 instants)."));
  f.push_back(
      number_list("output.field_snapshots_tbar", &Case::output, &OutputSpec::field_snapshots_tbar, "tbar",
                  between(0, 2000),
                  "Euler response and closed_loop: flow-field snapshots (Mach, Cp, ...) at these instants, "
                  "at most 12, for meshes up to 16,384 nodes (the result's size limit)."));
  return f;
}

// The geometry module decides which names are airfoils (one place).
bool is_known_airfoil_name(const std::string& name) { return geometry::is_known_airfoil(name); }

}  // namespace

std::string FieldSpec::check(const FieldValue& value) const {
  auto check_number = [&](double x) -> std::string {
    if (!std::isfinite(x)) return "must be a finite number";
    if (minimum && (exclusive_minimum ? !(x > *minimum) : !(x >= *minimum)))
      return std::string("must be ") + (exclusive_minimum ? "> " : ">= ") + general_text(*minimum, 10) +
             (maximum ? std::string(" and ") + (exclusive_maximum ? "< " : "<= ") + general_text(*maximum, 10)
                      : "") +
             ", got " + general_text(x, 10);
    if (maximum && (exclusive_maximum ? !(x < *maximum) : !(x <= *maximum)))
      return std::string("must be ") + (exclusive_maximum ? "< " : "<= ") + general_text(*maximum, 10) +
             ", got " + general_text(x, 10);
    return {};
  };
  switch (type) {
    case FieldType::number:
      if (!std::holds_alternative<double>(value)) return "must be a number";
      return check_number(std::get<double>(value));
    case FieldType::integer:
      if (!std::holds_alternative<long long>(value)) return "must be an integer";
      return check_number(static_cast<double>(std::get<long long>(value)));
    case FieldType::boolean:
      return std::holds_alternative<bool>(value) ? "" : "must be true or false";
    case FieldType::text:
      if (!std::holds_alternative<std::string>(value)) return "must be a string";
      if (path == "airfoil.name" && !is_known_airfoil_name(std::get<std::string>(value)))
        return "unknown airfoil '" + std::get<std::string>(value) +
               "': use a NACA 4-digit name such as NACA0012, or NACA64A006, NACA64A010";
      return {};
    case FieldType::choice: {
      if (!std::holds_alternative<std::string>(value)) return "must be a string";
      const std::string& w = std::get<std::string>(value);
      for (const std::string& c : choices)
        if (c == w) return {};
      std::string list;
      for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
      return "must be one of " + list + ", got '" + w + "'";
    }
    case FieldType::number_list: {
      if (!std::holds_alternative<std::vector<double>>(value)) return "must be a list of numbers";
      const auto& xs = std::get<std::vector<double>>(value);
      if (xs.size() > 200) return "at most 200 values";
      for (double x : xs)
        if (std::string m = check_number(x); !m.empty()) return "every value " + m;
      return {};
    }
  }
  return "unknown field type";
}

const std::vector<FieldSpec>& case_fields() {
  static const std::vector<FieldSpec> fields = make_case_fields();
  return fields;
}

const FieldSpec* find_case_field(std::string_view path) {
  for (const FieldSpec& f : case_fields())
    if (f.path == path) return &f;
  return nullptr;
}

void set_case_field(Case& c, std::string_view path, const FieldValue& value) {
  const FieldSpec* f = find_case_field(path);
  if (f == nullptr) throw InvalidInput(std::string(path), "unknown field");
  if (std::string m = f->check(value); !m.empty()) throw InvalidInput(std::string(path), m);
  f->set(c, value);
}

double surface_interval_tbar(const Case& c) {
  if (!(c.output.surface_every_tbar > 0.0)) return 0.0;
  return std::max(c.output.surface_every_tbar,
                  c.timeline.tbar_end / static_cast<double>(max_surface_instants));
}

std::string_view to_string(CaseKind kind) { return word_of(case_kind_words(), kind); }
std::string_view to_string(AeroModel model) { return word_of(aero_model_words(), model); }
std::string_view to_string(TimeScheme scheme) { return word_of(time_scheme_words(), scheme); }
std::optional<CaseKind> parse_case_kind(std::string_view word) { return parse_word(case_kind_words(), word); }
std::optional<AeroModel> parse_aero_model(std::string_view word) {
  return parse_word(aero_model_words(), word);
}
std::optional<TimeScheme> parse_time_scheme(std::string_view word) {
  return parse_word(time_scheme_words(), word);
}

}  // namespace flutterlab::simulation
