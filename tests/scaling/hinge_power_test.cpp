// Eqs. (32)-(34) against the paper's own numbers (docs/scaling.md, "Checked against the paper") and against
// the scale ratios of Eq. (31).
#include "scaling/hinge_power.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "scaling/scale_ratios.hpp"
#include "scaling/scaling_error.hpp"
#include "scaling/units.hpp"
#include "tests/scaling/paper_condition.hpp"

namespace flutterlab::scaling {
namespace {

TEST(HingePower, PaperPowerIs1874HorsepowerPerFootPerUnitPowerCoefficient) {
  const FlightCondition c = paper_condition();
  EXPECT_NEAR(c.speed_m_s / foot_m, 935.0, 1e-9);
  EXPECT_NEAR(c.pitch_frequency_rad_s, 62.333, 1e-3);
  const DimensionalScales s = compute_dimensional_scales(c);
  EXPECT_NEAR(s.hinge_moment_per_span_n / pound_force_n, 103897.0, 1.0);       // lbf ft / ft
  EXPECT_NEAR(s.power_per_span_w_m / (horsepower_w / foot_m), 1874.05, 0.01);  // hp / ft
  EXPECT_NEAR(s.time_per_tbar_s, 0.1008, 1e-4);
  EXPECT_NEAR(0.2 * s.time_per_tbar_s, 0.02016, 1e-5);  // T_e1 = 0.4 pi / omega_alpha
}

TEST(HingePower, DimensionalConversionScalesLikeEquation31) {
  const FlightCondition full = paper_condition();
  const double L = 1.0 / 6.0, V = 0.7, rho = 0.9;
  const FlightCondition model = scale_to_model(full, L, V, rho);
  EXPECT_NEAR(model.ubar, full.ubar, 1e-12);
  const ScaleRatios r = make_scale_ratios_from_flow(L, V, rho);
  const DimensionalScales m = compute_dimensional_scales(model), w = compute_dimensional_scales(full);
  EXPECT_NEAR(m.hinge_moment_per_span_n / w.hinge_moment_per_span_n / r.ratio({1, 1, -2}), 1.0, 1e-12);
  EXPECT_NEAR(m.power_per_span_w_m / w.power_per_span_w_m / r.ratio({1, 1, -3}), 1.0, 1e-12);
  EXPECT_NEAR(m.time_per_tbar_s / w.time_per_tbar_s / r.n_T, 1.0, 1e-12);
}

TEST(HingePower, NondimensionalHingeMomentEqualsDimensionalOverMassOmegaSquaredBSquared) {
  const FlightCondition c = paper_condition();
  const double mu = 60.0;
  const double b = c.semichord_m, m = mu * pi * c.density_kg_m3 * b * b;
  const DimensionalScales d = compute_dimensional_scales(c);
  const NondimensionalScales n = compute_nondimensional_scales(c.ubar, mu);
  const double w = c.pitch_frequency_rad_s;
  EXPECT_NEAR(d.hinge_moment_per_span_n / (m * w * w * b * b) / n.hinge_moment_bar_per_ch, 1.0,
              1e-12);  // Eq. 32
  EXPECT_NEAR(d.power_per_span_w_m / (m * w * w * w * b * b) / n.power_bar_per_power_coefficient, 1.0,
              1e-12);  // Eq. 33
}

TEST(HingePower, AverageOfAConstantIsTheConstant) {
  const std::vector<double> t = {0.0, 0.5, 1.3, 2.0}, p = {0.7, 0.7, 0.7, 0.7};
  EXPECT_NEAR(average_power_coefficient(t, p, 0.2, 1.9), 0.7, 1e-14);
}

TEST(HingePower, AverageOfASineOverAPeriodIsZeroAndItsPositivePartOneOverPi) {
  std::vector<double> t, p;
  for (int i = 0; i <= 2000; ++i) {
    t.push_back(i / 1000.0);
    p.push_back(std::sin(2.0 * pi * t.back()));
  }
  EXPECT_NEAR(average_power_coefficient(t, p, 0.0, 1.0), 0.0, 1e-12);
  EXPECT_NEAR(average_power_coefficient(t, p, 0.0, 1.0, true), 1.0 / pi, 1e-5);
  // Ends between samples are interpolated: the mean of sin(2 pi t) over [a, b].
  const double a = 0.0005, b = 0.5005;
  const double exact = (std::cos(2.0 * pi * a) - std::cos(2.0 * pi * b)) / (2.0 * pi * (b - a));
  EXPECT_NEAR(average_power_coefficient(t, p, a, b), exact, 5e-6);  // trapezoid error ~ dt^2 (2 pi)^2 / 12
}

TEST(HingePower, AverageRejectsBadHistoriesNamingTheColumn) {
  auto field_of = [](std::vector<double> t, std::vector<double> p, double a, double b) {
    try {
      average_power_coefficient(t, p, a, b);
    } catch (const ScalingInputError& e) {
      return e.field();
    }
    return std::string("(nothing thrown)");
  };
  EXPECT_EQ(field_of({0, 1, 2}, {0, 1}, 0, 2), "power_coefficient");
  EXPECT_EQ(field_of({0, 2, 1}, {0, 1, 2}, 0, 1), "tbar");
  EXPECT_EQ(field_of({0, 1, 2}, {0, 1, 2}, 1.5, 1.0), "tbar_2");
  EXPECT_EQ(field_of({0, 1, 2}, {0, 1, 2}, -1.0, 1.0), "tbar_1");
}

TEST(HingePower, RejectsNonPositiveConditions) {
  FlightCondition c = paper_condition();
  c.density_kg_m3 = 0.0;
  EXPECT_THROW(compute_dimensional_scales(c), ScalingInputError);
}

}  // namespace
}  // namespace flutterlab::scaling
