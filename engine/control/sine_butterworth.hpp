#pragma once
// Digital low-pass filters run as cascaded second-order sections, and the sine-Butterworth design
// of the paper's sensor filter ("10-order sine-Butterworth filter", Active Control Studies).
//
// Sine Butterworth (Gomez, J. Business & Economic Statistics 19, 2001; docs/design.md 7):
//   |H(e^{i w})|^2 = 1 / (1 + (sin(w/2) / sin(w_c/2))^(2N)),   w in rad per sample,
// all-pole: H(z) = K / D(z^-1). Poles: for k = 0..N-1, w_k = exp(i pi (2k+1) / N), solve
//   z^2 - (2 - 4 sin^2(w_c/2) w_k) z + 1 = 0
// and keep the root inside the unit circle; K = D(1) for unit gain at DC. (The tangent Butterworth of
// the usual `butter` functions, the bilinear-transform design, has N zeros at z = -1 instead.)
// A high-order filter is run as second-order sections: its direct-form polynomial is ill-conditioned.
#include <complex>
#include <vector>

namespace flutterlab::control {

/// One section y = (b0 + b1 z^-1 + b2 z^-2) / (1 + a1 z^-1 + a2 z^-2) x (a first-order section has
/// b2 = a2 = 0), run in transposed direct form II.
struct SecondOrderSection {
  double b0 = 1.0, b1 = 0.0, b2 = 0.0, a1 = 0.0, a2 = 0.0;
};

class SecondOrderSections {
 public:
  SecondOrderSections() = default;
  explicit SecondOrderSections(std::vector<SecondOrderSection> sections);

  /// Filters one sample.
  double step(double x);
  /// Sets the internal state to the steady state for a constant input x (no start-up transient).
  void reset(double x = 0.0);
  /// Frequency response at w rad per sample.
  std::complex<double> response(double w) const;
  double dc_gain() const { return response(0.0).real(); }
  /// The denominator polynomial 1 + a_1 z^-1 + ... (coefficients, for checks against published designs).
  std::vector<double> denominator() const;
  /// The overall gain: the product of the sections' b0 (an all-pole design's K).
  double gain() const;

  const std::vector<SecondOrderSection>& sections() const { return sections_; }
  int order() const;

 private:
  std::vector<SecondOrderSection> sections_;
  std::vector<double> s1_, s2_;  // transposed direct form II state of each section
};

/// The order-N sine-Butterworth low-pass with cutoff w_c (rad per sample, 0 < w_c < pi), unit DC gain.
SecondOrderSections design_sine_butterworth(int order, double cutoff_rad_per_sample);

}  // namespace flutterlab::control
