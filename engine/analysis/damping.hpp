#pragma once
// Damping and frequency of a response history.
//
// Matrix pencil (Hua & Sarkar, IEEE Trans. ASSP 38(5), 1990): samples y_n = sum_i a_i z_i^n with
// z_i = exp(s_i dt); the poles z_i are the eigenvalues of pinv(V1) V2, V1 and V2 the first and last
// L rows of the dominant right singular vectors of the Hankel matrix of the samples. Several channels
// (plunge, pitch, flap) share their poles: their Hankel matrices are stacked. Amplitudes follow by
// least squares; the relative residual of the reconstruction gives a confidence figure.
// Log decrement: ln of the ratio of successive peaks of one channel over their spacing, a check.
//
// Times are whatever the caller's samples use (here tau); s = sigma + i omega per that unit.
#include <complex>
#include <vector>

namespace flutterlab::analysis {

struct DampedMode {
  double growth_rate = 0.0;      // sigma, per time unit (> 0: growing)
  double frequency = 0.0;        // omega, rad per time unit (>= 0)
  double damping_ratio = 0.0;    // -sigma / |s|
  double amplitude = 0.0;        // summed over channels, at the first sample
  double final_amplitude = 0.0;  // at the last sample: which mode dominates at the end
};

struct DampingFit {
  std::vector<DampedMode> modes;   // oscillatory and real modes, by descending final amplitude
  int dominant = -1;               // the oscillatory mode that dominates at the end, or -1
  double relative_residual = 1.0;  // || y - fit || / || y || over all channels
  /// 1 - relative_residual, clipped to [0, 1]: how much of the signal the modes explain.
  double confidence() const;
};

/// Fits damped sinusoids to channels sampled at spacing dt. `max_modes` caps the model order
/// (poles, counting a complex pair as two); `singular_value_tolerance` drops smaller singular values.
DampingFit fit_damped_sinusoids(const std::vector<std::vector<double>>& channels, double dt,
                                int max_modes = 16, double singular_value_tolerance = 1e-7);

struct LogDecrement {
  bool valid = false;
  double growth_rate = 0.0;  // mean ln(peak_{j+1} / peak_j) / spacing
  double frequency = 0.0;    // 2 pi / mean peak spacing
  int n_peaks = 0;
};

/// From the positive peaks of one channel sampled at spacing dt (peaks refined by a parabola).
LogDecrement log_decrement(const std::vector<double>& y, double dt);

/// A limit cycle: an oscillation that grew from its disturbance and then settled at a nonzero
/// amplitude, which no linear system does (its fastest-growing mode grows on). From the cycles of
/// one channel, each from an upward crossing of the last half's mean to the next, and their
/// amplitudes, half of each cycle's range (extremes refined by a parabola; a mean offset does not
/// count, nor a wiggle within a cycle):
///   - at least limit_cycle_min_cycles cycles;
///   - the first quarter of the cycles (at least two) changes by more than limit_cycle_onset_rate
///     in ln(amplitude) per cycle;
///   - over the last half (at least three) the least-squares slope of ln(amplitude) is below
///     limit_cycle_settled_rate per cycle, and the amplitudes there span less than
///     limit_cycle_spread of their mean;
///   - the settled amplitude is at least limit_cycle_amplitude_ratio times the first cycle's.
/// A linear mode changes at one rate throughout, so it is never one (tested over an ensemble). A
/// decay into a limit cycle (a large disturbance of a stable one) is not told apart from one record:
/// a lightly damped or neutral mode left after the faster ones have decayed looks the same, so it is
/// not reported.
struct LimitCycle {
  bool detected = false;
  int cycles = 0;                                   // cycle amplitudes found
  double amplitude = 0.0;                           // the last half's mean (channel units)
  double first_amplitude = 0.0;                     // the first cycle's
  double frequency = 0.0;                           // rad per time unit, over the last half
  double onset_rate = 0.0;                          // ln(amplitude) per cycle over the first quarter
  double settled_rate = 0.0;                        // the least-squares slope of it over the last half
  double settled_from = 0.0;                        // the start of the last half's first cycle
  std::vector<double> cycle_time, cycle_amplitude;  // every cycle: its middle, its amplitude
};
inline constexpr int limit_cycle_min_cycles = 6;
inline constexpr double limit_cycle_onset_rate = 0.03;
inline constexpr double limit_cycle_settled_rate = 0.01;
inline constexpr double limit_cycle_spread = 0.1;
inline constexpr double limit_cycle_amplitude_ratio = 1.25;
LimitCycle limit_cycle(const std::vector<double>& y, double dt);

}  // namespace flutterlab::analysis
