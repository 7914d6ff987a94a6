#include "engine/flow/pseudo_time.hpp"

#include <algorithm>
#include <cmath>

#include "engine/core/vector_clones.hpp"
#include "engine/flow/runge_kutta5.hpp"

namespace flutterlab::flow {

namespace {

bool dissipation_at(const PseudoTimeProblem& p, int k) {
  return p.hybrid ? HybridRungeKutta5::evaluate_dissipation[k] : RungeKutta5::evaluate_dissipation[k];
}

// The dissipation of stage k over nodes [n0, n1): the last evaluated (the paper's scheme), or the
// hybrid scheme's blend into s.D (sized by the caller).
FLUTTERLAB_VECTOR_CLONES const std::vector<Conserved>& stage_dissipation(const PseudoTimeProblem& p, int k,
                                                                         PseudoTimeScratch& s, std::size_t n0,
                                                                         std::size_t n1) {
  if (!p.hybrid) return s.res.dissipation;
  const double b = HybridRungeKutta5::beta[k];
  if (k == 0) {
    for (std::size_t n = n0; n < n1; ++n) s.D[n] = s.res.dissipation[n];
  } else if (HybridRungeKutta5::evaluate_dissipation[k]) {
    for (std::size_t n = n0; n < n1; ++n)
      for (int q = 0; q < 4; ++q) s.D[n][q] = b * s.res.dissipation[n][q] + (1.0 - b) * s.D[n][q];
  }
  return s.D;
}

// (R_i[0] / V_i)^2 of nodes [n0, n1), and their sum in node order (the RMS of rms_density).
void squares(const std::vector<Conserved>& R, const std::vector<double>& V, std::vector<double>& square,
             std::size_t n0, std::size_t n1) {
  for (std::size_t n = n0; n < n1; ++n) square[n] = (R[n][0] / V[n]) * (R[n][0] / V[n]);
}
double rms_of_squares(const std::vector<double>& square) {
  double s = 0.0;
  for (double x : square) s += x;
  return std::sqrt(s / static_cast<double>(square.size()));
}

// A dual-time stage's residual, R = flux - dissipation + physical-time term, per node and component.
FLUTTERLAB_VECTOR_CLONES void stage_residual(const std::vector<Conserved>& flux,
                                             const std::vector<Conserved>& dissipation,
                                             const std::vector<Conserved>& time_term,
                                             std::vector<Conserved>& R, std::size_t n0, std::size_t n1) {
  const std::size_t n = 4 * n1;
  const double* f = flux.front().data();
  const double* d = dissipation.front().data();
  const double* t = time_term.front().data();
  double* r = R.front().data();
  FLUTTERLAB_IVDEP
  for (std::size_t k = 4 * n0; k < n; ++k) r[k] = f[k] - d[k] + t[k];
}

// A stage's point-implicit step: U = U(0) - factor R, the factor per node.
FLUTTERLAB_VECTOR_CLONES void stage_update(const std::vector<Conserved>& U0, const double* factor,
                                           const std::vector<Conserved>& R, std::vector<Conserved>& U,
                                           std::size_t n0, std::size_t n1) {
  FLUTTERLAB_IVDEP
  for (std::size_t n = n0; n < n1; ++n)
    for (int q = 0; q < 4; ++q) U[n][q] = U0[n][q] - factor[n] * R[n][q];
}

// Steady form, stage k over nodes [n0, n1): the local update dtau / V (R + s) before smoothing.
FLUTTERLAB_VECTOR_CLONES void steady_stage(const PseudoTimeProblem& p, PseudoTimeScratch& s, int k,
                                           std::size_t n0, std::size_t n1) {
  const std::vector<Conserved>* forcing = p.source;
  if (k == 0)
    for (std::size_t n = n0; n < n1; ++n) s.dt_local[n] = p.cfl / s.res.spectral_radius[n];  // dtau / V
  const std::vector<Conserved>& D = stage_dissipation(p, k, s, n0, n1);
  for (std::size_t n = n0; n < n1; ++n)
    for (int q = 0; q < 4; ++q) s.R[n][q] = s.res.flux[n][q] - D[n][q] + (forcing ? (*forcing)[n][q] : 0.0);
  if (k == 0) squares(s.R, *p.V, s.square, n0, n1);
  for (std::size_t n = n0; n < n1; ++n)
    for (int q = 0; q < 4; ++q) s.R[n][q] *= s.dt_local[n];
}

FLUTTERLAB_VECTOR_CLONES void steady_update(std::vector<Conserved>& U, const PseudoTimeScratch& s, double a,
                                            std::size_t n0, std::size_t n1) {
  for (std::size_t n = n0; n < n1; ++n)
    for (int q = 0; q < 4; ++q) U[n][q] = s.U0[n][q] - a * s.R[n][q];
}

void copy_nodes(const std::vector<Conserved>& from, std::vector<Conserved>& to, std::size_t n0,
                std::size_t n1) {
  std::copy(from.begin() + static_cast<std::ptrdiff_t>(n0), from.begin() + static_cast<std::ptrdiff_t>(n1),
            to.begin() + static_cast<std::ptrdiff_t>(n0));
}

// Rows [j0, j1) of a level as its nodes [n0, n1).
struct RowNodes {
  std::size_t ni;
  std::size_t operator()(int j) const { return static_cast<std::size_t>(j) * ni; }
};

// The left-hand side R(U) + c_new V U / dt + s of nodes [n0, n1), from the residual's arrays; one
// loop per combination of terms (Time: the physical-time term, Source: s), so the loop has no branch.
template <bool Time, bool Source>
FLUTTERLAB_VECTOR_CLONES void left_hand_side_of(const Conserved* U, const double* V, const Conserved* flux,
                                                const Conserved* dissipation, const Conserved* source,
                                                double c_new, double dt, Conserved* R, std::size_t n0,
                                                std::size_t n1) {
  FLUTTERLAB_IVDEP
  for (std::size_t n = n0; n < n1; ++n) {
    const double w = Time ? c_new * V[n] / dt : 0.0;
    for (int q = 0; q < 4; ++q) {
      double r = flux[n][q] - dissipation[n][q];
      if constexpr (Time) r += w * U[n][q];
      if constexpr (Source) r += source[n][q];
      R[n][q] = r;
    }
  }
}

void left_hand_side(const std::vector<Conserved>& U, const PseudoTimeProblem& p, const Residual& res,
                    std::vector<Conserved>& R, std::size_t n0, std::size_t n1) {
  const Conserved* source = p.source ? p.source->data() : nullptr;
  const double c_new = p.time.c_new, dt = p.time.dt;
  auto run = [&](auto f) {
    f(U.data(), p.V->data(), res.flux.data(), res.dissipation.data(), source, c_new, dt, R.data(), n0, n1);
  };
  if (p.time.active())
    source ? run(left_hand_side_of<true, true>) : run(left_hand_side_of<true, false>);
  else
    source ? run(left_hand_side_of<false, true>) : run(left_hand_side_of<false, false>);
}

// Where a step's caller wants the left-hand side at the step's result (pseudo_time_step_and_residual);
// R null: nowhere.
struct ResidualAfter {
  Residual* res = nullptr;
  std::vector<Conserved>* R = nullptr;
};

// pseudo_time_residual with `before` (may be null) ahead of each chunk's rows and `after` (may be
// null) once the chunk's rows of R are done.
void residual_with(const std::vector<Conserved>& U, const PseudoTimeProblem& p, Residual& res,
                   std::vector<Conserved>& R, const ChunkFunction* before, const ChunkFunction* after) {
  R.resize(U.size());
  const RowNodes nodes{static_cast<std::size_t>(p.residual->mesh().ni())};
  auto rows = [&](int chunk, int j0, int j1) {
    left_hand_side(U, p, res, R, nodes(j0), nodes(j1));
    if (after) (*after)(chunk, j0, j1);
  };
  const ChunkFunction a(rows);
  p.residual->evaluate(U, *p.geometry, true, res, true, {before, &a});
}

// The stage loops of both forms, fused into the residuals' row passes: stage k's residual runs
// with the update of stage k - 1 (stage 0: `start`) ahead of its rows and the stage's own
// node work (`stage`, then the rings of the smoothing) after them; the smoothing's rays, which
// need every row, run after the residual; the last stage's update runs alone, or ahead of the
// rows of the residual the caller asked for. Per node, the serial order of every operation.
template <class Start, class Stage, class Update>
void stages(std::vector<Conserved>& U, const PseudoTimeProblem& p, PseudoTimeScratch& s, Start&& start,
            Stage&& stage, Update&& update, const ResidualAfter& then) {
  const RowNodes nodes{static_cast<std::size_t>(p.residual->mesh().ni())};
  for (int k = 0; k < RungeKutta5::n_stages; ++k) {
    auto before = [&](int, int j0, int j1) {
      if (k == 0)
        start(nodes(j0), nodes(j1));
      else
        update(k - 1, nodes(j0), nodes(j1));
    };
    auto after = [&](int, int j0, int j1) {
      stage(k, nodes(j0), nodes(j1));
      if (p.smoothing) p.smoothing->smooth_rings(s.R, j0, j1);
    };
    const ChunkFunction b(before), a(after);
    p.residual->evaluate(U, *p.geometry, dissipation_at(p, k), s.res, k == 0, {&b, &a});
    if (p.smoothing) p.smoothing->smooth_rays(s.R, p.residual->parallel());
  }
  auto last = [&](int, int j0, int j1) { update(RungeKutta5::n_stages - 1, nodes(j0), nodes(j1)); };
  if (then.R) {
    const ChunkFunction f(last);
    residual_with(U, p, *then.res, *then.R, &f, nullptr);
  } else {
    const mesh::OMesh& m = p.residual->mesh();
    for_rows(p.residual->parallel(), m.nj(), m.ni(), last);
  }
}

// Steady form: the smoothed local update dtau / V (R(U(k-1)) + s).
double steady_step(std::vector<Conserved>& U, const PseudoTimeProblem& p, PseudoTimeScratch& s,
                   const ResidualAfter& then) {
  const std::size_t nn = U.size();
  s.U0.resize(nn);
  s.R.resize(nn);
  s.dt_local.resize(nn);
  s.square.resize(nn);
  if (p.hybrid) s.D.resize(nn);
  stages(
      U, p, s, [&](std::size_t n0, std::size_t n1) { copy_nodes(U, s.U0, n0, n1); },
      [&](int k, std::size_t n0, std::size_t n1) { steady_stage(p, s, k, n0, n1); },
      [&](int k, std::size_t n0, std::size_t n1) { steady_update(U, s, RungeKutta5::alpha[k], n0, n1); },
      then);
  return rms_of_squares(s.square);
}

// Dual time over nodes [n0, n1): the physical-time term at U(0) and the known part (Source: s).
template <bool Source>
FLUTTERLAB_VECTOR_CLONES void dual_time_term_of(const double* V, const Conserved* U0, const Conserved* source,
                                                double c_new, double dt, Conserved* T, std::size_t n0,
                                                std::size_t n1) {
  FLUTTERLAB_IVDEP
  for (std::size_t n = n0; n < n1; ++n) {
    const double w = c_new * V[n] / dt;
    for (int q = 0; q < 4; ++q) T[n][q] = Source ? w * U0[n][q] + source[n][q] : w * U0[n][q];
  }
}

void dual_time_term(const PseudoTimeProblem& p, PseudoTimeScratch& s, std::size_t n0, std::size_t n1) {
  if (p.source)
    dual_time_term_of<true>(p.V->data(), s.U0.data(), p.source->data(), p.time.c_new, p.time.dt, s.T.data(),
                            n0, n1);
  else
    dual_time_term_of<false>(p.V->data(), s.U0.data(), nullptr, p.time.c_new, p.time.dt, s.T.data(), n0, n1);
}

// Dual time, stage k over nodes [n0, n1): at the first stage the point-implicit factors dtau* / V
// of every stage, then the stage's residual.
FLUTTERLAB_VECTOR_CLONES void dual_time_stage(const PseudoTimeProblem& p, PseudoTimeScratch& s, int k,
                                              std::size_t n0, std::size_t n1) {
  const std::vector<double>& V = *p.V;
  const std::size_t nn = V.size();
  const double c_new = p.time.c_new, dt = p.time.dt;
  if (k == 0) {
    for (std::size_t n = n0; n < n1; ++n) s.dt_local[n] = p.cfl * V[n] / s.res.spectral_radius[n];
    for (int kk = 0; kk < RungeKutta5::n_stages; ++kk) {
      const double a = RungeKutta5::alpha[kk];
      double* f = s.stage_factor.data() + kk * nn;
      for (std::size_t n = n0; n < n1; ++n)
        f[n] = a * s.dt_local[n] / (V[n] * (1.0 + c_new * a * s.dt_local[n] / dt));
    }
  }
  stage_residual(s.res.flux, stage_dissipation(p, k, s, n0, n1), s.T, s.R, n0, n1);
  if (k == 0) squares(s.R, V, s.square, n0, n1);
  if (p.smooth_update) {  // the local update alpha_k dtau* / V L, smoothed after this
    const double* f = s.stage_factor.data() + k * nn;
    for (std::size_t n = n0; n < n1; ++n)
      for (int q = 0; q < 4; ++q) s.R[n][q] *= f[n];
  }
}

// Dual-time form: the physical-time term at U(0), point-implicit in every stage.
double dual_time_step(std::vector<Conserved>& U, const PseudoTimeProblem& p, PseudoTimeScratch& s,
                      const ResidualAfter& then) {
  const std::size_t nn = U.size();
  s.U0.resize(nn);
  s.R.resize(nn);
  s.dt_local.resize(nn);
  s.T.resize(nn);
  s.square.resize(nn);
  s.stage_factor.resize(RungeKutta5::n_stages * nn);
  if (p.hybrid) s.D.resize(nn);
  stages(
      U, p, s,
      [&](std::size_t n0, std::size_t n1) {
        copy_nodes(U, s.U0, n0, n1);
        dual_time_term(p, s, n0, n1);
      },
      [&](int k, std::size_t n0, std::size_t n1) { dual_time_stage(p, s, k, n0, n1); },
      [&](int k, std::size_t n0, std::size_t n1) {
        if (p.smooth_update)
          steady_update(U, s, 1.0, n0, n1);  // R is already the smoothed update (dual_time_stage)
        else
          stage_update(s.U0, s.stage_factor.data() + k * nn, s.R, U, n0, n1);
      },
      then);
  return rms_of_squares(s.square);
}

}  // namespace

double rms_density(const std::vector<Conserved>& R, const std::vector<double>& V) {
  double s = 0.0;
  for (std::size_t n = 0; n < R.size(); ++n) s += (R[n][0] / V[n]) * (R[n][0] / V[n]);
  return std::sqrt(s / static_cast<double>(R.size()));
}

double pseudo_time_step(std::vector<Conserved>& U, const PseudoTimeProblem& p, PseudoTimeScratch& s) {
  return p.time.active() ? dual_time_step(U, p, s, {}) : steady_step(U, p, s, {});
}

double pseudo_time_step_and_residual(std::vector<Conserved>& U, const PseudoTimeProblem& p,
                                     PseudoTimeScratch& s, Residual& res, std::vector<Conserved>& R) {
  const ResidualAfter then{&res, &R};
  return p.time.active() ? dual_time_step(U, p, s, then) : steady_step(U, p, s, then);
}

void pseudo_time_residual(const std::vector<Conserved>& U, const PseudoTimeProblem& p, Residual& res,
                          std::vector<Conserved>& R, const EulerResidual::RowWork& fused) {
  residual_with(U, p, res, R, fused.before, fused.after);
}

}  // namespace flutterlab::flow
