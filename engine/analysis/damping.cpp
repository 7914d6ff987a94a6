#include "engine/analysis/damping.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <utility>

#include "engine/core/types.hpp"

namespace flutterlab::analysis {

double DampingFit::confidence() const { return std::clamp(1.0 - relative_residual, 0.0, 1.0); }

DampingFit fit_damped_sinusoids(const std::vector<std::vector<double>>& channels, double dt, int max_modes,
                                double singular_value_tolerance) {
  using cd = std::complex<double>;
  DampingFit fit;
  if (channels.empty()) return fit;
  const Eigen::Index N = static_cast<Eigen::Index>(channels.front().size());
  if (N < 8) return fit;
  const Eigen::Index L = N / 3;  // pencil parameter: N/3 is near-optimal against noise
  const Eigen::Index rows_per = N - L;
  const Eigen::Index n_ch = static_cast<Eigen::Index>(channels.size());

  // Each channel scaled to unit RMS so that none dominates the pole estimate by its units.
  std::vector<double> scale(channels.size(), 1.0);
  for (std::size_t c = 0; c < channels.size(); ++c) {
    double ss = 0.0;
    for (double v : channels[c]) ss += v * v;
    scale[c] = ss > 0.0 ? 1.0 / std::sqrt(ss / static_cast<double>(N)) : 0.0;
  }
  Eigen::MatrixXd Y(rows_per * n_ch, L + 1);
  for (Eigen::Index c = 0; c < n_ch; ++c)
    for (Eigen::Index i = 0; i < rows_per; ++i)
      for (Eigen::Index j = 0; j <= L; ++j)
        Y(c * rows_per + i, j) = channels[static_cast<std::size_t>(c)][static_cast<std::size_t>(i + j)] *
                                 scale[static_cast<std::size_t>(c)];
  // Y = Q R: the right singular vectors of Y are those of the small square R.
  const Eigen::MatrixXd R =
      Y.householderQr().matrixQR().topRows(std::min(Y.rows(), Y.cols())).triangularView<Eigen::Upper>();
  Eigen::BDCSVD<Eigen::MatrixXd> svd(R, Eigen::ComputeThinV);
  const Eigen::VectorXd& sv = svd.singularValues();
  if (sv.size() == 0 || sv(0) <= 0.0) return fit;
  Eigen::Index M = 0;
  while (M < sv.size() && M < max_modes && sv(M) > singular_value_tolerance * sv(0)) ++M;
  if (M == 0) return fit;
  const Eigen::MatrixXd V = svd.matrixV().leftCols(M);
  const Eigen::MatrixXd V1 = V.topRows(L);
  const Eigen::MatrixXd V2 = V.bottomRows(L);
  const Eigen::MatrixXd A = V1.completeOrthogonalDecomposition().solve(V2);
  Eigen::EigenSolver<Eigen::MatrixXd> eig(A.transpose());  // poles of pinv(V1) V2 (row convention)
  const Eigen::VectorXcd z = eig.eigenvalues();

  // Amplitudes per channel: Vandermonde least squares. A column is z^n for a decaying pole and
  // z^(n - N + 1) for a growing one, so that every column's largest entry is 1: a spurious growing
  // pole's z^n would otherwise reach 1e30 by the record's end, and the least squares would lose the
  // other columns to its scale (a fit of the 64A006 response explaining 3 % of it instead of 95 %).
  // first(m) = z_m^-(N-1) for a growing pole (1 otherwise) turns its amplitude back into the one at n = 0.
  Eigen::MatrixXcd Z(N, M);
  Eigen::VectorXcd first = Eigen::VectorXcd::Ones(M);
  for (Eigen::Index m = 0; m < M; ++m) {
    const bool growing = std::abs(z(m)) > 1.0;
    const cd step = growing ? 1.0 / z(m) : z(m);
    cd zn(1.0, 0.0);
    for (Eigen::Index n = 0; n < N; ++n, zn *= step) Z(growing ? N - 1 - n : n, m) = zn;
    if (growing) first(m) = zn / step;  // z^-(N-1)
  }
  const auto qr = Z.colPivHouseholderQr();
  Eigen::VectorXd amp0 = Eigen::VectorXd::Zero(M);
  double res2 = 0.0, norm2 = 0.0;
  for (Eigen::Index c = 0; c < n_ch; ++c) {
    Eigen::VectorXcd y(N);
    for (Eigen::Index n = 0; n < N; ++n)
      y(n) = channels[static_cast<std::size_t>(c)][static_cast<std::size_t>(n)];
    const Eigen::VectorXcd a = qr.solve(y);
    res2 += (Z * a - y).squaredNorm();
    norm2 += y.squaredNorm();
    const double sc = scale[static_cast<std::size_t>(c)];
    for (Eigen::Index m = 0; m < M; ++m) amp0(m) += std::abs(a(m) * first(m)) * sc;
  }
  fit.relative_residual = norm2 > 0.0 ? std::sqrt(res2 / norm2) : 1.0;

  // Poles to modes; a complex pair is reported once (positive frequency).
  for (Eigen::Index m = 0; m < M; ++m) {
    const cd s = std::log(z(m)) / dt;
    if (s.imag() < -1e-12) continue;
    DampedMode mode;
    mode.growth_rate = s.real();
    mode.frequency = std::abs(s.imag());
    mode.damping_ratio = std::abs(s) > 0.0 ? -s.real() / std::abs(s) : 0.0;
    const double pair = mode.frequency > 1e-12 ? 2.0 : 1.0;
    mode.amplitude = pair * amp0(m);
    mode.final_amplitude = mode.amplitude * std::exp(s.real() * dt * static_cast<double>(N - 1));
    fit.modes.push_back(mode);
  }
  std::sort(fit.modes.begin(), fit.modes.end(),
            [](const DampedMode& a, const DampedMode& b) { return a.final_amplitude > b.final_amplitude; });
  for (std::size_t i = 0; i < fit.modes.size(); ++i)
    if (fit.modes[i].frequency > 1e-6) {
      fit.dominant = static_cast<int>(i);
      break;
    }
  return fit;
}

namespace {
// The parabola through the three samples about sample i: its vertex (time, value).
std::pair<double, double> vertex(const std::vector<double>& y, std::size_t i, double dt) {
  const double a = y[i - 1], b = y[i], c = y[i + 1];
  const double den = a - 2.0 * b + c;
  const double off = den != 0.0 ? 0.5 * (a - c) / den : 0.0;
  return {(static_cast<double>(i) + off) * dt, b - 0.25 * (a - c) * off};
}
}  // namespace

LogDecrement log_decrement(const std::vector<double>& y, double dt) {
  LogDecrement r;
  std::vector<double> t_peak, y_peak;
  for (std::size_t i = 1; i + 1 < y.size(); ++i) {
    if (y[i] > y[i - 1] && y[i] >= y[i + 1] && y[i] > 0.0) {
      const auto [t, v] = vertex(y, i, dt);
      t_peak.push_back(t);
      y_peak.push_back(v);
    }
  }
  r.n_peaks = static_cast<int>(t_peak.size());
  if (t_peak.size() < 3) return r;
  const double span = t_peak.back() - t_peak.front();
  const double cycles = static_cast<double>(t_peak.size() - 1);
  if (!(span > 0.0) || !(y_peak.front() > 0.0) || !(y_peak.back() > 0.0)) return r;
  r.growth_rate = std::log(y_peak.back() / y_peak.front()) / span;
  r.frequency = 2.0 * 3.14159265358979323846 * cycles / span;
  r.valid = true;
  return r;
}

LimitCycle limit_cycle(const std::vector<double>& y, double dt) {
  LimitCycle r;
  if (y.size() < 8) return r;
  // Cycles: from one upward crossing of the last half's mean to the next; a cycle's amplitude is
  // half its range (extremes refined by a parabola), so wiggles within a cycle do not count.
  double centre = 0.0;
  const std::size_t half = y.size() / 2;
  for (std::size_t i = half; i < y.size(); ++i) centre += y[i] / static_cast<double>(y.size() - half);
  std::vector<double>& amplitude = r.cycle_amplitude;
  std::vector<double> t_crossing;
  std::size_t start = 0;
  for (std::size_t i = 1; i < y.size(); ++i) {
    if (!(y[i - 1] < centre && y[i] >= centre)) continue;
    const double t_cross = (static_cast<double>(i - 1) + (centre - y[i - 1]) / (y[i] - y[i - 1])) * dt;
    if (!t_crossing.empty()) {
      std::size_t i_max = start, i_min = start;
      for (std::size_t j = start; j < i; ++j) {
        if (y[j] > y[i_max]) i_max = j;
        if (y[j] < y[i_min]) i_min = j;
      }
      auto refined = [&](std::size_t j) {
        return j > 0 && j + 1 < y.size() ? vertex(y, j, dt).second : y[j];
      };
      amplitude.push_back(0.5 * (refined(i_max) - refined(i_min)));
      r.cycle_time.push_back(0.5 * (t_crossing.back() + t_cross));
    }
    t_crossing.push_back(t_cross);
    start = i;
  }
  const int n = static_cast<int>(amplitude.size());
  r.cycles = n;
  if (n < limit_cycle_min_cycles) return r;
  for (double a : amplitude)
    if (!(a > 0.0)) return r;
  const int early = std::max(2, n / 4), late = std::max(3, n / 2);
  const int late0 = n - late;
  r.first_amplitude = amplitude.front();
  r.onset_rate = std::log(amplitude[static_cast<std::size_t>(early - 1)] / amplitude.front()) / (early - 1);
  // the least-squares slope of ln(amplitude) against the cycle over the last half
  double sk = 0.0, sl = 0.0, skk = 0.0, skl = 0.0;
  for (int k = late0; k < n; ++k) {
    const double l = std::log(amplitude[static_cast<std::size_t>(k)]);
    sk += k, sl += l, skk += static_cast<double>(k) * k, skl += k * l;
  }
  r.settled_rate = (late * skl - sk * sl) / (late * skk - sk * sk);
  double lo = amplitude.back(), hi = lo, mean = 0.0;
  for (int k = late0; k < n; ++k) {
    const double a = amplitude[static_cast<std::size_t>(k)];
    lo = std::min(lo, a);
    hi = std::max(hi, a);
    mean += a / late;
  }
  r.amplitude = mean;
  r.settled_from = t_crossing[static_cast<std::size_t>(late0)];
  r.frequency = 2.0 * pi * late / (t_crossing.back() - r.settled_from);
  r.detected = r.onset_rate > limit_cycle_onset_rate && std::abs(r.settled_rate) < limit_cycle_settled_rate &&
               (hi - lo) < limit_cycle_spread * mean &&
               mean > limit_cycle_amplitude_ratio * r.first_amplitude;
  return r;
}

}  // namespace flutterlab::analysis
