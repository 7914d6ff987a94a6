// flutterlab_validate: runs the validation cases and writes the tables of docs/validation.md (each
// case: what is claimed, the reference and its source, the band, this engine's value, pass or fail,
// and the command that reruns it). scripts/validate is the way to call it.
//   flutterlab_validate [--slow] [--case ID] [--write FILE | --check FILE] [--source-dir DIR]
// Without --write/--check the tables go to stdout. --write FILE replaces the fast block of FILE (and
// the slow block with --slow; without it the slow block already in FILE is kept). --check FILE
// recomputes the fast block (the slow one with --slow) and exits 1 when FILE's differs: the ctest
// validation.report_is_current (default suite) and validation.report_slow_is_current (slow).
// Every number is computed here by the engine; the references are the published values the tests
// in tests/validation and tests/slow assert, with the same bands.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "common/number_text.hpp"
#include "engine/analysis/flutter_boundary.hpp"
#include "engine/analysis/static_divergence.hpp"
#include "engine/case/case_section.hpp"
#include "engine/case/presets.hpp"
#include "engine/core/types.hpp"
#include "engine/linear_aero/classical_flutter.hpp"
#include "engine/linear_aero/wagner_finite_state.hpp"
#include "engine/runs/run_case.hpp"
#include "engine/simulation/coupled_run.hpp"
#include "engine/structure/typical_section.hpp"
#include "scaling/paper_example.hpp"
#include "scaling/units.hpp"
#include "tests/validation/closed_loop_ensemble.hpp"

namespace flutterlab {
namespace {

using simulation::Case;
using simulation::RunResult;

/// One line of a table.
struct Row {
  std::string claim;      // what is compared
  std::string reference;  // the published value or statement, with its source
  std::string band;       // what counts as agreement
  std::string value;      // this engine's
  bool pass = false;
  std::string command;  // how to rerun it
};

struct Table {
  std::string title;
  std::string intro;
  std::vector<Row> rows;
};

std::string fmt(double v, int digits = 4) {
  if (std::isnan(v)) return "none";
  return fixed_text(v, digits);
}

std::string case_command(const std::string& id) { return "`scripts/validate --case " + id + "`"; }

Case preset(const char* name) { return simulation::find_preset(name)->value; }

// ---------------------------------------------------------------------------------------------
// Published references (fast)

void steady_cases(Table& t) {
  const auto run = [](const char* name) {
    Case c = preset(name);
    c.numerics.residual_drop_orders = 7.0;
    return runs::run_case(simulation::ValidatedCase::validate(c), {});
  };
  {
    const RunResult r = run("naca0012_m080_a125");
    const double cl = r.number("cl"), cd = r.number("cd");
    t.rows.push_back({"NACA 0012 M 0.80 a 1.25 deg, paper mesh: Cl",
                      "0.33-0.37 (AGARD AR-211; Vassberg & Jameson 2010)", "0.33 <= Cl <= 0.37", fmt(cl),
                      cl >= 0.33 && cl <= 0.37, case_command("steady_0012")});
    t.rows.push_back({"NACA 0012 M 0.80 a 1.25 deg, paper mesh: Cd", "0.019-0.026 (AGARD AR-211)",
                      "0.019 <= Cd <= 0.026", fmt(cd), cd >= 0.019 && cd <= 0.026,
                      case_command("steady_0012")});
  }
  {
    const RunResult r = run("naca0012_m050_a125");
    const double cl = r.number("cl");
    t.rows.push_back({"NACA 0012 M 0.50 a 1.25 deg, paper mesh: Cl",
                      "0.1798 (Vassberg & Jameson 2010, extrapolated)", "within 2 %", fmt(cl),
                      std::abs(cl / 0.1798 - 1.0) <= 0.02, case_command("steady_0012")});
  }
  {
    const RunResult r = run("naca0012_m085_a100");
    const double cl = r.number("cl"), cd = r.number("cd");
    t.rows.push_back({"NACA 0012 M 0.85 a 1.0 deg, paper mesh: Cl", "0.30-0.42 (AGARD AR-211)",
                      "0.30 <= Cl <= 0.42", fmt(cl), cl >= 0.30 && cl <= 0.42, case_command("steady_0012")});
    t.rows.push_back({"NACA 0012 M 0.85 a 1.0 deg, paper mesh: Cd", "0.045-0.065 (AGARD AR-211)",
                      "0.045 <= Cd <= 0.065", fmt(cd), cd >= 0.045 && cd <= 0.065,
                      case_command("steady_0012")});
  }
}

void divergence_low_mach(Table& t) {
  Case c = preset("open_loop_64a006");
  c.flow.aero_model = simulation::AeroModel::euler;
  c.mesh.preset = "coarse";
  c.flow.mach = 0.3;
  const analysis::StaticDivergence d = analysis::euler_static_divergence(c, {});
  const double mu = c.structure.mu, r = c.structure.r_alpha, a = c.structure.a_h;
  const double beta = std::sqrt(1.0 - c.flow.mach * c.flow.mach);
  const double pg = std::sqrt(mu * r * r * beta / (1.0 + 2.0 * a));
  t.rows.push_back(
      {"64A006 section, M 0.3, coarse mesh: static divergence Ubar_D",
       "thin-airfoil theory with the Prandtl-Glauert factor, Ubar_D^2 = mu r_a^2 sqrt(1-M^2)/(1+2a): " +
           fmt(pg),
       "within 3 % (a 6 % thick section)", fmt(d.ubar), d.found() && std::abs(d.ubar / pg - 1.0) <= 0.03,
       case_command("divergence_m03")});
}

void low_mach_flutter(Table& t) {
  Case c = preset("open_loop_64a006");
  c.flow.aero_model = simulation::AeroModel::euler;
  c.mesh.preset = "coarse";
  c.flow.mach = 0.3;
  c.numerics.scheme = simulation::TimeScheme::dual_time;
  c.timeline.tbar_end = 2.5;
  c.kind = simulation::CaseKind::flutter;
  c.speed.ubar = 3.0;
  const RunResult r = runs::run_case(simulation::ValidatedCase::validate(c));
  const double euler = r.number("flutter_ubar");
  const double theodorsen =
      analysis::compute_theodorsen_flutter(simulation::section_parameters(c), false).exact.ubar;
  t.rows.push_back({"64A006 section, M 0.3, coarse mesh, Euler: flutter Ubar_F",
                    "Theodorsen (NACA Report 496), exact C(k), 3 DOF: " + fmt(theodorsen), "within 10 %",
                    fmt(euler), std::abs(euler / theodorsen - 1.0) <= 0.10, case_command("flutter_m03")});
}

void isogai(Table& t, bool paper_mesh) {
  Case c = preset("isogai_case_a");
  if (!paper_mesh) {
    c.mesh.preset = "coarse";
    c.sweep.mach = {0.70, 0.85, 0.90};
  }
  const RunResult r = runs::run_case(simulation::ValidatedCase::validate(c));
  const simulation::ResultTable* tab = r.table("flutter_sweep");
  double vf70 = NAN, vf85 = NAN, vf90 = NAN;
  if (tab != nullptr)
    for (const auto& row : tab->rows) {
      if (std::abs(row[0] - 0.70) < 1e-9) vf70 = row[4];
      if (std::abs(row[0] - 0.85) < 1e-9) vf85 = row[4];
      if (std::abs(row[0] - 0.90) < 1e-9) vf90 = row[4];
    }
  const std::string mesh = paper_mesh ? "paper mesh" : "coarse mesh";
  const std::string id = paper_mesh ? "isogai_paper" : "isogai_coarse";
  t.rows.push_back(
      {"Isogai case A (NACA 64A010, mu 60), Euler, " + mesh + ": V_f at the dip, M 0.85",
       "bottom of the dip V_f ~0.5-0.6 near M 0.85 (Euler: Alonso & Jameson, AIAA 94-0056; Rausch, "
       "Batina & Yang, J. Aircraft 27(5), 1990)",
       "0.5 <= V_f <= 0.6", fmt(vf85), vf85 >= 0.5 && vf85 <= 0.6, case_command(id)});
  t.rows.push_back({"Isogai case A, " + mesh + ": the dip, V_f(0.85) / V_f(0.70)", "a dip: the same sources",
                    "< 0.75", fmt(vf85 / vf70), vf85 / vf70 < 0.75, case_command(id)});
  t.rows.push_back({"Isogai case A, " + mesh + ": the rise beyond it, V_f(0.90) / V_f(0.85)",
                    "the same sources", "> 1", fmt(vf90 / vf85), vf90 / vf85 > 1.0, case_command(id)});
}

structure::SectionParameters plunge_pitch(double a_h, double x_alpha, double r_alpha, double omega_bar,
                                          double mu) {
  structure::SectionParameters s;
  s.a_h = a_h;
  s.x_alpha = x_alpha;
  s.r_alpha = r_alpha;
  s.omega_h_over_omega_alpha = omega_bar;
  s.mu = mu;
  s.damping_ratio = 0.0;
  return s;
}

void classical_flutter(Table& t) {
  struct C {
    const char* name;
    structure::SectionParameters s;
    double published;
    double half_digit;
  };
  const C cases[] = {
      {"mu 100, a -0.5, x_a 0.25, r_a 0.5, omega_h/omega_a 0.2", plunge_pitch(-0.5, 0.25, 0.5, 0.2, 100.0),
       6.2851, 0.5e-4},
      {"mu 100, a -0.5, x_a 0.10, r_a 0.5, omega_h/omega_a 1.2", plunge_pitch(-0.5, 0.10, 0.5, 1.2, 100.0),
       2.951, 0.5e-3},
  };
  for (const C& c : cases) {
    linear_aero::FlutterOptions o;
    o.n_dof = 2;
    o.lift = linear_aero::jones_lift_deficiency();
    const double u = linear_aero::solve_flutter_k_method(c.s, o).flutter.ubar;
    t.rows.push_back(
        {std::string("plunge-pitch section, Jones' C(k), ") + c.name + ": linear flutter U*",
         fmt(c.published, c.half_digit < 1e-4 ? 4 : 3) +
             " (secondary: the preset table of a third party's code, after Liu et al. 2021; no primary "
             "source was read)",
         "half a unit in the last digit quoted", fmt(u, 5), std::abs(u - c.published) <= c.half_digit,
         case_command("classical_jones")});
  }
}

void scaling_example(Table& t) {
  const auto full_scale = [](const char* name, double speed_factor) {
    double model = NAN;
    for (const scaling::PaperExampleInput& v : scaling::paper_example_model_values())
      if (v.name == name) model = v.model_value;
    const auto split = scaling::split_unit_suffix(name);
    return scaling::to_full_scale(model, split->unit->dims, scaling::paper_example_ratios(speed_factor));
  };
  const double f1 = full_scale("pitch_frequency_hz", 1.0), f2 = full_scale("pitch_frequency_hz", 2.0);
  const double w = full_scale("weight_lb", 1.0);
  t.rows.push_back({"the paper's scaling example, 1/6 scale, V_w = V_m: full-scale omega_alpha (Hz)",
                    "2.06 (the paper, truncated from 12.4 / 6)", "2.06 <= f < 2.07", fmt(f1),
                    f1 >= 2.06 && f1 < 2.07, case_command("scaling_example")});
  t.rows.push_back({"the same, V_w = 2 V_m: full-scale omega_alpha (Hz)", "4.12 (the paper: 2 x 2.06)",
                    "4.12 <= f < 4.14", fmt(f2), f2 >= 4.12 && f2 < 4.14, case_command("scaling_example")});
  t.rows.push_back({"the same: full-scale weight (lb)", "2,461 (the paper; 11.4 lb x 216 = 2,462.4)",
                    "within 1 lb of 11.4 x 216", fmt(w, 1), std::abs(w - 2462.4) <= 1.0,
                    case_command("scaling_example")});
}

// ---------------------------------------------------------------------------------------------
// Claims over learning seeds and the paper's figures with Theodorsen's aerodynamics (fast)

struct Ensemble {
  int n = 0, suppressed = 0;
  double median_tbar_half = NAN;
  double mean_average_power_coefficient = NAN;
};

Ensemble theodorsen_ensemble(const char* name, int n, double stop_alpha_deg = 0.0) {
  Ensemble e;
  e.n = n;
  std::vector<double> halves;
  double power = 0.0;
  int powered = 0;
  for (int seed = 1; seed <= n; ++seed) {
    Case c = preset(name);
    c.flow.aero_model = simulation::AeroModel::theodorsen;
    c.controller.seed = seed;
    if (stop_alpha_deg > 0) c.timeline.stop_alpha_deg = stop_alpha_deg;
    const RunResult r = runs::run_case(simulation::ValidatedCase::validate(c));
    if (r.number("suppressed") == 1.0) {
      ++e.suppressed;
      halves.push_back(r.number("tbar_half"));
      const double p = r.number("average_power_coefficient");
      if (std::isfinite(p)) {
        power += p;
        ++powered;
      }
    }
  }
  if (!halves.empty()) {
    std::sort(halves.begin(), halves.end());
    const std::size_t m = halves.size();
    e.median_tbar_half = m % 2 ? halves[m / 2] : 0.5 * (halves[m / 2 - 1] + halves[m / 2]);
  }
  if (powered > 0) e.mean_average_power_coefficient = power / powered;
  return e;
}

std::string of(const Ensemble& e) { return std::to_string(e.suppressed) + " of " + std::to_string(e.n); }

// P = 2 rho V^2 b^2 (omega_alpha / 2 pi) Ch dbeta/dtbar: 1874.05 hp/ft per unit at the paper's
// condition (sea level, 10-ft chord, M 0.85, a = 1100 ft/s; ../docs/scaling.md).
constexpr double hp_per_ft_per_unit = 1874.05;

void seed_claims(Table& t, Table& paper) {
  // fig4's k and the measured rate it comes from: tests/validation/closed_loop_ensemble.hpp.
  constexpr int k20 = closed_loop_ensemble::fig4_theodorsen_k20;
  const Ensemble f3 = theodorsen_ensemble("fig3", 20), f4 = theodorsen_ensemble("fig4", 20);
  const Ensemble f5 = theodorsen_ensemble("fig5", 20), f6 = theodorsen_ensemble("fig6", 20);
  const Ensemble f7 = theodorsen_ensemble("fig7", 20), f8 = theodorsen_ensemble("fig8", 20);
  t.rows.push_back(
      {"fig4 with Theodorsen's aerodynamics (Ubar 3.0, 5 % above its flutter): suppressed",
       "the paper: suppressed (one run, learning sequence unknown)",
       "at least " + std::to_string(k20) + " of 20 learning seeds (1st percentile of the measured rate)",
       of(f4), f4.suppressed >= k20, "test `ClosedLoopTheodorsen.SuppressesInAtLeast*`"});
  t.rows.push_back({"fig3 (4 deg) against fig4 (2 deg), Theodorsen: the rate limit loses the flutter",
                    "the paper: Fig. 3 fails, Fig. 4 suppresses", "fig3 suppressed in fewer seeds than fig4",
                    of(f3) + " against " + of(f4), f3.suppressed < f4.suppressed,
                    "test `RateLimitMechanism.*` (stop at 90 deg there)"});

  paper.rows.push_back({"Fig. 3: 64A006, 4 deg, Te 0.4 pi", "fails (the actuator cannot track the command)",
                        "fewer seeds suppressed than Fig. 4", of(f3), f3.suppressed < f4.suppressed,
                        case_command("paper_theodorsen")});
  paper.rows.push_back({"Fig. 4: 64A006, 2 deg, Te 0.4 pi", "suppressed", "at least 10 of 20 seeds",
                        of(f4) + ", median tbar_half " + fmt(f4.median_tbar_half, 2), f4.suppressed >= 10,
                        case_command("paper_theodorsen")});
  paper.rows.push_back({"Fig. 5: 64A006, 4 deg, Te 0.8 pi", "suppressed", "at least 10 of 20 seeds", of(f5),
                        f5.suppressed >= 10, case_command("paper_theodorsen")});
  paper.rows.push_back({"Fig. 6: 0012, Ubar 4.0, hinge 75 %", "suppressed", "at least 10 of 20 seeds",
                        of(f6) + ", median tbar_half " + fmt(f6.median_tbar_half, 2), f6.suppressed >= 10,
                        case_command("paper_theodorsen")});
  paper.rows.push_back({"Fig. 7: 0012, hinge 85 %", "suppressed, more slowly than Fig. 6",
                        "at least 10 of 20 seeds and a larger median tbar_half than Fig. 6",
                        of(f7) + ", median tbar_half " + fmt(f7.median_tbar_half, 2),
                        f7.suppressed >= 10 && f7.median_tbar_half > f6.median_tbar_half,
                        case_command("paper_theodorsen")});
  paper.rows.push_back({"Fig. 8: 64A006, delta_n 0.75 (angle drive)", "suppressed, more slowly than Fig. 4",
                        "at least 10 of 20 seeds and a larger median tbar_half than Fig. 4",
                        of(f8) + ", median tbar_half " + fmt(f8.median_tbar_half, 2),
                        f8.suppressed >= 10 && f8.median_tbar_half > f4.median_tbar_half,
                        case_command("paper_theodorsen")});
  const double pav = hp_per_ft_per_unit * f4.mean_average_power_coefficient;
  paper.rows.push_back({"Figs. 9-10: Fig. 4's average actuator power, sea level, 10-ft chord (hp/ft)",
                        "0.164 over tbar 16.6-28",
                        "within a factor 10 (the interval and the learning differ)",
                        fmt(pav, 4) + " (mean over the suppressed seeds)",
                        std::abs(pav) > 0.0164 && std::abs(pav) < 1.64, case_command("paper_theodorsen")});
}

// ---------------------------------------------------------------------------------------------
// Regression checks: values this project produced or tuned (fast)

void regression_cases(Table& t) {
  {
    Case c = preset("open_loop_0012");
    c.kind = simulation::CaseKind::flutter;
    const double u = runs::run_case(simulation::ValidatedCase::validate(c)).number("flutter_ubar");
    t.rows.push_back({"NACA 0012 section (mu 75), Theodorsen, 3 DOF: flutter Ubar_F",
                      "3.1834, recorded by this engine; the paper's Euler estimate is ~3.33 (4.0 / 1.2)",
                      "within 1e-3", fmt(u), std::abs(u - 3.1834) <= 1e-3,
                      "test `PaperSection0012.Regression*`"});
  }
}

// ---------------------------------------------------------------------------------------------
// The paper's closed loops with Euler aerodynamics on the paper mesh (slow)

double hp(const RunResult& r, const char* name) { return hp_per_ft_per_unit * r.number(name); }

void paper_euler(Table& paper) {
  const auto run = [](const char* name, int seed, bool spring = false) {
    Case c = preset(name);
    c.controller.seed = seed;
    if (spring) c.actuator.drive = simulation::ActuatorDrive::spring;
    return runs::run_case(simulation::ValidatedCase::validate(c), {});
  };
  const RunResult f3 = run("fig3", 1), f4 = run("fig4", 1), f5 = run("fig5", 1), f8 = run("fig8", 1);
  const auto sup = [](const RunResult& r) { return r.number("suppressed") == 1.0; };
  const auto line = [&](const RunResult& r) {
    return std::string(sup(r) ? "suppressed" : "lost") + ", tbar_half " + fmt(r.number("tbar_half"), 2);
  };
  paper.rows.push_back({"Fig. 3: 64A006, 4 deg, Te 0.4 pi (seed 1)", "fails", "not suppressed", line(f3),
                        !sup(f3), case_command("paper_euler")});
  paper.rows.push_back({"Fig. 4: 64A006, 2 deg, Te 0.4 pi (seed 1)", "suppressed", "suppressed", line(f4),
                        sup(f4), case_command("paper_euler")});
  paper.rows.push_back({"Fig. 5: 64A006, 4 deg, Te 0.8 pi (seed 1)", "suppressed", "suppressed", line(f5),
                        sup(f5), case_command("paper_euler")});
  int s6 = 0, s7 = 0, slower = 0, both = 0;
  bool crossing = false;
  for (int seed = 1; seed <= 5; ++seed) {
    const RunResult r6 = run("fig6", seed), r7 = run("fig7", seed);
    if (sup(r6)) {
      ++s6;
      crossing = crossing || r6.number("shock_crosses_hinge") == 1.0;
    }
    if (sup(r7)) ++s7;
    if (sup(r6) && sup(r7)) {
      ++both;
      if (r7.number("tbar_half") > r6.number("tbar_half")) ++slower;
    }
  }
  paper.rows.push_back({"Fig. 6: 0012, Ubar 4.0 (seeds 1-5)", "suppressed, the shock moving about the hinge",
                        "at least 3 of 5 seeds, the shock crossing the hinge",
                        std::to_string(s6) + " of 5" +
                            (crossing ? ", shock crosses the hinge" : ", shock does not cross the hinge"),
                        s6 >= 3 && crossing, case_command("paper_euler")});
  paper.rows.push_back(
      {"Fig. 7: 0012, hinge 85 % (seeds 1-5)", "suppressed, more slowly than Fig. 6",
       "suppressed in every seed, slower where both suppress",
       std::to_string(s7) + " of 5; slower in " + std::to_string(slower) + " of " + std::to_string(both),
       s7 == 5 && slower == both, case_command("paper_euler")});
  const RunResult s4 = run("fig4", 1, true), s8 = run("fig8", 1, true);
  paper.rows.push_back(
      {"Fig. 8: delta_n 0.75 (seed 1; angle drive, and spring drive)", "suppressed, more slowly than Fig. 4",
       "a larger tbar_half than Fig. 4",
       "angle drive: " + line(f8) + " (Fig. 4: " + fmt(f4.number("tbar_half"), 2) + "); spring drive: " +
           fmt(s8.number("tbar_half"), 2) + " (Fig. 4: " + fmt(s4.number("tbar_half"), 2) + ")",
       sup(f8) && f8.number("tbar_half") > f4.number("tbar_half"), case_command("paper_euler")});
  const double p21 = hp(f4, "power_coefficient_at_tbar"), pav = hp(f4, "average_power_coefficient");
  paper.rows.push_back({"Figs. 9-10: Fig. 4's power at tbar 21, sea level, 10-ft chord (hp/ft)", "0.20",
                        "within a factor 10", fmt(p21), std::abs(p21) > 0.02 && std::abs(p21) < 2.0,
                        case_command("paper_euler")});
  paper.rows.push_back({"Figs. 9-10: Fig. 4's average power (hp/ft)", "0.164 over tbar 16.6-28",
                        "within a factor 10",
                        fmt(pav) + " over tbar " + fmt(f4.number("tbar_half_start"), 2) + "-" +
                            fmt(f4.number("tbar_half_end"), 2),
                        std::abs(pav) > 0.0164 && std::abs(pav) < 1.64, case_command("paper_euler")});
}

void regression_slow(Table& t) {
  {
    const Case c = preset("fig4");
    const analysis::StaticDivergence d = analysis::euler_static_divergence(c, {});
    t.rows.push_back(
        {"64A006 at M 0.85, paper mesh, mu 35.05 (tuned): static divergence Ubar_D",
         "2.9906, recorded by this engine (mu from scripts/calibrate-64a006-mu); no published value",
         "within 1 %", fmt(d.ubar), std::abs(d.ubar / 2.9906 - 1.0) <= 0.01,
         "test `StaticDivergenceEuler.Regression*`"});
  }
  Case c = preset("open_loop_64a006");
  c.flow.aero_model = simulation::AeroModel::euler;
  c.numerics.scheme = simulation::TimeScheme::dual_time;
  c.timeline.stop_alpha_deg = 10.0;
  c.kind = simulation::CaseKind::flutter;
  c.speed.ubar = 2.8;
  c.timeline.tbar_end = 6.0;
  const double u = runs::run_case(simulation::ValidatedCase::validate(c)).number("flutter_ubar");
  t.rows.push_back(
      {"64A006 at M 0.85, paper mesh, Euler: flutter Ubar_F",
       "2.5, the target mu 35.05 was tuned to (scripts/calibrate-64a006-mu); the paper: Ubar 3.0 is ~20 % "
       "above flutter",
       "within 5 %", fmt(u), std::abs(u / 2.5 - 1.0) <= 0.05, "test `PaperSectionsEuler.Regression*`"});
}

// ---------------------------------------------------------------------------------------------
// The DISABLED_ tests: the paper's claims this engine does not reproduce, with their comments.

std::string not_reproduced(const std::string& source_dir) {
  std::ostringstream out;
  for (const char* file :
       {"tests/slow/closed_loop_euler_test.cpp", "tests/validation/closed_loop_theodorsen_test.cpp",
        "tests/validation/closed_loop_suppression_map_test.cpp"}) {
    std::ifstream in(source_dir + "/" + file);
    std::string line, comment;
    const std::regex test_line(R"(^TEST\((\w+),\s*DISABLED_(\w+)\))");
    std::smatch m;
    while (std::getline(in, line)) {
      if (line.rfind("//", 0) == 0) {
        comment.append(comment.empty() ? "" : " ")
            .append(line.substr(line.size() > 2 && line[2] == ' ' ? 3 : 2));
        continue;
      }
      if (std::regex_search(line, m, test_line))
        out << "- `" << m[1] << ".DISABLED_" << m[2] << "` (" << file << "): " << comment << "\n";
      comment.clear();
    }
  }
  return out.str();
}

// ---------------------------------------------------------------------------------------------

std::string escape_cell(std::string s) {
  std::string out;
  for (char ch : s) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

std::string render(const Table& t) {
  std::ostringstream out;
  out << "### " << t.title << "\n\n";
  if (!t.intro.empty()) out << t.intro << "\n\n";
  out << "| case | reference (source) | band | flutterlab | result | command |\n|---|---|---|---|---|---|\n";
  for (const Row& r : t.rows)
    out << "| " << escape_cell(r.claim) << " | " << escape_cell(r.reference) << " | " << escape_cell(r.band)
        << " | " << escape_cell(r.value) << " | " << (r.pass ? "pass" : "**fail**") << " | " << r.command
        << " |\n";
  return out.str() + "\n";
}

struct CaseSet {
  const char* id;
  bool slow;
  std::function<void(std::vector<Table>&)> run;
};

const std::string fast_begin =
    "<!-- begin fast: generated by scripts/validate, checked by ctest "
    "validation.report_is_current -->";
const std::string fast_end = "<!-- end fast -->";
const std::string slow_begin =
    "<!-- begin slow: generated by scripts/validate --slow, checked by ctest "
    "validation.report_slow_is_current (label slow) -->";
const std::string slow_end = "<!-- end slow -->";

std::string block(const std::string& text, const std::string& begin, const std::string& end) {
  const std::size_t b = text.find(begin), e = text.find(end);
  if (b == std::string::npos || e == std::string::npos || e < b) return "";
  return text.substr(b, e + end.size() - b);
}

int usage() {
  std::cerr
      << "usage: flutterlab_validate [--slow] [--case ID] [--write FILE | --check FILE] [--source-dir DIR]\n";
  return 2;
}

}  // namespace
}  // namespace flutterlab

int main(int argc, char** argv) {
  using namespace flutterlab;
  bool slow = false;
  std::string only, write_file, check_file, source_dir = FLUTTERLAB_SOURCE_DIR;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--slow")
      slow = true;
    else if (a == "--case")
      only = next();
    else if (a == "--write")
      write_file = next();
    else if (a == "--check")
      check_file = next();
    else if (a == "--source-dir")
      source_dir = next();
    else
      return usage();
  }

  // The tables in their order; a case set adds rows to the tables it names.
  Table published{
      "Published references", "Each row is asserted with the same band by a test in tests/validation.", {}};
  Table seeds{"Claims over learning seeds",
              "A claim that holds in most runs is checked over learning seeds 1-20, not for picked seeds.",
              {}};
  Table paper_t{
      "The paper's Figs. 3-10 with Theodorsen's aerodynamics (20 learning seeds)",
      "Theodorsen's incompressible model is not the paper's transonic flow: its flutter grows about four "
      "times faster at Ubar 3.0 (docs/control.md). A figure counts as reproduced when most seeds do what "
      "the paper's one run did.",
      {}};
  Table regression{
      "Regression checks (values this project produced or tuned, not published ones)",
      "These show that a recorded value still comes out; they are named Regression* and labelled "
      "`regression` in ctest.",
      {}};
  Table published_s{
      "Published references (slow: Euler flutter searches and sweeps)",
      "Each row is asserted with the same band by a test in tests/validation (minutes each on two "
      "shared cores) or tests/slow.",
      {}};
  Table paper_e{
      "The paper's Figs. 3-10 with Euler aerodynamics on the paper mesh",
      "The paper's runs as its presets give them, learning seed 1 (the paper's sequence is not known); Figs. "
      "6 and 7 over seeds 1-5. Rows that fail are the claims not reproduced (the DISABLED_ tests listed "
      "with the fast cases).",
      {}};
  Table isogai_t{"Isogai's case A, the transonic dip", "", {}};
  Table regression_s{"Regression checks (slow)", "", {}};

  std::vector<CaseSet> sets = {
      {"steady_0012", false, [&](auto&) { steady_cases(published); }},
      {"divergence_m03", false, [&](auto&) { divergence_low_mach(published); }},

      {"classical_jones", false, [&](auto&) { classical_flutter(published); }},
      {"scaling_example", false, [&](auto&) { scaling_example(published); }},
      {"paper_theodorsen", false, [&](auto&) { seed_claims(seeds, paper_t); }},
      {"regression", false, [&](auto&) { regression_cases(regression); }},
      {"flutter_m03", true, [&](auto&) { low_mach_flutter(published_s); }},
      {"isogai_coarse", true, [&](auto&) { isogai(isogai_t, false); }},
      {"paper_euler", true, [&](auto&) { paper_euler(paper_e); }},
      {"isogai_paper", true, [&](auto&) { isogai(isogai_t, true); }},
      {"regression_slow", true, [&](auto&) { regression_slow(regression_s); }},
  };
  std::vector<Table> unused;
  bool known = only.empty();
  for (const CaseSet& s : sets) {
    const bool wanted = only.empty() ? (!s.slow || slow) : only == s.id;
    if (!wanted) continue;
    known = true;
    std::cerr << "flutterlab_validate: " << s.id << "\n";
    s.run(unused);
  }
  if (!known) {
    std::cerr << "flutterlab_validate: no case " << only << "; cases:";
    for (const CaseSet& s : sets) std::cerr << " " << s.id;
    std::cerr << "\n";
    return 2;
  }

  std::string fast_text, slow_text;
  bool fast_rows = false, slow_rows = false;
  for (const Table* t : {&published, &seeds, &paper_t, &regression})
    if (!t->rows.empty()) fast_text += render(*t), fast_rows = true;
  if (only.empty())
    fast_text +=
        "### Not reproduced\n\nThe paper's claims kept as DISABLED_ tests (run them with "
        "`--gtest_also_run_disabled_tests`; gtest reports them on every run):\n\n" +
        not_reproduced(source_dir) + "\n";
  for (const Table* t : {&published_s, &isogai_t, &paper_e, &regression_s})
    if (!t->rows.empty()) slow_text += render(*t), slow_rows = true;
  fast_text = fast_begin + "\n\n" + fast_text + fast_end;
  slow_text = slow_begin + "\n\n" + slow_text + slow_end;

  if (!only.empty() || (write_file.empty() && check_file.empty())) {  // print, write nothing
    if (fast_rows || only.empty()) std::cout << fast_text << "\n";
    if (slow_rows) std::cout << slow_text << "\n";
    return 0;
  }
  if (!check_file.empty()) {
    std::ifstream in(check_file);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string committed = ss.str();
    int rc = 0;
    const auto compare = [&](const std::string& now, const std::string& begin, const std::string& end) {
      const std::string then = block(committed, begin, end);
      if (then == now) return;
      rc = 1;
      std::cerr << check_file << " is not what the code gives now (run scripts/validate"
                << (slow ? " --slow" : "") << " and commit it).\n--- committed\n"
                << then << "\n--- now\n"
                << now << "\n";
    };
    compare(slow ? slow_text : fast_text, slow ? slow_begin : fast_begin, slow ? slow_end : fast_end);
    if (rc == 0) std::cout << check_file << ": the " << (slow ? "slow" : "fast") << " block is current\n";
    return rc;
  }
  // --write: a header, the fast block, the slow block (recomputed with --slow, else kept).
  std::string old;
  {
    std::ifstream in(write_file);
    std::stringstream ss;
    ss << in.rdbuf();
    old = ss.str();
  }
  std::string slow_kept = slow ? slow_text : block(old, slow_begin, slow_end);
  if (slow_kept.empty())
    slow_kept = slow_begin + "\n\n(not generated yet: `scripts/validate --slow`)\n\n" + slow_end;
  std::ofstream out(write_file);
  out << "# Validation\n\n"
         "What flutterlab is checked against: published data (with the source of each number), the\n"
         "claims that hold over learning seeds, the paper's figures, and the regression checks that only\n"
         "show that a value the project recorded still comes out. Generated by `scripts/validate` (the fast\n"
         "cases, seconds) and `scripts/validate --slow` (the Euler flutter searches, sweeps and paper-mesh\n"
         "closed loops, 36 minutes on the two shared cores); do not edit the tables by hand. The test\n"
         "`validation.report_is_current` (default suite) fails when the fast tables here are not what the\n"
         "code gives now, `validation.report_slow_is_current` (label slow) the same for the slow ones. Each\n"
         "row's command reruns that case and prints its rows.\n\n"
         "## Fast cases (default suite)\n\n"
      << fast_text << "\n\n## Slow cases (`scripts/validate --slow`, ctest label slow)\n\n"
      << slow_kept << "\n";
  return 0;
}
