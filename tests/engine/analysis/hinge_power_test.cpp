#include "engine/analysis/hinge_power.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/types.hpp"

namespace flutterlab::analysis {
namespace {

TEST(HalfDecayInterval, DampedSineHalvesAfterLn2OverDamping) {
  std::vector<double> t, a;
  const double sigma = 0.2;  // per tbar
  for (int i = 0; i <= 3000; ++i) {
    t.push_back(0.01 * i);
    a.push_back(std::exp(-sigma * t.back()) * std::sin(2.0 * pi * t.back()));
  }
  const HalfDecayInterval h = find_half_decay_interval(t, a, 0.0);
  ASSERT_TRUE(h.found);
  EXPECT_NEAR(h.t1, 0.25, 0.02);  // first crest
  // The last crest above half the peak lies within half a period before the envelope's crossing.
  const double envelope_crossing = h.t1 + std::log(2.0) / sigma;
  EXPECT_LE(h.t2, envelope_crossing + 1e-9);
  EXPECT_GT(h.t2, envelope_crossing - 0.6);
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] > h.t2 + 1e-9) {
      ASSERT_LT(std::abs(a[i]), 0.5 * h.peak);
    }
}

TEST(HalfDecayInterval, GrowingResponseIsNotFound) {
  std::vector<double> t, a;
  for (int i = 0; i <= 1000; ++i) {
    t.push_back(0.01 * i);
    a.push_back(std::exp(0.1 * t.back()) * std::sin(2.0 * pi * t.back()));
  }
  EXPECT_FALSE(find_half_decay_interval(t, a, 0.0).found);
}

TEST(HalfDecayInterval, StartsLookingAtTheGivenTime) {
  std::vector<double> t = {0, 1, 2, 3, 4, 5, 6}, a = {5, 0, 1, 0, 0.3, 0, 0.1};
  const HalfDecayInterval h = find_half_decay_interval(t, a, 1.5);
  ASSERT_TRUE(h.found);
  EXPECT_EQ(h.t1, 2.0);
  EXPECT_EQ(h.peak, 1.0);
  EXPECT_NEAR(h.t2, 2.5, 1e-12);  // |a| falls from 1 to 0 between t = 2 and 3
}

}  // namespace
}  // namespace flutterlab::analysis
