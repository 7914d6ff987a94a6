#include "engine/analysis/time_resolution.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include "engine/core/bdf.hpp"
#include "engine/core/types.hpp"

namespace flutterlab::analysis {
namespace {
// Below this many steps per cycle the BDF's principal root no longer tells the frequency.
constexpr double fewest_steps_per_cycle = 3.0;
}  // namespace

double bdf_frequency_error(int order, double steps_per_cycle) {
  // y' = i omega y: (3/2 - i theta) z^2 - 2 z + 1/2 = 0 with theta = omega dt (BDF3:
  // (11/6 - i theta) z^3 - 3 z^2 + 3/2 z - 1/3 = 0); the principal root is the one near
  // exp(i theta), and its phase per step over theta is the frequency's ratio.
  const double theta = 2.0 * pi / steps_per_cycle;
  const std::complex<double> exact = std::polar(1.0, theta);
  if (order >= 3) {  // Newton's iteration from exp(i theta), which lies within (omega dt)^4 of the root
    const BdfWeights w = BdfWeights::of_order(3);
    const std::complex<double> a(w.c_new, -theta);
    std::complex<double> z = exact;
    for (int k = 0; k < 50; ++k) {
      const std::complex<double> f = ((a * z + w.c_n) * z + w.c_prev) * z + w.c_prev2;
      const std::complex<double> df = (3.0 * a * z + 2.0 * w.c_n) * z + w.c_prev;
      const std::complex<double> dz = f / df;
      z -= dz;
      if (std::abs(dz) <= 1e-15) break;
    }
    return 1.0 - std::arg(z) / theta;
  }
  const std::complex<double> a(1.5, -theta);
  const std::complex<double> d = std::sqrt(std::complex<double>(4.0) - 2.0 * a);
  const std::complex<double> z1 = (2.0 + d) / (2.0 * a), z2 = (2.0 - d) / (2.0 * a);
  const std::complex<double> z = std::abs(z1 - exact) < std::abs(z2 - exact) ? z1 : z2;
  return 1.0 - std::arg(z) / theta;
}

std::optional<int> steps_per_tbar_to_resolve(double frequency_ratio, int steps_per_tbar,
                                             int min_steps_per_cycle, int order) {
  if (!(frequency_ratio > 0.0) || !std::isfinite(frequency_ratio) || min_steps_per_cycle <= 0 ||
      steps_per_tbar <= 0)
    return std::nullopt;
  if (steps_per_tbar / frequency_ratio >= min_steps_per_cycle) return std::nullopt;
  // The true frequency f, whose BDF value at steps_per_tbar is the measured one:
  // f (1 - error(steps / f)) = measured, by fixed-point iteration from the measured value (the
  // error changes slowly with f, so a few iterations settle it).
  double f = frequency_ratio;
  for (int i = 0; i < 50; ++i) {
    const double per_cycle = std::max(steps_per_tbar / f, fewest_steps_per_cycle);
    const double next = frequency_ratio / (1.0 - bdf_frequency_error(order, per_cycle));
    if (std::abs(next - f) <= 1e-12 * next) break;
    f = next;
  }
  return static_cast<int>(std::ceil(1.05 * min_steps_per_cycle * f));
}

}  // namespace flutterlab::analysis
