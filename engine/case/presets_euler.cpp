#include "engine/case/presets.hpp"

namespace flutterlab::simulation {

// Steady NACA 0012 cases of docs/design.md 7 and docs/validation.md (AGARD AR-211 / Jameson-Schmidt-Turkel
// inviscid results) and the AGARD CT5 pitching case (AGARD R-702, Landon 1982).
std::vector<Preset> euler_presets() {
  std::vector<Preset> p;
  auto steady = [](double mach, double alpha_deg) {
    Case c;
    c.kind = CaseKind::steady;
    c.airfoil.name = "NACA0012";
    c.mesh.preset = "paper";
    c.flow.mach = mach;
    c.flow.alpha_deg = alpha_deg;
    return c;
  };
  p.push_back({"naca0012_m080_a125", "NACA 0012, M 0.80, alpha 1.25 deg: transonic, shocks on both surfaces.",
               steady(0.80, 1.25)});
  p.push_back(
      {"naca0012_m050_a125", "NACA 0012, M 0.50, alpha 1.25 deg: subsonic, Cl 0.1798.", steady(0.50, 1.25)});
  p.push_back(
      {"naca0012_m085_a100", "NACA 0012, M 0.85, alpha 1 deg: strong transonic shocks.", steady(0.85, 1.0)});
  {
    Case c;
    c.kind = CaseKind::forced;
    c.airfoil.name = "NACA0012";
    c.mesh.preset = "paper";
    c.flow.mach = 0.755;
    c.flow.alpha_deg = 0.0;
    c.motion.pitch_mean_deg = 0.016;
    c.motion.pitch_amplitude_deg = 2.51;
    c.motion.pitch_axis_x_over_c = 0.25;
    c.motion.reduced_frequency = 0.0814;
    // Five cycles: the start's transient has decayed (the first harmonic of Cl per cycle on the
    // paper mesh: 0.3699, 0.3726, 0.3722, 0.3717, 0.3718, 0.3719 for cycles 2-7; docs/engine.md,
    // "Third-order time steps").
    c.motion.cycles = 5.0;
    // Forced runs: steps per cycle (dual time). BDF3 at 28 steps from U_n on every level keeps the
    // first harmonics of Cl and Cm within 0.002 % and 0.17 % of the converged answer (160 steps, a
    // 6-order inner drop), in 0.53 s per cycle on the paper mesh; BDF2 needed 80 steps, 0.82 s, for
    // 0.07 % and 0.04 % (docs/engine.md, "Third-order time steps").
    c.numerics.time_order = 3;
    c.numerics.steps_per_tbar = 28;
    c.numerics.subiteration_start = SubiterationStart::previous;
    p.push_back(
        {"agard_ct5",
         "AGARD CT5: NACA 0012 pitching about the quarter chord, M 0.755, alpha 0.016 + 2.51 sin(k s), "
         "k 0.0814 (AGARD R-702).",
         c});
  }
  return p;
}

}  // namespace flutterlab::simulation
