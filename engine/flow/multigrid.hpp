#pragma once
// Full-approximation-storage multigrid (Jameson 1983, "Solution of the Euler equations for two
// dimensional transonic flow by a multigrid method"; Jameson 1991 for dual time) on coarse levels
// of the O-mesh made of every other node around and outwards (mesh/o_mesh.hpp coarsen_o_mesh; the
// wall and far-field rings map onto themselves).
//
// A cycle on level l, whose pseudo-time problem (pseudo_time.hpp) has the left-hand side
// L_l(U) = R_l(U) + c_new V U / dt + s_l:
//   1. one five-stage step on level l;
//   2. the coarse problem: U_l+1 = the solution injected at coincident nodes, the forcing
//        P_l+1 = I (L_l(U_l)) - [R_l+1(U_l+1) + c_new V_l+1 U_l+1 / dt],
//      I the full-weighting restriction (the transpose of the bilinear interpolation, a sum, since
//      R is a flux balance, not a rate per area), and s_l+1 = P_l+1: at convergence of level l the
//      coarse level changes nothing;
//   3. the coarse problem by 1 (V cycle) or 2 (W cycle) cycles of level l+1 (the coarsest level:
//      its step only);
//   4. the correction U_l+1 - (U_l+1 as injected) interpolated bilinearly (in index space) to level
//      l, smoothed by the level's implicit residual smoothing, and added.
// The coarse levels carry their own dissipation (first order: a constant second-difference
// coefficient times the face spectral radius, robust through shocks where fourth differences on a
// coarse level stall), their own residual smoothing and Courant number, and the boundary
// conditions of the fine level (wall tangency through the flux; the far field's outside states,
// every 2^l-th of the fine level's).
#include <memory>
#include <vector>

#include "engine/flow/euler_residual.hpp"
#include "engine/flow/multigrid_options.hpp"
#include "engine/flow/pseudo_time.hpp"
#include "engine/mesh/dual_metrics.hpp"
#include "engine/mesh/o_mesh.hpp"

namespace flutterlab::flow {

class CoarseLevels {
 public:
  /// Up to options.levels - 1 coarse levels below `fine` (fewer where a level would have fewer
  /// than 16 nodes around or 5 rings). Their residual smoothing: options.smoothing_epsilon, or
  /// below 0 epsilon_for(cfl_coarse, multigrid_smoothing_cfl).
  CoarseLevels(const mesh::OMesh& fine, const MultigridOptions& options, InnerBoundary inner,
               const Freestream& freestream);
  CoarseLevels(const CoarseLevels&) = delete;
  CoarseLevels& operator=(const CoarseLevels&) = delete;

  std::size_t size() const { return levels_.size(); }
  /// The coarse levels of a dual-time step from the extrapolated start: options.dual_time_levels - 1
  /// (0: every one), at most size().
  std::size_t extrapolated_step_size() const;
  bool empty() const { return levels_.empty(); }
  int nodes_around(std::size_t l) const { return levels_[l]->mesh.ni(); }
  int rings(std::size_t l) const { return levels_[l]->mesh.nj(); }

  /// Steady geometry: the fine nodes at positions x (no motion).
  void set_positions(const std::vector<Vec2>& x_fine);
  /// Dual-time geometry of one physical step from fine positions x_n (x_prev: the level before,
  /// nullptr for BDF1; x_prev2 the one before that, nullptr below BDF3) over dt; then
  /// move_to(x_new) for each new position of the step: the BDF sweeps of `weights`
  /// (mesh::combine_bdf_sweeps), normals and areas at x_new.
  void begin_step(const std::vector<Vec2>* x_prev, const std::vector<Vec2>* x_prev2,
                  const std::vector<Vec2>& x_n, double dt, const BdfWeights& weights);
  void move_to(const std::vector<Vec2>& x_new);
  /// The executor the levels' loops split over grid rows on (nullptr: serial; not owned).
  void set_parallel(ParallelRows* parallel);
  /// Dual time: every level smooths its local update instead of its left-hand side
  /// (PseudoTimeProblem::smooth_update).
  void set_dual_time_update_smoothing(bool on) { smooth_dual_time_update_ = on; }

  /// The far field's outside states on every level from the fine level's (empty: freestream).
  void set_farfield_states(const std::vector<Conserved>& fine_states);

  /// The coarse-grid correction of the fine solution U_fine, given the fine level's left-hand
  /// side L_fine(U_fine) (pseudo_time_residual) and the physical-time term (steady: none), on the
  /// first `depth` coarse levels (at most size()).
  void correct(const std::vector<Conserved>& L_fine, std::vector<Conserved>& U_fine,
               const PhysicalTimeTerm& time, std::size_t depth);

 private:
  struct Transfer {
    int coarse[4];
    double weight[4];
    int count;
  };
  struct Level {
    mesh::OMesh mesh;
    mesh::EdgeTopology topo;
    std::unique_ptr<EulerResidual> residual;
    ResidualSmoothing smoothing;
    std::vector<int> node_of_finer;    // per node: the coincident node of the next finer level
    std::vector<int> finest_node;      // per node: the coincident node of the fine mesh
    std::vector<Transfer> from_finer;  // per node of the next finer level: its interpolation weights
    // The restriction as a gather: per node, the finer nodes and weights that add to it, in the
    // order of the finer nodes (the order the sums are taken in), CSR.
    std::vector<int> restrict_begin, restrict_finer;
    std::vector<double> restrict_weight;
    int finer_ni = 0, finer_nj = 0;
    std::vector<Vec2> x, x_n;  // positions (dual time: at the new level), at the old level
    std::vector<double> V;
    mesh::FaceGeometry g, sweep_prev, sweep_prev2;  // faces; the sweeps of the two steps before (BDF2, 3)
    mesh::MovingFaces moving;                       // dual time: the arrays g and V had before the last move
    int history = 0;                                // the sweeps of how many earlier steps the BDF uses
    std::vector<Conserved> U, U_start, P, L, correction, delta;  // delta: U - U_start
    PseudoTimeScratch scratch;
  };
  void cycle(std::size_t l, std::size_t depth, const std::vector<Conserved>& L_finer,
             std::vector<Conserved>& U_finer, const PhysicalTimeTerm& time);
  PseudoTimeProblem problem(Level& c, const PhysicalTimeTerm& time) const;

  MultigridOptions options_;
  ParallelRows* parallel_ = nullptr;
  bool smooth_dual_time_update_ = false;
  std::vector<std::unique_ptr<Level>> levels_;
  // Per level l: the smoothing of its corrections on the next finer mesh (0: the fine mesh).
  std::vector<ResidualSmoothing> correction_smoothers_;
  struct Step {
    double dt = 1.0;
    BdfWeights weights;
  } step_;
};

}  // namespace flutterlab::flow
