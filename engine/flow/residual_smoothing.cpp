#include "engine/flow/residual_smoothing.hpp"

#include <algorithm>
#include <cstring>

#include "engine/core/vector_clones.hpp"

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
  for_rows(parallel, nj_, ni_, [&](int, int j0, int j1) { smooth_rings(R, j0, j1); });
  smooth_rays(R, parallel);
}

void ResidualSmoothing::smooth_rings(std::vector<Conserved>& R, int j0, int j1) const {
  if (eps_ > 0.0) around(R.data(), j0, j1);
}

void ResidualSmoothing::smooth_rays(std::vector<Conserved>& R, ParallelRows* parallel) const {
  if (eps_ <= 0.0) return;
  Conserved* r = R.data();
  for_rows(parallel, ni_, nj_, [&](int, int i0, int i1) { outwards(r, i0, i1); });
}

namespace {
// Four doubles as one value (GCC's vector extension: one AVX2 operation, or two SSE2 ones, per
// arithmetic operator, element by element with IEEE arithmetic, so the bits are the scalar code's).
typedef double Double4 __attribute__((vector_size(32)));
// Returned by value from these inline helpers only, never across a library boundary, so GCC's note
// that the ABI of such a return differs between baseline and AVX code does not apply.
#if defined(__clang__)
#pragma clang diagnostic ignored "-Wpsabi"
#elif defined(__GNUC__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif
inline Double4 load4(const double* a) {
  Double4 v;
  std::memcpy(&v, a, sizeof v);
  return v;
}
inline void store4(double* a, Double4 v) { std::memcpy(a, &v, sizeof v); }

// The cyclic sweeps of `Rings` rings at once (the rings y[0..Rings)): each ring's recurrence
// carries its last element in registers, four components wide.
template <int Rings>
FLUTTERLAB_VECTOR_CLONES void around_rings(Conserved* const* y, int ni, double e, double gamma,
                                           double sm_factor, const double* p, const double* c,
                                           const double* z) {
  Double4 carry[Rings];
  for (int r = 0; r < Rings; ++r) {
    carry[r] = load4(y[r][0].data()) * p[0];
    store4(y[r][0].data(), carry[r]);
  }
  for (int k = 1; k < ni; ++k)
    for (int r = 0; r < Rings; ++r) {
      carry[r] = (load4(y[r][k].data()) + e * carry[r]) * p[k];
      store4(y[r][k].data(), carry[r]);
    }
  for (int k = ni - 2; k >= 0; --k)
    for (int r = 0; r < Rings; ++r) {
      carry[r] = load4(y[r][k].data()) - c[k] * carry[r];
      store4(y[r][k].data(), carry[r]);
    }
  for (int r = 0; r < Rings; ++r) {
    const Double4 f = (load4(y[r][0].data()) - e / gamma * load4(y[r][ni - 1].data())) / sm_factor;
    for (int k = 0; k < ni; ++k) store4(y[r][k].data(), load4(y[r][k].data()) - f * z[k]);
  }
}
}  // namespace

// Around, each ring j: the cyclic system by Thomas plus the Sherman-Morrison correction, all four
// components at once. The sweeps are recurrences along the ring, so four rings go through each
// sweep together: their chains are independent and overlap in the processor, and every element
// gets the same operations in the same order as a ring alone (the bits do not change).
void ResidualSmoothing::around(Conserved* R, int j0, int j1) const {
  const double e = eps_;
  const double gamma = -(1.0 + 2.0 * e);
  for (int jb = j0; jb < j1; jb += 4) {
    const int nr = std::min(4, j1 - jb);
    Conserved* y[4];
    for (int r = 0; r < nr; ++r) y[r] = R + static_cast<std::size_t>(jb + r) * ni_;
    const double *p = pi_.data(), *c = ci_.data(), *z = zi_.data();
    switch (nr) {
      case 4:
        around_rings<4>(y, ni_, e, gamma, sm_factor_, p, c, z);
        break;
      case 3:
        around_rings<3>(y, ni_, e, gamma, sm_factor_, p, c, z);
        break;
      case 2:
        around_rings<2>(y, ni_, e, gamma, sm_factor_, p, c, z);
        break;
      default:
        around_rings<1>(y, ni_, e, gamma, sm_factor_, p, c, z);
        break;
    }
  }
}

// Outwards: the rays i0 .. i1 - 1 at once, ring by ring (rows are contiguous).
FLUTTERLAB_VECTOR_CLONES void ResidualSmoothing::outwards(Conserved* R, int i0, int i1) const {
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
