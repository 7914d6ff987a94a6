// Kind forced keeps its history in bounded memory: beyond a row limit it records every k-th step
// (the first and the last always), as a coupled run does, and its summary, computed from every step
// of the last two cycles, is the same to the bit as the unbounded run's. The limits are generated
// (every k from 1 to beyond the cycle), on a short coarse-mesh CT5.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/case/presets.hpp"
#include "engine/runs/forced.hpp"

namespace flutterlab::runs {
namespace {

simulation::Case short_ct5() {
  simulation::Case c = simulation::find_preset("agard_ct5")->value;
  c.mesh.preset = "coarse";
  c.numerics.max_iterations = 200;
  c.numerics.steps_per_tbar = 12;
  c.motion.cycles = 3.0;
  return c;
}

void expect_same_bits(double a, double b, const char* what, long limit) {
  if (std::isnan(a) && std::isnan(b)) return;
  EXPECT_EQ(a, b) << what << " at the row limit " << limit;
}

TEST(ForcedHistory, BeyondItsRowLimitItKeepsEveryKthStepAndTheSameSummary) {
  const simulation::Case c = short_ct5();
  const ForcedResult all = run_forced(c, {});
  const long steps = 36;
  ASSERT_EQ(all.history->size(), static_cast<std::size_t>(steps + 1));
  EXPECT_EQ(all.history->step_stride, 1);
  for (long limit : {36L, 35L, 20L, 12L, 7L, 5L, 2L, 1L}) {
    const ForcedResult r = run_forced(c, {}, limit);
    const long k = (steps + limit - 1) / limit;
    const simulation::TimeHistory& h = *r.history;
    EXPECT_EQ(h.step_stride, k) << limit;
    // Steps 0, k, 2k, ... and the last: the rows of the full history at those steps.
    std::size_t row = 0;
    for (long step = 0; step <= steps; ++step) {
      if (step % k != 0 && step != steps) continue;
      ASSERT_LT(row, h.size()) << limit;
      EXPECT_EQ(h.tbar[row], all.history->tbar[static_cast<std::size_t>(step)]) << limit << " step " << step;
      EXPECT_EQ(h.cl[row], all.history->cl[static_cast<std::size_t>(step)]) << limit << " step " << step;
      EXPECT_EQ(h.alpha_deg[row], all.history->alpha_deg[static_cast<std::size_t>(step)]) << limit;
      ++row;
    }
    EXPECT_EQ(row, h.size()) << limit;
    expect_same_bits(r.cl_max, all.cl_max, "cl_max", limit);
    expect_same_bits(r.cl_min, all.cl_min, "cl_min", limit);
    expect_same_bits(r.cm_max, all.cm_max, "cm_max", limit);
    expect_same_bits(r.cm_min, all.cm_min, "cm_min", limit);
    expect_same_bits(r.cl_harmonic_amplitude, all.cl_harmonic_amplitude, "cl harmonic", limit);
    expect_same_bits(r.cl_harmonic_phase_deg, all.cl_harmonic_phase_deg, "cl phase", limit);
    expect_same_bits(r.cm_harmonic_amplitude, all.cm_harmonic_amplitude, "cm harmonic", limit);
    expect_same_bits(r.cm_harmonic_phase_deg, all.cm_harmonic_phase_deg, "cm phase", limit);
    expect_same_bits(r.periodicity, all.periodicity, "periodicity", limit);
  }
}

}  // namespace
}  // namespace flutterlab::runs
