// The similarity groups from a dimensional wing, and the similarity check of a model against it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scaling/atmosphere.hpp"
#include "scaling/scaling_error.hpp"
#include "scaling/similarity_check.hpp"
#include "scaling/similarity_groups.hpp"
#include "scaling/units.hpp"

namespace flutterlab::scaling {
namespace {

// A typical section with the paper's 64A006 parameters (mu = 60, a placeholder), built
// dimensionally: b = 5 ft at sea level, V = M a, omega_alpha = V / (b Ubar).
struct Section {
  double mu = 60.0, x_alpha = 0.2, r_alpha = 0.5385, wh = 0.3434, x_beta = 0.008, r_beta = 0.06, wb = 1.5;
  double a_h = -0.2, c_beta = 0.5, ubar = 3.0, mach = 0.85;
};

WingDescription dimensional_wing(const Section& s, double semichord_m, double altitude_m, double mach) {
  const AtmosphereState air = compute_isa(altitude_m);
  WingDescription w;
  w.semichord_m = semichord_m;
  w.altitude_m = altitude_m;
  w.mach = mach;
  const double b = semichord_m, rho = air.density_kg_m3, V = mach * air.speed_of_sound_m_s;
  const double m = s.mu * pi * rho * b * b;
  const double wa = V / (b * s.ubar);
  w.mass_per_span_kg_m = m;
  w.static_moment_per_span_kg = s.x_alpha * m * b;
  w.flap_static_moment_per_span_kg = s.x_beta * m * b;
  w.pitch_inertia_per_span_kg_m = s.r_alpha * s.r_alpha * m * b * b;
  w.flap_inertia_per_span_kg_m = s.r_beta * s.r_beta * m * b * b;
  w.plunge_stiffness_per_span_n_m2 = m * std::pow(s.wh * wa, 2);
  w.pitch_stiffness_per_span_n = *w.pitch_inertia_per_span_kg_m * wa * wa;
  w.flap_stiffness_per_span_n = *w.flap_inertia_per_span_kg_m * std::pow(s.wb * wa, 2);
  w.a_h = s.a_h;
  w.c_beta = s.c_beta;
  return w;
}

double value(const std::vector<SimilarityGroup>& gs, const std::string& name) {
  for (const SimilarityGroup& g : gs)
    if (g.name == name) {
      EXPECT_TRUE(g.value) << name << " missing: " << g.missing;
      return g.value.value_or(NAN);
    }
  ADD_FAILURE() << "no group " << name;
  return NAN;
}

TEST(SimilarityGroups, ThePaperEighteenPlusUbarAndReynoldsInOrder) {
  const auto names = similarity_group_names();
  ASSERT_EQ(names.size(), 20u);
  EXPECT_EQ(names[0], "plunge_amplitude");
  EXPECT_EQ(names[2], "mass_ratio");
  EXPECT_EQ(names[15], "flap_phase_deg");
  EXPECT_EQ(names[16], "mach");
  EXPECT_EQ(names[17], "gamma");
  EXPECT_EQ(names[18], "ubar");
  EXPECT_EQ(names[19], "reynolds");
}

TEST(SimilarityGroups, DimensionalWingGivesBackItsNondimensionalParameters) {
  const Section s;
  const auto g = compute_similarity_groups(dimensional_wing(s, 5.0 * foot_m, 0.0, s.mach));
  EXPECT_NEAR(value(g, "mass_ratio"), s.mu, 1e-9);
  EXPECT_NEAR(value(g, "x_alpha"), s.x_alpha, 1e-12);
  EXPECT_NEAR(value(g, "x_beta"), s.x_beta, 1e-12);
  EXPECT_NEAR(value(g, "r_alpha_squared"), s.r_alpha * s.r_alpha, 1e-12);
  EXPECT_NEAR(value(g, "r_beta_squared"), s.r_beta * s.r_beta, 1e-12);
  EXPECT_NEAR(value(g, "omega_h_over_omega_alpha"), s.wh, 1e-12);
  EXPECT_NEAR(value(g, "omega_beta_over_omega_alpha"), s.wb, 1e-12);
  EXPECT_NEAR(value(g, "ubar"), s.ubar, 1e-12);
  EXPECT_NEAR(value(g, "mach"), s.mach, 1e-12);
  EXPECT_DOUBLE_EQ(value(g, "gamma"), 1.4);
  EXPECT_DOUBLE_EQ(value(g, "a_h"), s.a_h);
  // Re = rho V c / mu at sea level, c = 10 ft, V = 0.85 x 340.294 m/s.
  const AtmosphereState sl = compute_isa(0.0);
  EXPECT_NEAR(value(g, "reynolds"),
              sl.density_kg_m3 * 0.85 * sl.speed_of_sound_m_s * 3.048 / sl.viscosity_pa_s, 1.0);
  EXPECT_NEAR(value(g, "reynolds"), 60.3e6, 0.1e6);
}

TEST(SimilarityGroups, ReducedFrequencyAndFrequencyRatioAreConsistent) {
  WingDescription w;
  w.semichord_m = 1.0;
  w.speed_m_s = 100.0;
  w.pitch_frequency_rad_s = 25.0;
  w.oscillation_frequency_rad_s = 20.0;
  const auto g = compute_similarity_groups(w);
  EXPECT_NEAR(value(g, "reduced_frequency"), 0.2, 1e-15);
  EXPECT_NEAR(value(g, "omega_alpha_over_omega"), 1.25, 1e-15);
  EXPECT_NEAR(value(g, "ubar"), 4.0, 1e-15);  // k Ubar = omega / omega_alpha
  EXPECT_NEAR(value(g, "reduced_frequency") * value(g, "ubar") * value(g, "omega_alpha_over_omega"), 1.0,
              1e-15);
}

TEST(SimilarityGroups, MissingInputsAreReportedNotInvented) {
  WingDescription w;
  w.semichord_m = 1.0;
  w.mass_ratio = 40.0;
  const auto g = compute_similarity_groups(w);
  for (const SimilarityGroup& x : g) {
    if (x.name == "mass_ratio" || x.name == "gamma") {
      EXPECT_TRUE(x.value);
    } else {
      EXPECT_FALSE(x.value) << x.name;
      EXPECT_FALSE(x.missing.empty()) << x.name;
    }
  }
}

TEST(SimilarityGroups, BothFormsOfOneGroupAreAnErrorNamingTheField) {
  WingDescription w;
  w.semichord_m = 1.0;
  w.density_kg_m3 = 1.2;
  w.mass_per_span_kg_m = 10.0;
  w.mass_ratio = 3.0;
  try {
    compute_similarity_groups(w);
    FAIL();
  } catch (const ScalingInputError& e) {
    EXPECT_EQ(e.field(), "mass_per_span");
  }
}

TEST(SimilarityCheck, ScaledModelInTheSameAirKeepsMachAndLosesReynolds) {
  // Model at 1/6 scale, same Mach and altitude: every structural group matched by construction.
  const Section s;
  const WingDescription full = dimensional_wing(s, 5.0 * foot_m, 0.0, s.mach);
  const WingDescription model = dimensional_wing(s, 5.0 * foot_m / 6.0, 0.0, s.mach);
  const SimilarityReport r = check_similarity(model, full);
  ASSERT_EQ(r.mismatched.size(), 1u);
  EXPECT_EQ(r.mismatched[0], "reynolds");
  EXPECT_FALSE(r.similar);
  EXPECT_EQ(r.mach_reynolds.kept, "mach");
  EXPECT_NEAR(*r.mach_reynolds.reynolds_ratio, 1.0 / 6.0, 1e-12);
  EXPECT_NEAR(*r.mach_reynolds.model_density_factor_for_reynolds, 6.0, 1e-12);
  for (const GroupComparison& c : r.groups) {
    if (c.model.name == "reynolds") {
      EXPECT_FALSE(c.consequence.empty());
    }
  }
}

TEST(SimilarityCheck, ListsAMassRatioMismatchWithItsSizeAndConsequence) {
  Section s;
  const WingDescription full = dimensional_wing(s, 1.0, 0.0, 0.5);
  s.mu = 66.0;  // 10 % heavier model
  const WingDescription model = dimensional_wing(s, 1.0, 0.0, 0.5);
  const SimilarityReport r = check_similarity(model, full);
  // mu changes, and with the same frequencies and geometry nothing else.
  ASSERT_EQ(r.mismatched.size(), 1u);
  EXPECT_EQ(r.mismatched[0], "mass_ratio");
  for (const GroupComparison& c : r.groups)
    if (c.model.name == "mass_ratio") {
      EXPECT_NEAR(*c.relative_difference, 0.1, 1e-12);
      EXPECT_NEAR(*c.difference, 6.0, 1e-9);
      EXPECT_NE(c.consequence.find("flutter"), std::string::npos);
    }
  EXPECT_EQ(r.mach_reynolds.kept, "both");  // same wing, same air: only at full scale
}

TEST(SimilarityCheck, ReynoldsKeptMeansMachLost) {
  const Section s;
  const WingDescription full = dimensional_wing(s, 1.0, 0.0, 0.8);
  WingDescription model = dimensional_wing(s, 1.0 / 4.0, 0.0, 0.8);
  // Four times the speed on a quarter chord: Reynolds matched, Mach 3.2.
  model.mach = 3.2;
  const SimilarityReport r = check_similarity(model, full);
  EXPECT_TRUE(r.mach_reynolds.reynolds_matched);
  EXPECT_FALSE(r.mach_reynolds.mach_matched);
  EXPECT_EQ(r.mach_reynolds.kept, "reynolds");
}

TEST(SimilarityCheck, LocationGroupsAreComparedInSemichords) {
  WingDescription a, b;
  a.a_h = 0.0;
  b.a_h = 0.005;
  EXPECT_TRUE(check_similarity(a, b).similar);  // 0.005 semichord < 0.01
  b.a_h = 0.05;
  EXPECT_FALSE(check_similarity(a, b).similar);
}

TEST(SimilarityCheck, ErrorsNameTheSide) {
  WingDescription bad;
  bad.density_kg_m3 = 1.0;
  bad.altitude_m = 0.0;
  try {
    check_similarity(WingDescription{}, bad);
    FAIL();
  } catch (const ScalingInputError& e) {
    EXPECT_EQ(e.field(), "full_scale.density");
  }
}

}  // namespace
}  // namespace flutterlab::scaling
