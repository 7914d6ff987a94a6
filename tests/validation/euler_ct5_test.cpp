// AGARD CT5 (AGARD R-702, Landon 1982): NACA 0012 pitching about the quarter chord, M 0.755,
// alpha = 0.016 + 2.51 sin(k s) deg, k = 0.0814. Checks of AGARD R-702 (docs/design.md 7) that need
// no tabulated data: periodic after two cycles, Cl loop nearly antisymmetric, lift lags incidence,
// and the explicit and dual-time schemes agree.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <variant>

#include "engine/case/presets.hpp"
#include "engine/runs/run_case.hpp"

namespace flutterlab {
namespace {

simulation::Case ct5(const char* mesh, simulation::TimeScheme scheme) {
  simulation::Case c = simulation::find_preset("agard_ct5")->value;
  c.mesh.preset = mesh;
  c.numerics.scheme = scheme;
  c.motion.cycles = 3.0;
  return c;
}

// Cl at cycle time tbar, linearly interpolated in a history.
double cl_at(const simulation::TimeHistory& h, double tbar) {
  const auto it = std::lower_bound(h.tbar.begin(), h.tbar.end(), tbar);
  const std::size_t k =
      std::clamp<std::size_t>(static_cast<std::size_t>(it - h.tbar.begin()), 1, h.size() - 1);
  const double f = (tbar - h.tbar[k - 1]) / (h.tbar[k] - h.tbar[k - 1]);
  return h.cl[k - 1] + f * (h.cl[k] - h.cl[k - 1]);
}

TEST(AgardCt5Validation, DualTimeOnPaperMeshIsPeriodicAntisymmetricAndLagging) {
  const simulation::RunResult r = runs::run_case(
      simulation::ValidatedCase::validate(ct5("paper", simulation::TimeScheme::dual_time)), {});
  const double cl_max = r.number("cl_max"), cl_min = r.number("cl_min");
  const double amplitude = 0.5 * (cl_max - cl_min);
  EXPECT_LT(r.number("periodicity"), 0.03);  // third cycle against the second
  EXPECT_LT(std::abs(cl_max + cl_min), 0.05 * amplitude);
  EXPECT_GT(amplitude, 0.25);
  EXPECT_LT(amplitude, 0.45);
  // Lift lags incidence: in the last cycle Cl peaks after alpha (tbar 2.25) and before tbar 2.5.
  const simulation::TimeHistory& h = *r.history;
  std::size_t k_max = 0;
  for (std::size_t k = 0; k < h.size(); ++k)
    if (h.tbar[k] >= 2.0 && (k_max == 0 || h.cl[k] > h.cl[k_max])) k_max = k;
  EXPECT_GT(h.tbar[k_max], 2.25);
  EXPECT_LT(h.tbar[k_max], 2.5);
  RecordProperty("cl_max", std::to_string(cl_max));
  RecordProperty("cl_min", std::to_string(cl_min));
  RecordProperty("cm_max", std::to_string(r.number("cm_max")));
  RecordProperty("cm_min", std::to_string(r.number("cm_min")));
}

// The two unsteady schemes solve the same equations: on the coarse mesh (the time discretisation
// is what is compared) the dual-time Cl history stays within 2 % of the Cl amplitude of the
// explicit one over the third cycle.
TEST(AgardCt5Validation, ExplicitAndDualTimeSchemesGiveTheSameLiftHistory) {
  const simulation::RunResult e = runs::run_case(
      simulation::ValidatedCase::validate(ct5("coarse", simulation::TimeScheme::explicit_rk)), {});
  const simulation::RunResult d = runs::run_case(
      simulation::ValidatedCase::validate(ct5("coarse", simulation::TimeScheme::dual_time)), {});
  const double amplitude = 0.5 * (e.number("cl_max") - e.number("cl_min"));
  double worst = 0.0;
  const simulation::TimeHistory& hd = *d.history;
  for (std::size_t k = 0; k < hd.size(); ++k)
    if (hd.tbar[k] >= 2.0) worst = std::max(worst, std::abs(hd.cl[k] - cl_at(*e.history, hd.tbar[k])));
  EXPECT_LT(worst, 0.02 * amplitude);
  EXPECT_LT(e.number("periodicity"), 0.03);
}

}  // namespace
}  // namespace flutterlab
