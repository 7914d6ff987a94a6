// The time step a response needs (engine/analysis/time_resolution.hpp): BDF2's and BDF3's frequency
// errors against the phase of the scheme itself stepped over many cycles, and the refined step count
// checked against the true frequency of generated responses, not against the measured one it is
// computed from.
#include "engine/analysis/time_resolution.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>

#include "engine/core/bdf.hpp"

namespace an = flutterlab::analysis;

namespace {
constexpr double pi = 3.14159265358979323846;

// BDF `order` stepped on y' = i omega y from the exact first levels, e.g. BDF2
// (3/2 y+ - 2 y + 1/2 y-) / dt = i omega y+, for `cycles` cycles: the frequency of the result over
// omega, from the unwrapped phase over the last three quarters of the run (the start's parasitic
// roots are a constant phase offset).
double stepped_bdf_frequency_over_true(int order, double steps_per_cycle, int cycles) {
  const flutterlab::BdfWeights w = flutterlab::BdfWeights::of_order(order);
  const double theta = 2.0 * pi / steps_per_cycle;
  std::complex<double> prev2 = std::polar(1.0, -theta), prev(1.0), now = std::polar(1.0, theta);
  double phase = theta, phase_quarter = 0.0;
  const long n = static_cast<long>(std::lround(cycles * steps_per_cycle)), quarter = n / 4;
  for (long k = 1; k < n; ++k) {
    const std::complex<double> next =
        -(w.c_n * now + w.c_prev * prev + w.c_prev2 * prev2) / std::complex<double>(w.c_new, -theta);
    phase += std::arg(next / now);
    prev2 = prev, prev = now, now = next;
    if (k + 1 == quarter) phase_quarter = phase;
  }
  return (phase - phase_quarter) / ((n - quarter) * theta);
}
}  // namespace

TEST(TimeResolution, TheFrequencyErrorIsTheSteppedScheme) {
  for (int order : {2, 3})
    for (double steps = 6.0; steps <= 400.0; steps *= 1.3) {
      const double stepped = 1.0 - stepped_bdf_frequency_over_true(order, steps, 400);
      EXPECT_GT(stepped, 0.0) << "BDF" << order << " puts the frequency low, at " << steps
                              << " steps per cycle";
      EXPECT_NEAR(an::bdf_frequency_error(order, steps), stepped, 1e-6 * stepped + 1e-11)
          << order << " " << steps;
    }
  EXPECT_NEAR(an::bdf_frequency_error(2, 36.0), 0.0098, 1e-4);  // the default minimum: 1 %
  const double theta = 2.0 * pi / 200.0;
  EXPECT_NEAR(an::bdf_frequency_error(2, 200.0), theta * theta / 3.0, 0.01 * theta * theta / 3.0);
  // BDF3's error is of fourth order: 16 times smaller per halving of the step, far below BDF2's.
  const double e40 = an::bdf_frequency_error(3, 40.0), e80 = an::bdf_frequency_error(3, 80.0);
  EXPECT_NEAR(e40 / e80, 16.0, 1.0);
  EXPECT_LT(e40, an::bdf_frequency_error(2, 40.0) / 30.0);
}

TEST(TimeResolution, ARefinedStepResolvesTheTrueFrequencyOfEveryUnresolvedResponse) {
  // Responses at true frequency ratios 0.3-12 run at 8-120 steps per tbar: the frequency such a run
  // measures is BDF2's; the count returned from it must give the true frequency at least the
  // minimum per cycle, in one refinement, and not spend more than the 5 % margin and the rounding;
  // with either BDF.
  for (int order : {2, 3})
    for (int min_steps : {20, 36, 60})
      for (double f = 0.3; f <= 12.0; f *= 1.17)
        for (int steps : {8, 12, 20, 40, 80, 120}) {
          const double per_cycle = steps / f;
          if (per_cycle < 4.0) continue;  // at fewer, a run does not show its frequency
          const double measured = f * (1.0 - an::bdf_frequency_error(order, per_cycle));
          const auto next = an::steps_per_tbar_to_resolve(measured, steps, min_steps, order);
          if (measured * min_steps <= steps) {
            EXPECT_FALSE(next) << "resolved as measured: left alone (f " << f << ", " << steps << ")";
            continue;
          }
          ASSERT_TRUE(next) << "f " << f << ", " << steps << " steps per tbar, min " << min_steps;
          EXPECT_GT(*next, steps);
          EXPECT_GE(*next / f, 1.05 * min_steps - 1e-9)
              << "f " << f << ", " << steps << ", min " << min_steps;
          EXPECT_LE(*next / f, 1.05 * min_steps + 1.0 / f + 1e-9) << "f " << f << ", " << steps;
        }
}

TEST(TimeResolution, NothingToRefineWithoutAFrequencyOrAMinimum) {
  EXPECT_FALSE(an::steps_per_tbar_to_resolve(std::numeric_limits<double>::quiet_NaN(), 40, 36));
  EXPECT_FALSE(an::steps_per_tbar_to_resolve(0.0, 40, 36));
  EXPECT_FALSE(an::steps_per_tbar_to_resolve(-1.0, 40, 36));
  EXPECT_FALSE(an::steps_per_tbar_to_resolve(std::numeric_limits<double>::infinity(), 40, 36));
  EXPECT_FALSE(an::steps_per_tbar_to_resolve(5.0, 40, 0));
  EXPECT_FALSE(an::steps_per_tbar_to_resolve(1.0, 40, 36));  // 40 per cycle
  EXPECT_TRUE(an::steps_per_tbar_to_resolve(1.2, 40, 36));   // 33 per cycle
}
