#pragma once
// One pseudo-time step of the five-stage scheme (runge_kutta5.hpp) with local time steps, on any
// grid level, for steady runs and for the inner iterations of dual time. The equation it marches
// to its steady state, per node i of a level,
//   V_i dU_i/dtau + R_i(U) + c_new V_i U_i / dt + s_i = 0,
// R = flux balance - dissipation (euler_residual.hpp). Steady runs: no physical-time term
// (c_new = 0). Dual time (BDF2): c_new = 3/2 (BDF1: 1) and s the known part of the physical-time
// term, (-2 V_n U_n + 1/2 V_n-1 U_n-1) / dt. On a coarse multigrid level s is the FAS forcing
// term P (multigrid.hpp), which holds the fine level's known part.
//
// Local steps dtau_i = cfl V_i / lambda_i (lambda: the sum of the node's face spectral radii, at
// the first stage). The two forms, kept as the solver has always computed them:
//  - steady (c_new = 0): U(k) = U(0) - alpha_k S[dtau / V (R(U(k-1)) + s)], the smoothing S
//    (residual_smoothing.hpp) applied to the local update (the local steps vary strongly);
//  - dual time: U(k) = U(0) - alpha_k dtau* / V S[R(U(k-1)) + c_new V U(0) / dt + s],
//    dtau* = dtau / (1 + c_new alpha_k dtau / dt): the physical-time term point-implicit, so the
//    stage stays stable when dtau exceeds dt; or, with `smooth_update`, the local update smoothed
//    as in the steady form, U(k) = U(0) - S[alpha_k dtau* / V (R(U(k-1)) + c_new V U(0) / dt + s)].
//    The same fixed point (S is invertible). Smoothing L itself mixes neighbours' flux balances,
//    which scale with their areas: where those change by orders of magnitude from node to node (the
//    trailing edge's fan, mesh.trailing_edge_fan_chords), a large cell's balance lands on a small
//    cell. With the fan's stronger smoothing (multigrid_options.hpp) that costs cycles only on long
//    fans (coarse mesh, fan 0.2: 25 cycles a step against under 21 with the update smoothed;
//    docs/engine.md, "Grid convergence against Vassberg & Jameson (2010)").
// Every loop splits over grid rows on the residual's executor (EulerResidual::parallel), node by
// node as the serial loop computes them; the RMS is summed after the loop in node order. A stage's
// node work (the update before it, its local steps and residual, the smoothing's rings) runs inside
// the residual's three passes over the rows (EulerResidual::RowWork), so a stage takes four
// parallel regions (the three passes and the smoothing's rays) instead of seven.
#include <vector>

#include "engine/flow/euler_residual.hpp"
#include "engine/flow/ideal_gas.hpp"
#include "engine/flow/residual_smoothing.hpp"
#include "engine/mesh/dual_metrics.hpp"

namespace flutterlab::flow {

/// The physical-time term of dual time: c_new V U / dt (c_new = 0: a steady problem).
struct PhysicalTimeTerm {
  double c_new = 0.0;
  double dt = 1.0;
  bool active() const { return c_new != 0.0; }
};

/// A level's pseudo-time problem (pointers to what the level owns; none is copied).
struct PseudoTimeProblem {
  const EulerResidual* residual = nullptr;
  const mesh::FaceGeometry* geometry = nullptr;
  const std::vector<double>* V = nullptr;          // dual areas (dual time: at the new level)
  const ResidualSmoothing* smoothing = nullptr;    // nullptr: none
  const std::vector<Conserved>* source = nullptr;  // s (nullptr: zero)
  PhysicalTimeTerm time;
  double cfl = 6.0;
  bool hybrid = false;         // Jameson's hybrid dissipation stages (runge_kutta5.hpp), else the paper's
  bool smooth_update = false;  // dual time: smooth the local update, not the left-hand side (above)
};

/// Scratch arrays of one level, kept between steps (no allocation in the iterations).
struct PseudoTimeScratch {
  Residual res;
  std::vector<Conserved> U0, R, T, D;  // D: the hybrid scheme's blended dissipation
  std::vector<double> dt_local, stage_factor;
  std::vector<double> square;  // per node: (R_i[0] / V_i)^2, summed in node order for the RMS
};

/// The RMS over nodes of R_i[0] / V_i (the density residual per unit area).
double rms_density(const std::vector<Conserved>& R, const std::vector<double>& V);

/// One five-stage step of U; returns the RMS density residual of the first stage (of U on entry).
double pseudo_time_step(std::vector<Conserved>& U, const PseudoTimeProblem& p, PseudoTimeScratch& s);

/// The whole left-hand side at U, R(U) + c_new V U / dt + s (dissipation included), into R;
/// `res` is the residual's scratch. The caller's node-by-node work may be fused into its row
/// passes: `fused.before` ahead of a chunk's rows (it may write U's rows), `fused.after` once R's
/// rows are done (EulerResidual::RowWork).
void pseudo_time_residual(const std::vector<Conserved>& U, const PseudoTimeProblem& p, Residual& res,
                          std::vector<Conserved>& R, const EulerResidual::RowWork& fused = {});

/// pseudo_time_step, then pseudo_time_residual at the new U, the step's last update fused into
/// the residual's loops: the same bits as the two calls, in fewer parallel regions.
double pseudo_time_step_and_residual(std::vector<Conserved>& U, const PseudoTimeProblem& p,
                                     PseudoTimeScratch& s, Residual& res, std::vector<Conserved>& R);

}  // namespace flutterlab::flow
