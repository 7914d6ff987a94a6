// Actuator sizing and the paper's tracking observation (Figs. 3-5; docs/design.md 2).
#include "scaling/actuator_sizing.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "scaling/hinge_power.hpp"
#include "scaling/scale_ratios.hpp"
#include "scaling/scaling_error.hpp"
#include "scaling/units.hpp"
#include "tests/scaling/paper_condition.hpp"

namespace flutterlab::scaling {
namespace {

/// The paper's actuator: 1 deg per (c sqrt(gamma) / a_inf), in deg per tbar.
double paper_rate_deg_per_tbar() {
  const double rate_deg_s = 1100.0 / (10.0 * std::sqrt(1.4));
  return rate_deg_s * compute_dimensional_scales(paper_condition()).time_per_tbar_s;
}

TEST(ActuatorSizing, PaperRateGives1point87DegreesPerSample) {
  EXPECT_NEAR(1100.0 / (10.0 * std::sqrt(1.4)), 92.97, 0.005);  // deg/s
  EXPECT_NEAR(paper_rate_deg_per_tbar(), 9.37, 0.005);
  const TrackingCheck fig3 = check_tracking({4.0, 0.2, paper_rate_deg_per_tbar()});
  EXPECT_NEAR(*fig3.travel_available_per_sample_deg, 1.874, 5e-4);
  EXPECT_NEAR(4.0 - *fig3.travel_available_per_sample_deg, 2.126, 5e-4);  // the paper's 2.13 deg
  EXPECT_FALSE(*fig3.tracks_within_one_sample);
  EXPECT_NEAR(*fig3.fraction_of_travel, 0.4686, 1e-4);
  const TrackingCheck fig5 = check_tracking({4.0, 0.4, paper_rate_deg_per_tbar()});
  EXPECT_NEAR(*fig5.travel_available_per_sample_deg, 3.748, 5e-4);
  EXPECT_NEAR(fig3.required_rate_deg_per_tbar, 20.0, 1e-12);  // 4 deg in 0.2 tbar
}

TEST(ActuatorSizing, ATrackingRateExactlyAtTheTravelPerSamplePasses) {
  const TrackingCheck c = check_tracking({2.0, 0.2, 10.0});
  EXPECT_TRUE(*c.tracks_within_one_sample);
  EXPECT_NEAR(*c.fraction_of_travel, 1.0, 1e-12);
  EXPECT_FALSE(*check_tracking({2.0, 0.2, 9.99}).tracks_within_one_sample);
}

TEST(ActuatorSizing, RequirementsScaleBetweenModelAndFullScaleByTheirDimensions) {
  ActuatorDemand d;
  d.peak_ch = 0.01;
  d.peak_flap_rate_deg_per_tbar = 9.0;
  d.peak_power_coefficient = 0.001;
  d.average_power_coefficient = 0.0004;
  const FlightCondition full = paper_condition();
  const double L = 0.25, V = 0.6, rho = 1.1;
  const FlightCondition model = scale_to_model(full, L, V, rho);
  const ScaleRatios r = make_scale_ratios_from_flow(L, V, rho);
  const TrackingCheck t = check_tracking({2.0, 0.2, 9.37});
  const ActuatorRequirement m = compute_actuator_requirement(d, model, t);
  const ActuatorRequirement w = compute_actuator_requirement(d, full, t);
  EXPECT_NEAR(*m.hinge_moment_per_span_n / *w.hinge_moment_per_span_n, r.ratio({1, 1, -2}), 1e-12);
  EXPECT_NEAR(*m.flap_rate_rad_s / *w.flap_rate_rad_s, 1.0 / r.n_T, 1e-12);
  EXPECT_NEAR(*m.power_per_span_w_m / *w.power_per_span_w_m, r.ratio({1, 1, -3}), 1e-12);
  EXPECT_NEAR(*m.sample_period_s / *w.sample_period_s, r.n_T, 1e-12);
  EXPECT_NEAR(*m.required_tracking_rate_rad_s / *w.required_tracking_rate_rad_s, 1.0 / r.n_T, 1e-12);
  // Full scale, by hand: 0.01 x 103,897 lbf ft/ft.
  EXPECT_NEAR(*w.hinge_moment_per_span_n / pound_force_n, 1038.97, 0.01);
  EXPECT_NEAR(*w.power_per_span_w_m / (horsepower_w / foot_m), 1.87405, 1e-4);
}

TEST(ActuatorSizing, DemandFromAHistoryTakesAbsolutePeaksAndTheSteepestFlapMove) {
  const std::vector<double> t = {0.0, 0.1, 0.2, 0.3}, ch = {0.0, -0.02, 0.01, 0.0},
                            beta = {0.0, 1.0, -0.5, -0.5}, p = {0.0, -0.001, 0.003, 0.0};
  const ActuatorDemand d = compute_demand_from_history(t, ch, beta, p);
  EXPECT_DOUBLE_EQ(*d.peak_ch, 0.02);
  EXPECT_NEAR(*d.peak_flap_rate_deg_per_tbar, 15.0, 1e-12);  // 1.5 deg in 0.1 tbar
  EXPECT_DOUBLE_EQ(*d.peak_power_coefficient, 0.003);
  EXPECT_NEAR(*d.average_power_coefficient, (0.5 * -0.001 + 0.5 * (-0.001 + 0.003) + 0.5 * 0.003) * 0.1 / 0.3,
              1e-15);
}

TEST(ActuatorSizing, SafetyFactorMultipliesTheDemandAndBoundsMissingPower) {
  ActuatorDemand d;
  d.peak_ch = 0.01;
  d.peak_flap_rate_deg_per_tbar = 10.0;
  const ActuatorDemand s = apply_safety_factor(d, 1.5);
  EXPECT_DOUBLE_EQ(*s.peak_ch, 0.015);
  EXPECT_DOUBLE_EQ(*s.peak_flap_rate_deg_per_tbar, 15.0);
  EXPECT_TRUE(s.peak_power_is_bound);
  EXPECT_NEAR(*s.peak_power_coefficient, 0.015 * 15.0 * degree_rad, 1e-15);
  EXPECT_THROW(apply_safety_factor(d, 0.9), ScalingInputError);
}

}  // namespace
}  // namespace flutterlab::scaling
