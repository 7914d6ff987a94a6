// Closed-loop flutter suppression with Theodorsen's aerodynamics (Jones finite state): the paper's
// controller on a plant that flutters in the same test. Fast (tens of ms per run), label validation.
//
// Theodorsen's incompressible theory is not the paper's transonic Euler flow: with the preset's
// mu = 35.05 (calibrated to the Euler flutter speed 2.5) the 64A006 section flutters here at
// Ubar 2.851 with the flap held by the actuator (k-method, 2 DOF), so the fig4 preset's Ubar = 3.0
// is 5 % above it (with Euler, 20 %). The rate law is the paper's (1 deg per c sqrt(gamma) / a_inf,
// i.e. pi Ubar / (M sqrt(gamma)) deg per tbar).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "engine/case/case_fields.hpp"
#include "engine/case/presets.hpp"
#include "engine/case/validate.hpp"
#include "engine/core/types.hpp"
#include "engine/runs/run_case.hpp"
#include "engine/simulation/coupled_run.hpp"
#include "tests/support/notes.hpp"
#include "tests/validation/closed_loop_ensemble.hpp"

namespace flutterlab {
namespace {

using simulation::Case;
using simulation::RunResult;

double paper_rate(double mach, double ubar) { return pi * ubar / (mach * std::sqrt(gamma_air)); }

Case theodorsen_fig4(double ubar) {
  const simulation::Preset* p = simulation::find_preset("fig4");
  EXPECT_NE(p, nullptr);
  Case c = p->value;
  c.flow.aero_model = simulation::AeroModel::theodorsen;  // the preset is an Euler run
  c.speed.ubar = ubar;
  c.actuator.rate_deg_per_tbar = paper_rate(c.flow.mach, ubar);
  return c;
}

/// Open-loop growth rate per tbar of the pitch response with the flap held at zero by the actuator:
/// the log of the ratio of the largest |alpha| in tbar 30-40 and in tbar 10-20, over 20 tbar.
double open_loop_growth_per_tbar(const Case& c) {
  simulation::CoupledRunOptions o;
  o.tbar_end = 40.0;
  simulation::CoupledRun run(simulation::make_aerodynamic_model(c, structure::FlapMode::driven), o);
  structure::SectionState s;
  s.q(1) = 0.5 * deg_to_rad;
  run.initialize(s);
  run.advance_to_end();
  const simulation::TimeHistory& h = run.history();
  double early = 0, late = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    if (h.tbar[i] >= 10 && h.tbar[i] < 20) early = std::max(early, std::abs(h.alpha_deg[i]));
    if (h.tbar[i] >= 30) late = std::max(late, std::abs(h.alpha_deg[i]));
  }
  return std::log(late / early) / 20.0;
}

double summary(const RunResult& r, const char* name) {
  const simulation::SummaryValue* v = r.find(name);
  EXPECT_NE(v, nullptr) << name;
  if (v == nullptr) return std::nan("");
  if (const bool* b = std::get_if<bool>(v)) return *b ? 1.0 : 0.0;
  return std::get<double>(*v);
}

TEST(ClosedLoopTheodorsen, TheOpenLoopFluttersAtThePaperSpeed) {
  EXPECT_GT(open_loop_growth_per_tbar(theodorsen_fig4(3.0)), 0.05)
      << "the open loop must flutter at this speed";
}

/// Every run's timeline: learning for 24 samples of 0.2 tbar, the perturbation 48 samples later.
void expect_timeline(const RunResult& r) {
  EXPECT_NEAR(summary(r, "perturbation_tbar"), 72 * 0.2, 1e-12);
  EXPECT_NEAR(summary(r, "learning_end_tbar"), 24 * 0.2, 1e-12);
}

/// What a suppressed run must show: halved within 10 tbar, the flap within its limit, the response at
/// the end a small fraction of its peak after the perturbation.
void expect_suppressed_run(const RunResult& r) {
  const double t_half = summary(r, "tbar_half");
  EXPECT_GT(t_half, 0.0);
  EXPECT_LT(t_half, 10.0);
  EXPECT_LE(summary(r, "peak_beta_deg"), 2.0 + 1e-12);
  const simulation::TimeHistory& h = *r.history;
  double last_tbar = 0;
  for (std::size_t i = 0; i < h.size(); ++i)
    if (h.tbar[i] > h.tbar.back() - 2.0) last_tbar = std::max(last_tbar, std::abs(h.alpha_deg[i]));
  EXPECT_LT(last_tbar, 0.5 * summary(r, "alpha_peak_after_perturbation_deg"));
}

/// Runs fig4 with Theodorsen's aerodynamics for learning seeds first .. first + n - 1 and counts the
/// suppressed runs; each suppressed run is checked as above.
int suppressed_of_seeds(int first, int n) {
  int suppressed = 0;
  for (int seed = first; seed < first + n; ++seed) {
    SCOPED_TRACE("learning seed " + std::to_string(seed));
    Case c = theodorsen_fig4(3.0);
    c.controller.seed = seed;
    const RunResult r = runs::run_case(simulation::ValidatedCase::validate(c), {});
    expect_timeline(r);
    if (summary(r, "suppressed") == 1.0) {
      ++suppressed;
      expect_suppressed_run(r);
    }
  }
  return suppressed;
}

// The claim "the loop suppresses the flutter" holds in most learning seeds, not all (the random
// learning motion decides some runs), so it is tested over an ensemble, not for picked seeds: at
// least k of seeds 1-20, k from the measured rate with the margin stated in closed_loop_ensemble.hpp.
TEST(ClosedLoopTheodorsen, SuppressesInAtLeastKOfTwentyLearningSeeds) {
  const int suppressed = suppressed_of_seeds(1, 20);
  std::printf("fig4, Theodorsen, Ubar 3.0: suppressed in %d of learning seeds 1-20 (k = %d)\n", suppressed,
              closed_loop_ensemble::fig4_theodorsen_k20);
  EXPECT_GE(suppressed, closed_loop_ensemble::fig4_theodorsen_k20);
}

TEST(ClosedLoopTheodorsen, WithoutControlTheSameRunDiverges) {
  // The controller never engages (learning lasts the whole run, with no random motion after a kick):
  // the same plant, seen through the same loop, grows.
  Case c = theodorsen_fig4(3.0);
  c.controller.learning_samples = 10000;
  const RunResult r = runs::run_case(simulation::ValidatedCase::validate(c), {});
  EXPECT_EQ(summary(r, "suppressed"), 0.0);
  EXPECT_GT(summary(r, "peak_alpha_deg"), 10.0);
}

TEST(ClosedLoopTheodorsen, FlapStaysWithinPositionAndRateLimits) {
  const Case c = theodorsen_fig4(3.0);
  const RunResult r = runs::run_case(simulation::ValidatedCase::validate(c), {});
  const simulation::TimeHistory& h = *r.history;
  const double rate_deg_per_tbar = c.actuator.rate_deg_per_tbar;
  for (std::size_t i = 0; i < h.size(); ++i) {
    ASSERT_LE(std::abs(h.beta_deg[i]), c.actuator.beta_max_deg + 1e-9) << h.tbar[i];
    if (i > 0) {
      const double rate = (h.beta_deg[i] - h.beta_deg[i - 1]) / (h.tbar[i] - h.tbar[i - 1]);
      ASSERT_LE(std::abs(rate), rate_deg_per_tbar * (1 + 1e-9)) << h.tbar[i];
    }
  }
  // The learning commands stay within 0.8 deg, and the command is held one sample (delay).
  const simulation::ResultTable* samples = r.table("samples");
  ASSERT_NE(samples, nullptr);
  for (std::size_t k = 0; k < samples->rows.size(); ++k) {
    if (k < 24) {
      ASSERT_LE(std::abs(samples->rows[k][3]), 0.8 + 1e-12);
    }
    if (k > 0) {
      ASSERT_EQ(samples->rows[k][4], samples->rows[k - 1][3]);
    }
  }
}

TEST(ClosedLoopTheodorsen, RunIsReproducibleForASeedAndDiffersForAnother) {
  Case c = theodorsen_fig4(3.0);
  const RunResult a = runs::run_case(simulation::ValidatedCase::validate(c), {}),
                  b = runs::run_case(simulation::ValidatedCase::validate(c), {});
  ASSERT_EQ(a.history->size(), b.history->size());
  for (std::size_t i = 0; i < a.history->size(); ++i)
    ASSERT_EQ(a.history->alpha_deg[i], b.history->alpha_deg[i]);
  c.controller.seed = 3;
  const RunResult other = runs::run_case(simulation::ValidatedCase::validate(c), {});
  EXPECT_NE(other.history->alpha_deg[200], a.history->alpha_deg[200]);
}

TEST(ClosedLoopTheodorsen, HingeCorrectionWithAnAngleDriveScalesOnlyTheHingeMomentAndSaysSo) {
  // Fig. 8's delta_n = 0.75 against Fig. 4: the angle drive sets the flap whatever its hinge moment,
  // so the motion is the same to the bit and Ch (and the power) are 0.75 of Fig. 4's; the result says
  // so. With the spring drive the hinge moment loads the flap and the motion differs.
  Case c4 = theodorsen_fig4(3.0), c8 = c4;
  c8.structure.hinge_correction = 0.75;
  const RunResult r4 = runs::run_case(simulation::ValidatedCase::validate(c4), {}),
                  r8 = runs::run_case(simulation::ValidatedCase::validate(c8), {});
  const simulation::TimeHistory &h4 = *r4.history, &h8 = *r8.history;
  ASSERT_EQ(h4.size(), h8.size());
  double largest_ch = 0.0;
  for (std::size_t i = 0; i < h4.size(); ++i) {
    ASSERT_EQ(h8.alpha_deg[i], h4.alpha_deg[i]) << h4.tbar[i];
    ASSERT_EQ(h8.beta_deg[i], h4.beta_deg[i]) << h4.tbar[i];
    ASSERT_NEAR(h8.ch[i], 0.75 * h4.ch[i], 1e-15) << h4.tbar[i];
    largest_ch = std::max(largest_ch, std::abs(h4.ch[i]));
  }
  EXPECT_GT(largest_ch, 1e-4);
  EXPECT_TRUE(test_support::has_note(r8.notes, "hinge_correction"));
  EXPECT_FALSE(test_support::has_note(r4.notes, "hinge_correction"));

  c4.actuator.drive = c8.actuator.drive = simulation::ActuatorDrive::spring;
  c4.timeline.tbar_end = c8.timeline.tbar_end = 8.0;  // learning and the first engaged samples
  const RunResult s4 = runs::run_case(simulation::ValidatedCase::validate(c4), {}),
                  s8 = runs::run_case(simulation::ValidatedCase::validate(c8), {});
  EXPECT_FALSE(test_support::has_note(s8.notes, "hinge_correction"));
  double largest_difference = 0.0;
  for (std::size_t i = 0; i < s4.history->size(); ++i)
    largest_difference =
        std::max(largest_difference, std::abs(s8.history->beta_deg[i] - s4.history->beta_deg[i]));
  EXPECT_GT(largest_difference, 1e-3);  // deg
}

TEST(ClosedLoopTheodorsen, PaperPresetsAreEulerRuns) {
  // fig3 ... fig8 are the paper's Euler runs (the user can override flow.aero_model to theodorsen).
  for (const char* name : {"fig3", "fig4", "fig5", "fig6", "fig7", "fig8"}) {
    const simulation::Preset* p = simulation::find_preset(name);
    ASSERT_NE(p, nullptr) << name;
    EXPECT_TRUE(simulation::validate(p->value).empty()) << name;
    EXPECT_EQ(p->value.flow.aero_model, simulation::AeroModel::euler);
  }
}

TEST(PaperPresets, CarryThePapersParameters) {
  const auto get = [](const char* n) { return simulation::find_preset(n)->value; };
  EXPECT_EQ(get("fig3").actuator.beta_max_deg, 4.0);
  EXPECT_EQ(get("fig4").actuator.beta_max_deg, 2.0);
  EXPECT_NEAR(get("fig5").controller.sample_period_tau, 0.8 * pi, 1e-15);
  EXPECT_NEAR(get("fig4").controller.sample_period_tau, 0.4 * pi, 1e-15);
  EXPECT_NEAR(get("fig4").actuator.rate_deg_per_tbar, 9.37105, 5e-5);      // 1 deg per c sqrt(gamma)/a_inf
  EXPECT_NEAR(get("fig4").actuator.rate_deg_per_tbar * 0.2, 1.874, 5e-4);  // deg per Te1 (paper 1.87)
  EXPECT_EQ(get("fig6").airfoil.name, "NACA0012");
  EXPECT_EQ(get("fig6").structure.mu, 75.0);
  EXPECT_EQ(get("fig6").sensor.x_over_c, 0.6);
  EXPECT_EQ(get("fig4").sensor.x_over_c, 0.5);
  EXPECT_EQ(get("fig6").structure.c_beta, 0.5);
  EXPECT_NEAR(get("fig7").structure.c_beta, 0.7, 1e-15);  // hinge at 85 % chord
  EXPECT_EQ(get("fig8").structure.hinge_correction, 0.75);
  EXPECT_EQ(get("fig8").actuator.beta_max_deg, 2.0);
  EXPECT_EQ(get("fig8").airfoil.name, "NACA64A006");
  // Parameters the paper leaves open are the same in every preset.
  for (const char* n : {"fig3", "fig5", "fig6", "fig7", "fig8"}) {
    EXPECT_EQ(get(n).controller.arma_order_m, get("fig4").controller.arma_order_m);
    EXPECT_EQ(get(n).controller.forgetting_factor, get("fig4").controller.forgetting_factor);
    EXPECT_EQ(get(n).controller.initial_covariance, get("fig4").controller.initial_covariance);
    EXPECT_EQ(get(n).sensor.filter_cutoff_over_nyquist, get("fig4").sensor.filter_cutoff_over_nyquist);
  }
}

}  // namespace
}  // namespace flutterlab
