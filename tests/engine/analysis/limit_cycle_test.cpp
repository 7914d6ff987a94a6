// analysis::limit_cycle over generated classes of records: oscillations that grow into a limit cycle
// (a logistic envelope, with a mean offset, cycle-to-cycle jitter and any phase and sampling) are
// found, with their amplitude and frequency; linear modes (one rate throughout, growing, decaying or
// neutral), two modes (a decaying one beside a slowly growing, neutral or decaying one), a decay to
// a round-off floor and a decay into a limit cycle (not told from a neutral mode by one record)
// never are.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "engine/analysis/damping.hpp"

namespace an = flutterlab::analysis;

namespace {
constexpr double two_pi = 6.283185307179586;

struct Record {
  std::vector<double> y;
  double dt;
};

// y = offset + A(t) sin(omega t + phase), A from a0 toward a_lco at rate sigma (logistic in ln A),
// each cycle's amplitude scaled by 1 + jitter u, u uniform in [-1, 1].
Record toward_limit_cycle(std::mt19937& rng, double a0, double a_lco, double cycles_to_settle) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double omega = two_pi * (0.3 + 0.9 * u(rng)), period = two_pi / omega;
  const double dt = period / (12.0 + 60.0 * u(rng));
  const double phase = two_pi * u(rng), offset = (u(rng) - 0.5) * a_lco;
  const double jitter = 0.02 * u(rng);
  const double sigma = 6.0 / (cycles_to_settle * period);  // ln(A) closes e^-6 of its gap
  const double cycles = 2.5 * cycles_to_settle + 8.0;
  std::vector<double> scale(static_cast<std::size_t>(cycles) + 2);
  for (double& s : scale) s = 1.0 + jitter * (2.0 * u(rng) - 1.0);
  Record r{{}, dt};
  for (double t = 0.0; t < cycles * period; t += dt) {
    const double l0 = std::log(a0), l1 = std::log(a_lco);
    const double a = std::exp(l1 + (l0 - l1) * std::exp(-sigma * t));
    r.y.push_back(offset + a * scale[static_cast<std::size_t>(t / period)] * std::sin(omega * t + phase));
  }
  return r;
}

// y = offset + a0 exp(g t) sin(omega t + phase) + a1 exp(g1 t) sin(omega1 t): one or two linear modes.
Record linear(std::mt19937& rng, double growth_per_cycle, bool second_mode) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double omega = two_pi * (0.3 + 0.9 * u(rng)), period = two_pi / omega;
  const double dt = period / (12.0 + 60.0 * u(rng));
  const double phase = two_pi * u(rng), offset = u(rng) - 0.5;
  const double g = growth_per_cycle / period;
  const double omega1 = omega * (1.1 + 0.5 * u(rng)), g1 = (0.1 * u(rng) - 0.05) / period;
  Record r{{}, dt};
  for (double t = 0.0; t < 40.0 * period; t += dt)
    r.y.push_back(offset + std::exp(g * t) * std::sin(omega * t + phase) +
                  (second_mode ? 0.6 * std::exp(g1 * t) * std::sin(omega1 * t) : 0.0));
  return r;
}
}  // namespace

TEST(LimitCycle, AnOscillationThatGrowsIntoALimitCycleIsFoundWithItsAmplitude) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double a_lco = 0.1 + 10.0 * u(rng);
    // from 1-10 % of it, settled within 5-13 cycles (so the first whole cycle is at most 70 % of it)
    const double a0 = a_lco * (0.01 + 0.09 * u(rng));
    const Record r = toward_limit_cycle(rng, a0, a_lco, 5.0 + 8.0 * u(rng));
    const an::LimitCycle lco = an::limit_cycle(r.y, r.dt);
    ASSERT_TRUE(lco.detected) << "trial " << trial << ": onset " << lco.onset_rate << ", settled "
                              << lco.settled_rate << ", cycles " << lco.cycles << ", first "
                              << lco.first_amplitude << ", settled at " << lco.amplitude << " (" << a_lco
                              << ")";
    EXPECT_NEAR(lco.amplitude / a_lco, 1.0, 0.03) << "trial " << trial;  // the jitter is up to 2 %
  }
}

TEST(LimitCycle, TheFrequencyIsTheOscillations) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const Record r = toward_limit_cycle(rng, 0.05, 1.0, 5.0);
    // the record's own frequency: count the upward zero crossings of y - mean over the last half
    const an::LimitCycle lco = an::limit_cycle(r.y, r.dt);
    ASSERT_TRUE(lco.detected);
    double mean = 0.0;
    const std::size_t half = r.y.size() / 2;
    for (std::size_t i = half; i < r.y.size(); ++i) mean += r.y[i] / static_cast<double>(r.y.size() - half);
    std::vector<double> crossings;
    for (std::size_t i = half + 1; i < r.y.size(); ++i)
      if (r.y[i - 1] < mean && r.y[i] >= mean)
        crossings.push_back((i - 1 + (mean - r.y[i - 1]) / (r.y[i] - r.y[i - 1])) * r.dt);
    ASSERT_GE(crossings.size(), 3u);
    const double omega = two_pi * (crossings.size() - 1) / (crossings.back() - crossings.front());
    EXPECT_NEAR(lco.frequency / omega, 1.0, 0.01) << "trial " << trial;
  }
}

TEST(LimitCycle, LinearModesBeatingModesAndARoundOffFloorAreNone) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const double growth = -0.3 + 0.6 * u(rng);  // ln(amplitude) per cycle, -0.3 .. 0.3
    const Record r = linear(rng, growth, trial % 3 == 0);
    const an::LimitCycle lco = an::limit_cycle(r.y, r.dt);
    EXPECT_FALSE(lco.detected) << "trial " << trial << ": growth " << growth << " per cycle, onset "
                               << lco.onset_rate << ", settled " << lco.settled_rate;
  }
  // A decay to a floor of round-off: settled, but at 1e-12 of where it started.
  for (int trial = 0; trial < 50; ++trial) {
    Record r = linear(rng, -1.0, false);
    std::normal_distribution<double> noise(0.0, 1e-12);
    for (double& y : r.y) y += noise(rng);
    EXPECT_FALSE(an::limit_cycle(r.y, r.dt).detected) << "trial " << trial;
  }
  // A decay into a limit cycle: from one record, the same as a neutral mode left over.
  for (int trial = 0; trial < 50; ++trial) {
    const double a_lco = 0.1 + 10.0 * u(rng);
    const Record r = toward_limit_cycle(rng, a_lco * (2.0 + 8.0 * u(rng)), a_lco, 3.0 + 8.0 * u(rng));
    EXPECT_FALSE(an::limit_cycle(r.y, r.dt).detected) << "trial " << trial;
  }
}
