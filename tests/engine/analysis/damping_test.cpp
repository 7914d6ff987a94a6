// Damping and frequency from histories: the matrix pencil on synthetic signals, the log decrement.
#include "engine/analysis/damping.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "engine/analysis/response_damping.hpp"

namespace an = flutterlab::analysis;

namespace {
std::vector<double> two_modes(double dt, int n, double s1, double w1, double s2, double w2,
                              double noise = 0.0) {
  std::mt19937 rng(7);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<double> y(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double t = i * dt;
    y[static_cast<std::size_t>(i)] = 1.0 * std::exp(s1 * t) * std::cos(w1 * t + 0.3) +
                                     0.4 * std::exp(s2 * t) * std::sin(w2 * t) + noise * gauss(rng);
  }
  return y;
}
}  // namespace

TEST(MatrixPencil, RecoversKnownDampedSinusoids) {
  const double dt = 0.05;
  const auto y = two_modes(dt, 400, -0.05, 1.3, 0.02, 3.1);
  const an::DampingFit fit = an::fit_damped_sinusoids({y}, dt);
  ASSERT_GE(fit.modes.size(), 2u);
  bool found1 = false, found2 = false;
  for (const an::DampedMode& m : fit.modes) {
    if (std::abs(m.frequency - 1.3) < 1e-6) found1 = std::abs(m.growth_rate + 0.05) < 1e-8;
    if (std::abs(m.frequency - 3.1) < 1e-6) found2 = std::abs(m.growth_rate - 0.02) < 1e-8;
  }
  EXPECT_TRUE(found1);
  EXPECT_TRUE(found2);
  // the growing mode dominates the end of the record
  ASSERT_GE(fit.dominant, 0);
  EXPECT_NEAR(fit.modes[static_cast<std::size_t>(fit.dominant)].frequency, 3.1, 1e-6);
  EXPECT_GT(fit.confidence(), 0.999999);
}

TEST(MatrixPencil, ConfidenceFallsWithNoise) {
  const double dt = 0.05;
  const an::DampingFit clean = an::fit_damped_sinusoids({two_modes(dt, 400, -0.05, 1.3, -0.1, 3.1)}, dt);
  const an::DampingFit noisy =
      an::fit_damped_sinusoids({two_modes(dt, 400, -0.05, 1.3, -0.1, 3.1, 0.05)}, dt, 4, 1e-3);
  EXPECT_GT(clean.confidence(), noisy.confidence());
  EXPECT_LT(noisy.confidence(), 0.99);
  ASSERT_GE(noisy.dominant, 0);
  // still close on the dominant mode
  EXPECT_NEAR(noisy.modes[static_cast<std::size_t>(noisy.dominant)].frequency, 1.3, 0.02);
}

TEST(LogDecrement, AgreesWithTheRateOfASingleMode) {
  const double dt = 0.01, s = -0.07, w = 2.0;
  std::vector<double> y;
  for (int i = 0; i < 3000; ++i) y.push_back(std::exp(s * i * dt) * std::cos(w * i * dt));
  const an::LogDecrement ld = an::log_decrement(y, dt);
  ASSERT_TRUE(ld.valid);
  EXPECT_NEAR(ld.growth_rate, s, 2e-4);
  EXPECT_NEAR(ld.frequency, std::sqrt(w * w), 2e-3);
}

// Noise at the level of a solver's inner convergence (1e-6 of the signal) gives the pencil's extra
// singular values poles of their own: over generated records (decay rates, frequencies, noise
// seeds, a second decaying channel) the fit still explains the signal and finds its mode.
TEST(MatrixPencil, SmallNoiseDoesNotSpoilTheFitOfTwoChannels) {
  const double dt = 0.025;
  int cases = 0;
  for (unsigned seed = 1; seed <= 6; ++seed)
    for (double s : {-0.3, -0.05, 0.0, 0.04})
      for (double w : {0.8, 2.7}) {
        std::mt19937 rng(seed);
        std::normal_distribution<double> gauss(0.0, 1.0);
        std::vector<double> a, b;
        for (int i = 0; i < 200; ++i) {
          const double t = i * dt * 2.0 * 3.14159265358979323846;
          a.push_back(std::exp(s * t) * std::cos(w * t + 0.4) + 1e-6 * gauss(rng));
          b.push_back(0.3 * std::exp(s * t) * std::sin(w * t + 1.1) + 0.1 * std::exp(-0.9 * t) +
                      1e-6 * gauss(rng));
        }
        const an::DampingFit fit = an::fit_damped_sinusoids({a, b}, dt * 2.0 * 3.14159265358979323846);
        ASSERT_GE(fit.dominant, 0);
        const an::DampedMode& m = fit.modes[static_cast<std::size_t>(fit.dominant)];
        EXPECT_GT(fit.confidence(), 0.999) << "seed " << seed << ", s " << s << ", w " << w;
        EXPECT_NEAR(m.frequency, w, 1e-4) << "seed " << seed << ", s " << s << ", w " << w;
        EXPECT_NEAR(m.growth_rate, s, 1e-4) << "seed " << seed << ", s " << s << ", w " << w;
        ++cases;
      }
  EXPECT_EQ(cases, 48);
}

// Regression record: a coarse-mesh Euler response of the 64A006 (Ubar 2.3128, 80 steps per tbar, a
// flutter trial) whose fit, before the Vandermonde columns of growing poles were scaled to their
// largest entry, explained 3 % of it and gave growth +1.60 per tbar at 2.03 omega_alpha for a
// response that decays (peaks 1.0878 then 0.9107 deg). Its pencil has a spurious pole growing so fast
// that z^N swamped the least squares. Now the fit explains it and finds the decaying pitch mode;
// the log-decrement of the pitch peaks, -0.077 per tbar over one cycle, brackets it with the
// 6-order run's fit (-0.0525).
TEST(MatrixPencil, RegressionAFlutterTrialsResponseWithASpuriousGrowingPole) {
  std::ifstream in(std::string(FLUTTERLAB_SOURCE_DIR) +
                   "/tests/engine/analysis/data/response_64a006_coarse_ubar2.31.csv");
  ASSERT_TRUE(in.good());
  flutterlab::simulation::TimeHistory h;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream row(line);
    double v[4];
    char comma;
    row >> v[0] >> comma >> v[1] >> comma >> v[2] >> comma >> v[3];
    h.tbar.push_back(v[0]), h.xi.push_back(v[1]), h.alpha_deg.push_back(v[2]), h.beta_deg.push_back(v[3]);
  }
  ASSERT_EQ(h.size(), 401u);
  std::vector<std::string> notes;
  const an::ResponseDamping d = an::response_damping(h, notes);
  EXPECT_GT(d.fit_confidence.value(), 0.9);
  EXPECT_NEAR(d.frequency_ratio.value(), 0.43, 0.01);
  EXPECT_LT(d.growth_rate_per_tbar.value(), -0.03);
  EXPECT_GT(d.growth_rate_per_tbar.value(), -0.08);
}
