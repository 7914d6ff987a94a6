#include "engine/flow/residual_smoothing.hpp"

#include <algorithm>

namespace flutterlab::flow {

namespace {
// Thomas factorisation of the tridiagonal matrix with sub/super diagonal -e and diagonal d[k]:
// c[k] = modified super diagonal, p[k] = 1 / modified pivot.
void factorise(const std::vector<double>& d, double e, std::vector<double>& c, std::vector<double>& p) {
  const std::size_t n = d.size();
  c.assign(n, 0.0);
  p.assign(n, 0.0);
  double piv = d[0];
  p[0] = 1.0 / piv;
  c[0] = -e * p[0];
  for (std::size_t k = 1; k < n; ++k) {
    piv = d[k] + e * c[k - 1];
    p[k] = 1.0 / piv;
    c[k] = -e * p[k];
  }
}
void thomas(double* r, int n, const std::vector<double>& c, const std::vector<double>& p, double e) {
  r[0] *= p[0];
  for (int k = 1; k < n; ++k) r[k] = (r[k] + e * r[k - 1]) * p[k];
  for (int k = n - 2; k >= 0; --k) r[k] -= c[k] * r[k + 1];
}
}  // namespace

double ResidualSmoothing::epsilon_for(double cfl, double cfl_explicit) {
  const double ratio = cfl / cfl_explicit;
  return std::max(0.0, 0.25 * (ratio * ratio - 1.0));
}

ResidualSmoothing::ResidualSmoothing(int ni, int nj, double epsilon) : ni_(ni), nj_(nj), eps_(epsilon) {
  const double e = epsilon;
  // Around: cyclic matrix A = B + u v^T with u = (gamma, 0, .., -e), v = (1, 0, .., -e / gamma).
  const double gamma = -(1.0 + 2.0 * e);
  std::vector<double> d(ni, 1.0 + 2.0 * e);
  d[0] -= gamma;
  d[ni - 1] -= e * e / gamma;
  factorise(d, e, ci_, pi_);
  zi_.assign(ni, 0.0);
  zi_[0] = gamma;
  zi_[ni - 1] = -e;
  thomas(zi_.data(), ni, ci_, pi_, e);
  sm_factor_ = 1.0 + zi_[0] - e / gamma * zi_[ni - 1];
  // Outwards: zero-gradient ends.
  std::vector<double> dj(nj, 1.0 + 2.0 * e);
  dj[0] = 1.0 + e;
  dj[nj - 1] = 1.0 + e;
  factorise(dj, e, cj_, pj_);
}

void ResidualSmoothing::apply(std::vector<Conserved>& R, ParallelRows* parallel) const {
  if (eps_ <= 0.0) return;
  Conserved* r = R.data();
  for_rows(parallel, nj_, ni_, [&](int, int j0, int j1) { around(r, j0, j1); });
  for_rows(parallel, ni_, nj_, [&](int, int i0, int i1) { outwards(r, i0, i1); });
}

// Around, each ring j: the cyclic system by Thomas plus the Sherman-Morrison correction, all four
// components at once.
void ResidualSmoothing::around(Conserved* R, int j0, int j1) const {
  const double e = eps_;
  const double gamma = -(1.0 + 2.0 * e);
  for (int j = j0; j < j1; ++j) {
    Conserved* y = R + static_cast<std::size_t>(j) * ni_;
    for (int q = 0; q < 4; ++q) y[0][q] *= pi_[0];
    for (int k = 1; k < ni_; ++k)
      for (int q = 0; q < 4; ++q) y[k][q] = (y[k][q] + e * y[k - 1][q]) * pi_[k];
    for (int k = ni_ - 2; k >= 0; --k)
      for (int q = 0; q < 4; ++q) y[k][q] -= ci_[k] * y[k + 1][q];
    for (int q = 0; q < 4; ++q) {
      const double f = (y[0][q] - e / gamma * y[ni_ - 1][q]) / sm_factor_;
      for (int k = 0; k < ni_; ++k) y[k][q] -= f * zi_[k];
    }
  }
}

// Outwards: the rays i0 .. i1 - 1 at once, ring by ring (rows are contiguous).
void ResidualSmoothing::outwards(Conserved* R, int i0, int i1) const {
  const double e = eps_;
  auto row = [&](int j) { return R + static_cast<std::size_t>(j) * ni_; };
  for (int i = i0; i < i1; ++i)
    for (int q = 0; q < 4; ++q) row(0)[i][q] *= pj_[0];
  for (int j = 1; j < nj_; ++j) {
    Conserved* y = row(j);
    const Conserved* below = row(j - 1);
    const double p = pj_[j];
    for (int i = i0; i < i1; ++i)
      for (int q = 0; q < 4; ++q) y[i][q] = (y[i][q] + e * below[i][q]) * p;
  }
  for (int j = nj_ - 2; j >= 0; --j) {
    Conserved* y = row(j);
    const Conserved* above = row(j + 1);
    const double c = cj_[j];
    for (int i = i0; i < i1; ++i)
      for (int q = 0; q < 4; ++q) y[i][q] -= c * above[i][q];
  }
}

}  // namespace flutterlab::flow
