// The multigrid's FAS cycle (multigrid.hpp, steps 1-4): the coarse problem with its forcing term,
// V or W cycles down the levels, the smoothed prolongation of the corrections. The levels
// themselves are built in multigrid_levels.cpp.
#include "engine/flow/multigrid.hpp"

#include <algorithm>
#include <utility>

namespace flutterlab::flow {

PseudoTimeProblem CoarseLevels::problem(Level& c, const PhysicalTimeTerm& time) const {
  PseudoTimeProblem p;
  p.residual = c.residual.get();
  p.geometry = &c.g;
  p.V = &c.V;
  p.smoothing = &c.smoothing;
  p.time = time;
  p.cfl = options_.cfl_coarse;
  p.hybrid = options_.hybrid_smoother;
  p.smooth_update = smooth_dual_time_update_;
  return p;
}

void CoarseLevels::correct(const std::vector<Conserved>& L_fine, std::vector<Conserved>& U_fine,
                           const PhysicalTimeTerm& time, std::size_t depth) {
  depth = std::min(depth, levels_.size());
  if (depth > 0) cycle(0, depth, L_fine, U_fine, time);
}

std::size_t CoarseLevels::extrapolated_step_size() const {
  if (options_.dual_time_levels <= 0) return levels_.size();
  return std::min(levels_.size(), static_cast<std::size_t>(options_.dual_time_levels - 1));
}

namespace {
// f(n0, n1) over the nodes of a level of nj rows of ni nodes, split by rows on `parallel`.
template <class F>
void for_nodes(ParallelRows* parallel, int ni, int nj, F&& f) {
  const std::size_t row = static_cast<std::size_t>(ni);
  for_rows(parallel, nj, ni, [&](int, int j0, int j1) {
    f(static_cast<std::size_t>(j0) * row, static_cast<std::size_t>(j1) * row);
  });
}
}  // namespace

// Each loop below is node by node (the restriction gathers, in the finer nodes' order, what the
// serial code scattered), so it splits over rows with the serial bits.
void CoarseLevels::cycle(std::size_t l, std::size_t depth, const std::vector<Conserved>& L_finer,
                         std::vector<Conserved>& U_finer, const PhysicalTimeTerm& time) {
  Level& c = *levels_[l];
  const std::size_t nc = c.node_of_finer.size();
  const int nic = c.mesh.ni();
  c.U.resize(nc);
  c.U_start.resize(nc);
  c.P.resize(nc);
  // Injection, and the forcing: the restricted finer left-hand side (ahead of the level's rows in
  // its residual's passes) ...
  auto inject = [&](int, int j0, int j1) {
    const std::size_t k1 = static_cast<std::size_t>(j1) * static_cast<std::size_t>(nic);
    for (std::size_t k = static_cast<std::size_t>(j0) * static_cast<std::size_t>(nic); k < k1; ++k) {
      c.U[k] = U_finer[c.node_of_finer[k]];
      c.U_start[k] = c.U[k];
      Conserved& P = c.P[k];
      P = Conserved{0, 0, 0, 0};
      for (int e = c.restrict_begin[k]; e < c.restrict_begin[k + 1]; ++e) {
        const double w = c.restrict_weight[static_cast<std::size_t>(e)];
        const Conserved& Lf =
            L_finer[static_cast<std::size_t>(c.restrict_finer[static_cast<std::size_t>(e)])];
        for (int q = 0; q < 4; ++q) P[q] += w * Lf[q];
      }
    }
  };
  // ... minus this level's at the injected solution (after its rows).
  auto subtract = [&](int, int j0, int j1) {
    const std::size_t k1 = static_cast<std::size_t>(j1) * static_cast<std::size_t>(nic);
    for (std::size_t k = static_cast<std::size_t>(j0) * static_cast<std::size_t>(nic); k < k1; ++k)
      for (int q = 0; q < 4; ++q) c.P[k][q] -= c.L[k][q];
  };
  PseudoTimeProblem p = problem(c, time);
  const ChunkFunction before(inject), after(subtract);
  pseudo_time_residual(c.U, p, c.scratch.res, c.L, {&before, &after});
  p.source = &c.P;
  const int visits = options_.cycle == MultigridCycle::w ? 2 : 1;
  for (int v = 0; v < visits; ++v) {
    if (l + 1 < depth) {
      pseudo_time_step_and_residual(c.U, p, c.scratch, c.scratch.res, c.L);
      cycle(l + 1, depth, c.L, c.U, time);
    } else {
      pseudo_time_step(c.U, p, c.scratch);
    }
  }
  // The correction, interpolated to the finer level, smoothed there and added: the change of each
  // coarse node first, then per finer node the weighted sum of its coarse nodes' changes (without
  // smoothing, added to the finer solution in the same loop).
  c.delta.resize(nc);
  for_nodes(parallel_, nic, c.mesh.nj(), [&](std::size_t k0, std::size_t k1) {
    for (std::size_t k = k0; k < k1; ++k)
      for (int q = 0; q < 4; ++q) c.delta[k][q] = c.U[k][q] - c.U_start[k][q];
  });
  auto interpolated = [&](std::size_t f) {
    const Transfer& t = c.from_finer[f];
    Conserved d{0, 0, 0, 0};
    for (int m = 0; m < t.count; ++m)
      for (int q = 0; q < 4; ++q) d[q] += t.weight[m] * c.delta[t.coarse[m]][q];
    return d;
  };
  const ResidualSmoothing& smoothing = correction_smoothers_[l];
  if (smoothing.epsilon() <= 0.0) {
    for_nodes(parallel_, c.finer_ni, c.finer_nj, [&](std::size_t f0, std::size_t f1) {
      for (std::size_t f = f0; f < f1; ++f) {
        const Conserved d = interpolated(f);
        for (int q = 0; q < 4; ++q) U_finer[f][q] += d[q];
      }
    });
    return;
  }
  c.correction.resize(U_finer.size());
  for_nodes(parallel_, c.finer_ni, c.finer_nj, [&](std::size_t f0, std::size_t f1) {
    for (std::size_t f = f0; f < f1; ++f) c.correction[f] = interpolated(f);
  });
  smoothing.apply(c.correction, parallel_);
  for_nodes(parallel_, c.finer_ni, c.finer_nj, [&](std::size_t f0, std::size_t f1) {
    for (std::size_t f = f0; f < f1; ++f)
      for (int q = 0; q < 4; ++q) U_finer[f][q] += c.correction[f][q];
  });
}

}  // namespace flutterlab::flow
