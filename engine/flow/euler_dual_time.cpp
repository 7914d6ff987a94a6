// EulerSolver, unsteady runs in dual time (docs/engine.md, "Multigrid and dual-time convergence").
// Dual time: BDF2 in physical time (BDF1 on the first step), or BDF3 (SolverOptions::time_order;
// BDF1, BDF2 on the first two), 5-stage pseudo-time iterations with local steps and smoothing; the
// physical-time term is treated point-implicitly in each stage (BDF2's weights shown; BDF3's in
// engine/core/bdf.hpp):
//   U(k) = U(0) - a dtau* / V [R(U(k-1)) + (3/2 V U(0) - 2 V_n U_n + 1/2 V_n-1 U_n-1) / dt],
//   dtau* = dtau / (1 + 3/2 a dtau / dt).
// Face sweeps: 3/2 s(n -> n+1) - 1/2 s(n-1 -> n) (BDF3: 11/6, -7/6 and 1/3 s(n-2 -> n-1)), each
// exact, so the scheme's GCL holds. The
// iterations start from U_n, or (SolverOptions::dual_time_extrapolate, unless the last step stopped
// short of its drop) from 2 U_n - U_n-1; either way the drop is measured from the left-hand side at
// U_n on the step's first mesh, so both stop at the same residual and the better start needs fewer
// iterations to reach it. The multigrid cycles of a step from the extrapolation use
// MultigridOptions::dual_time_levels levels, those of a step from U_n every level.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "engine/core/errors.hpp"
#include "engine/flow/euler_solver.hpp"

namespace flutterlab::flow {

InnerConvergence EulerSolver::step_dual_time(double dt, const InnerIterations& inner,
                                             const SubiterationCallback& on_sub) {
  DualTimeLevel level;
  const InnerConvergence convergence =
      dual_time_subiterations(dt, inner, on_sub, level, previous_step_reached_);
  previous_step_reached_ = convergence.reached;
  if (options_.time_order >= 3 && history_ >= 1) {  // BDF3 keeps the level before the last
    std::swap(x_prev2_, x_prev_);
    std::swap(V_prev2_, V_prev_);
    std::swap(U_prev2_, U_prev_);
  }
  x_prev_ = std::move(level.x_n);
  V_prev_ = std::move(level.V_n);
  U_prev_ = std::move(level.U_n);
  history_ = std::min(history_ + 1, options_.time_order >= 3 ? 2 : 1);
  x_ = std::move(level.x_new);
  V_ = std::move(level.V_new);
  pose_ = level.pose;
  t_ += dt;
  static_geometry_ = mesh::compute_face_geometry(mesh_, topo_, x_);
  check_state("at t = " + std::to_string(t_) + " c/a_inf (dual-time step)", level.first_unphysical);
  return convergence;
}

SectionLoads EulerSolver::trial_subiteration(double dt, const SectionPose& pose) {
  const std::vector<Conserved> U_saved = U_;
  DualTimeLevel level;
  dual_time_subiterations(
      dt, InnerIterations{1, 0.0}, [&](const SubiterationInfo&) { return pose; }, level, false);
  const SectionLoads loads = loads_of(U_, level.x_new, level.pose);
  U_ = U_saved;
  return loads;
}

InnerConvergence EulerSolver::dual_time_subiterations(double dt, const InnerIterations& inner,
                                                      const SubiterationCallback& on_sub,
                                                      DualTimeLevel& level, bool predict) {
  const std::size_t nn = U_.size();
  const bool bdf2 = history_ >= 1, bdf3 = history_ >= 2;
  const BdfWeights w = BdfWeights::of_order(history_ + 1);
  const double c_new = w.c_new, c_n = w.c_n, c_prev = w.c_prev, c_prev2 = w.c_prev2;
  level.x_n = x_;
  level.V_n = V_;
  level.U_n = U_;
  const std::vector<Vec2>& x_n = level.x_n;
  const std::vector<double>& V_n = level.V_n;
  const std::vector<Conserved>& U_n = level.U_n;
  // The known part of the physical-time term.
  std::vector<Conserved> S(nn);
  for_nodes([&](std::size_t n0, std::size_t n1) {
    if (bdf3)
      for (std::size_t n = n0; n < n1; ++n)
        for (int q = 0; q < 4; ++q)
          S[n][q] = (c_n * V_n[n] * U_n[n][q] + c_prev * V_prev_[n] * U_prev_[n][q] +
                     c_prev2 * V_prev2_[n] * U_prev2_[n][q]) /
                    dt;
    else
      for (std::size_t n = n0; n < n1; ++n)
        for (int q = 0; q < 4; ++q)
          S[n][q] = (c_n * V_n[n] * U_n[n][q] + (bdf2 ? c_prev * V_prev_[n] * U_prev_[n][q] : 0.0)) / dt;
  });
  mesh::FaceGeometry sweep_prev, sweep_prev2;
  if (bdf2) sweep_prev = mesh::compute_face_motion(mesh_, topo_, x_prev_, x_n, dt);
  if (bdf3) sweep_prev2 = mesh::compute_face_motion(mesh_, topo_, x_prev2_, x_prev_, dt);
  const bool multigrid = !coarse_.empty();
  if (multigrid) coarse_.begin_step(bdf2 ? &x_prev_ : nullptr, bdf3 ? &x_prev2_ : nullptr, x_n, dt, w);
  // Start the pseudo-time iterations from the linear extrapolation of the last two levels (after a
  // step at its cap short of the drop, U_n may be poor, and its extrapolation worse).
  bool extrapolate = bdf2 && predict && options_.dual_time_extrapolate;
  if (extrapolate)
    for (std::size_t n = 0; n < nn; ++n)
      for (int q = 0; q < 4; ++q) U_[n][q] = 2.0 * U_n[n][q] - U_prev_[n][q];

  SectionPose pose = pose_;
  std::vector<Vec2> x_new = x_;
  std::vector<double> V_new = V_;
  mesh::FaceGeometry g;
  bool have_geometry = false;
  PseudoTimeProblem fine;
  fine.residual = &residual_;
  fine.geometry = &g;
  fine.V = &V_new;
  fine.smoothing = &smoothing_;
  fine.source = &S;
  fine.time = {c_new, dt};
  fine.cfl = options_.cfl;
  fine.hybrid = !coarse_.empty() && options_.multigrid.hybrid_smoother;
  fine.smooth_update = smooth_dual_time_update_;
  InnerConvergence out;
  double first = 0.0, rms_least = std::numeric_limits<double>::infinity();
  bool at_floor = false;
  IterateOrigin origin = extrapolate ? IterateOrigin::extrapolation : IterateOrigin::previous_level;
  for (int s = 0; s < inner.max_iterations; ++s) {
    const SectionPose next = on_sub(SubiterationInfo{s, t_ + dt, loads_of(U_, x_new, pose), origin});
    origin = IterateOrigin::iterated;
    const bool moved = !mesh::same_position(next, pose);
    pose = next;
    if (!have_geometry || moved) {
      x_new = deformer_.positions(pose);
      // Into the scratch, then swapped in: the two sets of arrays take turns, nothing is allocated.
      mesh::compute_moving_faces(mesh_, topo_, x_n, x_new, dt, mesh::NormalsAt::end, moving_,
                                 options_.parallel);
      std::swap(V_new, moving_.areas);
      std::swap(g, moving_.faces);
      mesh::combine_bdf_sweeps(g, bdf2 ? &sweep_prev : nullptr, bdf3 ? &sweep_prev2 : nullptr, w);
      if (multigrid) coarse_.move_to(x_new);
      have_geometry = true;
    }
    if (s == 0 && extrapolate) {  // the reference of the drop: the residual of U_n
      pseudo_time_residual(U_n, fine, res_, L_);
      first = rms_density(L_, V_new);
    }
    // With multigrid, the step and the left-hand side at its result in one (fewer parallel
    // regions), except where the step may be thrown away.
    const bool trying_start = s == 0 && extrapolate;
    const double rms = multigrid && !trying_start
                           ? pseudo_time_step_and_residual(U_, fine, scratch_, res_, L_)
                           : pseudo_time_step(U_, fine, scratch_);
    if (trying_start && !(rms <= first)) {
      // The extrapolation is a worse start than U_n (a violent motion, or an error that alternates
      // from step to step, which it would amplify): this step starts again from U_n.
      U_ = U_n;
      extrapolate = false;
      origin = IterateOrigin::previous_level;
      out.iterations = 1;
      continue;
    }
    if (multigrid) {
      if (trying_start) pseudo_time_residual(U_, fine, res_, L_);
      // From the extrapolated start, the levels of MultigridOptions::dual_time_levels; from U_n, all.
      coarse_.correct(L_, U_, fine.time, extrapolate ? coarse_.extrapolated_step_size() : coarse_.size());
    }
    if (s == 0 && !extrapolate) first = rms;
    out.iterations = s + 1;
    // Where the iterations first left a node unphysical (looked for after the first iteration, a
    // pass over the nodes a step, and where the residual has grown tenfold past the step's least or
    // is not a number), for the error if the step fails: later, the coarse levels' corrections
    // spread it to every node. A residual that is not a number stays so: the iterations end.
    if (level.first_unphysical.empty() && (s == 0 || !(rms <= 10.0 * rms_least)) && has_unphysical_node())
      level.first_unphysical =
          "in its iteration " + std::to_string(s + 1) + ", at " + unphysical_nodes_text(x_new);
    rms_least = std::min(rms_least, rms);
    if (!std::isfinite(rms)) break;
    out.drop_orders = first > 0.0 && rms > 0.0 ? std::log10(first / rms) : 0.0;
    if (inner.drop_orders > 0.0 && s > 0 && out.drop_orders >= inner.drop_orders) break;
    at_floor = inner.residual_floor > 0.0 && s > 0 && rms <= inner.residual_floor;
    if (at_floor) break;
  }
  out.first_residual = first;
  out.extrapolated_start = extrapolate;
  out.reached = !(inner.drop_orders > 0.0) || out.drop_orders >= inner.drop_orders || at_floor;
  level.x_new = std::move(x_new);
  level.V_new = std::move(V_new);
  level.pose = pose;
  return out;
}

}  // namespace flutterlab::flow
