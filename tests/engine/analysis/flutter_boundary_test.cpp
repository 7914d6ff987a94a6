// Kinds response, flutter and flutter_sweep with Theodorsen aerodynamics through run_case; the
// open-loop presets; the Euler combinations not in this build.
#include "engine/analysis/flutter_boundary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <variant>

#include "engine/analysis/damping.hpp"
#include "engine/case/case_section.hpp"
#include "engine/case/presets.hpp"
#include "engine/core/errors.hpp"
#include "engine/linear_aero/classical_flutter.hpp"
#include "engine/runs/flutter.hpp"
#include "engine/runs/flutter_sweep.hpp"
#include "engine/runs/point_decomposition.hpp"
#include "engine/runs/run_case.hpp"
#include "engine/simulation/coupled_run.hpp"
#include "engine/structure/typical_section.hpp"

namespace sim = flutterlab::simulation;
namespace runs = flutterlab::runs;
namespace an = flutterlab::analysis;
namespace st = flutterlab::structure;
namespace la = flutterlab::linear_aero;
using flutterlab::pi;

namespace {
double number(const sim::RunResult& r, const std::string& name) {
  const sim::SummaryValue* v = r.find(name);
  if (v == nullptr || !std::holds_alternative<double>(*v)) {
    ADD_FAILURE() << "no number " << name;
    return std::nan("");
  }
  return std::get<double>(*v);
}
sim::Case preset(const char* name) {
  const sim::Preset* p = sim::find_preset(name);
  EXPECT_NE(p, nullptr) << name;
  return p ? p->value : sim::Case{};
}
}  // namespace

TEST(ResponseKind, GrowthRateFitEqualsExactEigenvalue) {
  sim::Case c = preset("open_loop_64a006");
  const sim::RunResult r = runs::run_case(sim::ValidatedCase::validate(c));
  EXPECT_NEAR(number(r, "growth_rate_per_tbar"), number(r, "exact_growth_rate_per_tbar"), 1e-6);
  EXPECT_NEAR(number(r, "frequency_ratio"), number(r, "exact_frequency_ratio"), 1e-6);
  EXPECT_GT(number(r, "damping_fit_confidence"), 0.999);
  EXPECT_NEAR(number(r, "log_decrement_growth_rate_per_tbar"), number(r, "growth_rate_per_tbar"), 0.02);
  ASSERT_TRUE(r.history.has_value());
  EXPECT_EQ(r.history->size(), 2001u);  // 100 steps per tbar over 20 tbar, plus tbar = 0
}

TEST(ResponseKind, OpenLoopFluttersAboveTheFlutterSpeed) {
  sim::Case c = preset("open_loop_64a006");  // Ubar 3.0, 20 % above its Theodorsen flutter speed
  const sim::RunResult r = runs::run_case(sim::ValidatedCase::validate(c));
  EXPECT_GT(number(r, "growth_rate_per_tbar"), 0.0);
  EXPECT_TRUE(std::get<bool>(*r.find("unstable")));
  c.speed.ubar = 2.4;  // 20 % below the paper's condition
  EXPECT_LT(number(runs::run_case(sim::ValidatedCase::validate(c)), "growth_rate_per_tbar"), 0.0);
}

TEST(ResponseKind, WindOffFrequenciesEqualEigenvaluesOfMassAndStiffness) {
  // Isogai's section (a -2, x_alpha 1.8, r_alpha^2 3.48, omega_h/omega_alpha 1), flap driven and held
  // at zero: the 2-DOF structure. The pencil on its free response gives 0.7134 and 5.3377.
  st::SectionParameters s;
  s.a_h = -2.0;
  s.x_alpha = 1.8;
  s.r_alpha = std::sqrt(3.48);
  s.omega_h_over_omega_alpha = 1.0;
  sim::CoupledRunOptions o;
  o.tbar_end = 10.0;
  sim::CoupledRun run(sim::make_wind_off_model(s, st::FlapMode::driven), o);
  st::SectionState s0;
  s0.q << 0.05, 0.02, 0.0;
  run.initialize(s0);
  run.advance_to_end();
  const sim::TimeHistory& h = run.history();
  const an::DampingFit fit = an::fit_damped_sinusoids({h.xi, h.alpha_deg}, run.dtau());
  const Eigen::VectorXd w = st::natural_frequencies(s, 2);
  int matched = 0;
  for (const an::DampedMode& m : fit.modes)
    for (int i = 0; i < 2; ++i)
      if (std::abs(m.frequency - w(i)) < 1e-8 && std::abs(m.growth_rate) < 1e-9) ++matched;
  EXPECT_EQ(matched, 2);
  EXPECT_NEAR(w(0), 0.7134, 5e-5);
  EXPECT_NEAR(w(1), 5.3377, 5e-5);
}

// Theodorsen's flutter speed of the 64A006 section is 2.5 at mu 26.4885 (the preset's mu, 35.05, is
// calibrated to the lower Euler flutter speed at M 0.85).
TEST(FlutterKind, Section64A006TheodorsenFlutterSpeedOfTwoAndAHalfAtMu26) {
  sim::Case c = preset("open_loop_64a006");
  c.kind = sim::CaseKind::flutter;
  c.structure.mu = 26.4885;
  const sim::RunResult r = runs::run_case(sim::ValidatedCase::validate(c));
  EXPECT_NEAR(number(r, "flutter_ubar"), 2.5, 1e-3);
  EXPECT_NEAR(number(r, "flutter_margin"), 0.2, 1e-3);
  EXPECT_GT(number(r, "flutter_frequency_ratio"), 0.3);
  EXPECT_NEAR(number(r, "flutter_reduced_frequency"),
              number(r, "flutter_frequency_ratio") / number(r, "flutter_ubar"), 1e-9);
  ASSERT_NE(r.table("v_g"), nullptr);
  ASSERT_NE(r.table("k_method"), nullptr);
  EXPECT_EQ(r.table("v_g")->columns.size(), r.table("v_g")->rows.front().size());
}

TEST(FlutterSweepKind, PointsAreIndependentCasesAndTheodorsenIsMachIndependent) {
  sim::Case c = preset("open_loop_0012");
  c.kind = sim::CaseKind::flutter_sweep;
  c.sweep.mach = {0.3, 0.7, 0.85};
  const std::vector<sim::Case> points = runs::expand_sweep(c);
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[1].kind, sim::CaseKind::flutter);
  EXPECT_DOUBLE_EQ(points[1].flow.mach, 0.7);
  const sim::RunResult r = runs::run_case(sim::ValidatedCase::validate(c));
  const sim::ResultTable* t = r.table("flutter_sweep");
  ASSERT_NE(t, nullptr);
  ASSERT_EQ(t->rows.size(), 3u);
  for (const auto& row : t->rows) EXPECT_DOUBLE_EQ(row[1], t->rows[0][1]);
  // and the static divergence speed with the flap held: mu r_alpha^2 / (1 + 2 a_h), also Mach-free
  ASSERT_EQ(t->columns.back(), "divergence_ubar_flap_held");
  const double ud =
      std::sqrt(c.structure.mu * c.structure.r_alpha * c.structure.r_alpha / (1.0 + 2.0 * c.structure.a_h));
  for (const auto& row : t->rows) EXPECT_NEAR(row.back(), ud, 1e-12);
  // gather of separately run points gives the same table
  std::vector<sim::RunResult> separate;
  for (const sim::Case& p : points) separate.push_back(runs::run_case(sim::ValidatedCase::validate(p)));
  EXPECT_EQ(runs::gather_points(c, separate).table("flutter_sweep")->rows, t->rows);
}

TEST(EulerCombinations, ResponseRunsWithTheEulerCouplingAndGivesTheDampingSummary) {
  sim::Case c = preset("open_loop_64a006");
  c.kind = sim::CaseKind::response;
  c.flow.aero_model = sim::AeroModel::euler;
  c.mesh.preset = "coarse";
  c.numerics.steps_per_tbar = 20;
  c.numerics.subiterations = 10;
  c.timeline.tbar_end = 1.0;
  const sim::RunResult r = runs::run_case(sim::ValidatedCase::validate(c));
  ASSERT_TRUE(r.history.has_value());
  EXPECT_EQ(r.history->tbar.size(), 21u);
  EXPECT_NEAR(r.history->tbar.back(), 1.0, 1e-9);
  EXPECT_NEAR(r.history->alpha_deg.front(), c.initial.alpha_deg, 1e-12);
  EXPECT_NE(r.find("growth_rate_per_tbar"), nullptr);
}

TEST(BracketFlutterSpeed, ResponsesAtTrialSpeedsFindTheTimeDomainFlutterPoint) {
  sim::Case c = preset("open_loop_64a006");
  c.timeline.tbar_end = 15.0;
  an::BracketOptions o;
  o.ubar_low = 1.5;
  o.ubar_high = 3.0;
  const an::BracketResult b =
      an::bracket_flutter_speed([&](double u) { return runs::response_estimate(c, u); }, o);
  ASSERT_TRUE(b.found);
  const double exact = an::jones_time_domain_flutter_ubar(sim::section_parameters(c));
  EXPECT_NEAR(b.ubar, exact, 1e-4 * exact);
  EXPECT_LE(b.trials.size(), 24u);
  EXPECT_NEAR(b.frequency_ratio, 0.6, 0.05);
}

// The bracket widens both ways: a low end that is already unstable is lowered (and a stable high end
// raised) until the growth rate changes sign; with locked flap the time-domain responses of the
// 2-DOF section give Theodorsen's 2-DOF flutter point.
TEST(BracketFlutterSpeed, LowersAnUnstableLowEndAndRaisesAStableHighEnd) {
  an::BracketOptions o;
  o.ubar_low = 2.0;
  o.ubar_high = 2.5;
  auto linear = [](double root) {
    return [root](double u) { return an::ResponseEstimate{u - root, 0.5, 1.0}; };
  };
  const an::BracketResult below = an::bracket_flutter_speed(linear(1.1), o);
  ASSERT_TRUE(below.found);
  EXPECT_NEAR(below.ubar, 1.1, 1e-9);
  EXPECT_LT(below.trials[2].ubar, o.ubar_low);  // round 2 lowers
  const an::BracketResult above = an::bracket_flutter_speed(linear(3.4), o);
  ASSERT_TRUE(above.found);
  EXPECT_NEAR(above.ubar, 3.4, 1e-9);
  EXPECT_GT(above.trials[2].ubar, o.ubar_high);                   // round 2 raises
  EXPECT_FALSE(an::bracket_flutter_speed(linear(0.1), o).found);  // below a fifth of ubar_low
}

// The class of growth-rate curves a flutter search meets: increasing through the flutter speed,
// straight, convex, concave, flat before a steep rise (the hump mode of the 64A006, whose growth
// rate is -0.076 at Ubar 1.8 and 1.94 and crosses at 2.50), generated with random flutter speeds
// and starting brackets below, about and above them. Every search finds the zero to its tolerance
// in rounds of at most two trials, within its budget, and with noisy growth rates to the noise over
// the slope; a search that starts bracketed ends in at most 4 rounds (the 64A006 at M 0.85 takes 3).
TEST(BracketFlutterSpeed, FindsTheZeroOfGeneratedGrowthCurvesInRoundsOfTwo) {
  std::mt19937 random(20261224);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int bracketed_searches = 0, most_rounds_bracketed = 0;
  for (int n = 0; n < 600; ++n) {
    const double root = 0.5 + 4.0 * unit(random);
    const int shape = n % 5;
    const double slope = 0.05 + 0.5 * unit(random), bend = 0.1 + 2.0 * unit(random),
                 rise = 4.0 + 8.0 * unit(random);
    auto g = [&](double u) {
      const double x = u / root - 1.0;
      switch (shape) {
        case 0:
          return slope * x;
        case 1:
          return slope * std::expm1(bend * x) / bend;  // convex
        case 2:
          return slope * (x - 0.4 * bend * x * x * (x > 0 ? 1 : -1));  // concave above
        case 3:
          return slope * std::tanh(3.0 * x);  // levels off both ways
        default:
          return slope * (std::exp(rise * x) - 1.0) / rise - 0.02 * slope;  // flat, then steep
      }
    };
    // The zero of shape 4 is off root by the constant: find it by bisection.
    double zero = root;
    if (shape == 4) {
      double a = 0.5 * root, b = 2.0 * root;
      for (int i = 0; i < 200; ++i) (g(0.5 * (a + b)) > 0 ? b : a) = 0.5 * (a + b);
      zero = 0.5 * (a + b);
    }
    // Every fourth search fits its growth rates with noise (as a short record's fit has: a few
    // 1e-3 per tbar) of at most `noise`; its zero is then good to the noise over the slope.
    const double noise = n % 4 == 3 ? 1e-3 * slope : 0.0;
    const double slope_at_zero = (g(zero * (1 + 1e-6)) - g(zero * (1 - 1e-6))) / (2e-6 * zero);
    an::BracketOptions o;
    o.ubar_high = zero * (0.5 + 1.5 * unit(random));
    o.ubar_low = 0.6 * o.ubar_high;
    o.relative_tolerance = n % 2 == 0 ? 2e-3 : 1e-4;
    o.max_evaluations = 12;
    std::vector<std::size_t> round_sizes;
    const an::BracketResult b = an::search_flutter_speed(
        [&](const std::vector<double>& ubars) {
          round_sizes.push_back(ubars.size());
          std::vector<an::ResponseEstimate> e;
          for (double u : ubars) e.push_back({g(u) + noise * std::sin(1e4 * u), 0.5 + 0.1 * u, 1.0});
          return e;
        },
        o);
    SCOPED_TRACE("shape " + std::to_string(shape) + ", zero " + std::to_string(zero) + ", ubar_high " +
                 std::to_string(o.ubar_high));
    ASSERT_TRUE(b.found);
    const double allowed = o.relative_tolerance * zero + 3.0 * noise / slope_at_zero;
    EXPECT_NEAR(b.ubar, zero, allowed);
    EXPECT_NEAR(b.frequency_ratio, 0.5 + 0.1 * b.ubar, 1e-12);
    EXPECT_LE(b.trials.size(), 12u);
    EXPECT_EQ(b.rounds, static_cast<int>(round_sizes.size()));
    for (std::size_t k : round_sizes) EXPECT_LE(k, 2u);
    for (const an::BracketTrial& t : b.trials) EXPECT_GE(t.round, 1);
    if (o.ubar_low < zero && zero < o.ubar_high && o.relative_tolerance > 1e-3 && noise == 0.0) {
      ++bracketed_searches;
      most_rounds_bracketed = std::max(most_rounds_bracketed, b.rounds);
    }
  }
  EXPECT_GT(bracketed_searches, 30);
  EXPECT_LE(most_rounds_bracketed, 4);
}

TEST(FlutterKind, LockedFlapGivesTheTwoDofFlutterPointInBothDomains) {
  sim::Case c = preset("open_loop_64a006");
  c.structure.flap = sim::FlapCondition::locked;
  c.kind = sim::CaseKind::flutter;
  const double two_dof = number(runs::run_case(sim::ValidatedCase::validate(c)), "flutter_ubar");
  la::FlutterOptions o2;
  o2.n_dof = 2;
  EXPECT_NEAR(two_dof, la::solve_flutter_k_method(sim::section_parameters(c), o2).flutter.ubar, 1e-9);
  c.structure.flap = sim::FlapCondition::free;
  EXPECT_GT(std::abs(number(runs::run_case(sim::ValidatedCase::validate(c)), "flutter_ubar") / two_dof - 1.0),
            1e-3);  // the flap matters
  // Time domain (Jones' C(k)) with the flap held by the driven-flap model: the same point to the
  // Jones-vs-exact C(k) difference (~1 %).
  c.structure.flap = sim::FlapCondition::locked;
  c.kind = sim::CaseKind::response;
  c.timeline.tbar_end = 15.0;
  an::BracketOptions ob;
  ob.ubar_low = 0.8 * two_dof;
  ob.ubar_high = 1.2 * two_dof;
  const an::BracketResult b =
      an::bracket_flutter_speed([&](double u) { return runs::response_estimate(c, u); }, ob);
  ASSERT_TRUE(b.found);
  EXPECT_NEAR(b.ubar / two_dof, 1.0, 0.02);
}

// timeline.stop_alpha_deg: a response above flutter stops once |alpha| has passed the limit, says so,
// and its growth rate is still fitted (positive) from the history so far.
TEST(ResponseKind, StopsOnceThePitchAmplitudeExceedsTheLimit) {
  sim::Case c = preset("open_loop_64a006");
  c.speed.ubar = 4.0;  // well above Theodorsen's 2.83
  c.timeline.tbar_end = 40.0;
  c.timeline.stop_alpha_deg = 5.0;
  const sim::RunResult r = runs::run_case(sim::ValidatedCase::validate(c));
  EXPECT_TRUE(std::get<bool>(*r.find("stopped_by_amplitude")));
  EXPECT_LT(r.history->tbar.back(), 40.0);
  EXPECT_GT(std::abs(r.history->alpha_deg.back()), 5.0);
  EXPECT_GT(number(r, "growth_rate_per_tbar"), 0.0);
  c.timeline.stop_alpha_deg = 0.0;
  c.timeline.tbar_end = 2.0;
  EXPECT_FALSE(std::get<bool>(*runs::run_case(sim::ValidatedCase::validate(c)).find("stopped_by_amplitude")));
  // Stopped within a few steps (too few rows for a fit): the growth from the amplitude ratio.
  c.speed.ubar = 12.0;
  c.timeline.tbar_end = 40.0;
  c.timeline.stop_alpha_deg = 1.05 * c.initial.alpha_deg;
  const sim::RunResult quick = runs::run_case(sim::ValidatedCase::validate(c));
  ASSERT_LT(quick.history->size(), 16u);
  EXPECT_GT(number(quick, "growth_rate_per_tbar"), 0.0);
}

// A closed loop that loses the flutter (fig3 with Theodorsen aerodynamics and learning seed 18: the
// rate-limited square wave) stops once |alpha| passes timeline.stop_alpha_deg, says so and is not
// suppressed; the same case run on to a larger angle is also not suppressed (the stop changes the
// cost, not the answer). Without a stop angle it stops at 15 deg like an Euler loop (run to the end,
// it used to reach 16,119 deg by tbar 30).
TEST(ClosedLoopKind, StopsOnceTheLostFlutterExceedsTheLimit) {
  sim::Case c = preset("fig3");
  c.flow.aero_model = sim::AeroModel::theodorsen;
  c.controller.seed = 18;
  const sim::RunResult by_default = runs::run_case(sim::ValidatedCase::validate(c));
  EXPECT_FALSE(std::get<bool>(*by_default.find("suppressed")));
  EXPECT_TRUE(std::get<bool>(*by_default.find("stopped_by_amplitude")));
  EXPECT_GT(number(by_default, "peak_alpha_deg"), 15.0);
  EXPECT_LT(number(by_default, "peak_alpha_deg"), 17.0);
  c.timeline.stop_alpha_deg = 90.0;  // the largest stop angle
  const sim::RunResult full = runs::run_case(sim::ValidatedCase::validate(c));
  ASSERT_FALSE(std::get<bool>(*full.find("suppressed")));
  ASSERT_GT(number(full, "peak_alpha_deg"), 90.0);
  EXPECT_TRUE(std::get<bool>(*full.find("command_exceeded_limit")));
  c.timeline.stop_alpha_deg = 10.0;
  const sim::RunResult stopped = runs::run_case(sim::ValidatedCase::validate(c));
  EXPECT_TRUE(std::get<bool>(*stopped.find("stopped_by_amplitude")));
  EXPECT_FALSE(std::get<bool>(*stopped.find("suppressed")));
  EXPECT_LT(stopped.history->tbar.back(), c.timeline.tbar_end);
  EXPECT_GT(number(stopped, "peak_alpha_deg"), 10.0);
  EXPECT_LT(number(stopped, "peak_alpha_deg"), 12.0);
}
