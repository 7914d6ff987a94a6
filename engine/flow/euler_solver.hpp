#pragma once
// EulerSolver: the 2-D Euler flow about a moving section, owning the mesh, its metrics and the
// flow state. It is the one object the simulation layer drives, for steady runs, prescribed motion
// and (through the callbacks) aeroelastic coupling.
//
// Units: the flow's own (docs/design.md 2): lengths in chords, time t in c / a_inf. The structure's
// tau = omega_alpha t with omega_alpha = 2 M / Ubar in these units, so dt = dtau Ubar / (2 M).
// Angles in radians.
//
// How a coupled integrator drives it
// ----------------------------------
//  1. EulerSolver flow(airfoil, mesh_options, options); flow.set_pose(initial pose) (the mesh must
//     not jump at the first step: its velocity comes from positions); flow.solve_steady(...) for
//     the start (or flow.state() = a saved state, or copy_flow_from(another solver)).
//  2. Explicit (the paper's scheme): flow.step_explicit(dt, on_stage). At each of the five stages
//     k = 1..5 the solver calls on_stage(StageInfo{k, alpha_k, t_stage, loads}) where `loads` are the
//     loads of the previous stage's flow on the previous stage's mesh (stage 1: the start of the
//     step). The callback advances the structure by the same stage,
//         q(k) = q(0) + alpha_k dt f(q(k-1), loads(k-1)),
//     and returns the pose of q(k); the solver moves the mesh to it and does its own stage. So flow
//     and structure are one Runge-Kutta integration of the coupled system (paper Eqs. 8-9).
//  3. Dual time (BDF2): flow.step_dual_time(dt, n_sub, on_subiteration). Before every pseudo-time
//     iteration the solver calls on_subiteration(SubiterationInfo{s, t_new, loads, origin}) with the
//     loads of the current iterate of the new time level and what that iterate is (`origin`: the
//     step's start, U_n or 2 U_n - U_n-1, or iterated at the last pose returned); the callback
//     solves the structure's BDF2 (or other implicit) step with them and returns the new pose.
//     Structure and flow are thus strongly coupled within the time step.
//  4. flow.loads(), flow.surface(), flow.time(), flow.pose() between steps. loads().cm_ea is about
//     SolverOptions::pitch_axis_x (set it to the elastic axis, x/c = (1 + a_h) / 2), ch about the
//     hinge (SolverOptions::hinge_x = (1 + c_beta) / 2); all coefficients per q_inf c (c^2).
//     explicit_time_step() is the stable global step; the dual-time step is the caller's choice.
// The mesh velocity is taken from successive mesh positions (geometric conservation law), not from
// the pose rates; a uniform flow stays uniform on the moving mesh to round-off.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/progress.hpp"
#include "engine/flow/euler_residual.hpp"
#include "engine/flow/ideal_gas.hpp"
#include "engine/flow/multigrid.hpp"
#include "engine/flow/pseudo_time.hpp"
#include "engine/flow/residual_smoothing.hpp"
#include "engine/flow/surface_loads.hpp"
#include "engine/geometry/airfoil.hpp"
#include "engine/mesh/deformation.hpp"
#include "engine/mesh/dual_metrics.hpp"
#include "engine/mesh/o_mesh.hpp"

namespace flutterlab::flow {

using mesh::SectionPose;

struct SolverOptions {
  Freestream freestream;
  double k2 = 0.5, k4 = 1.0 / 32.0;  // JST coefficients
  // Steady and pseudo-time: dtau = cfl V / sum of face spectral radii; 0: default_cfl_multigrid
  // with coarse levels, else default_cfl_single_grid (multigrid_options.hpp).
  double cfl = 0.0;
  double cfl_explicit = 5.0;   // time-accurate explicit stepping (no smoothing)
  double pitch_axis_x = 0.25;  // x / c of the elastic (pitch) axis: mesh motion and Cm
  double hinge_x = 2.0;        // x / c of the flap hinge; >= 1: no flap
  InnerBoundary inner = InnerBoundary::wall;
  // Steady iterations: far-field state with the point vortex of the current lift (Thomas & Salas).
  // Unsteady steps keep the far-field state of the last steady iteration (the mean flow's).
  bool farfield_vortex = true;
  // Dual time: start the subiterations from 2 U_n - U_n-1 instead of U_n (the drop still measured
  // from U_n's residual; euler_dual_time.cpp). Off here; the case's numerics.subiteration_start
  // (default extrapolated) sets it (docs/engine.md, "Multigrid and dual-time convergence").
  bool dual_time_extrapolate = false;
  // Dual time: the order of the BDF in physical time, 2 or 3 (engine/core/bdf.hpp; the first steps
  // from a start take the orders their levels allow, 1 then 2). The case's numerics.time_order.
  int time_order = 2;
  // Steady iterations and the pseudo-time iterations of dual time: FAS multigrid (multigrid.hpp;
  // levels 1 = single grid).
  MultigridOptions multigrid;
  // Implicit residual smoothing's eps (residual_smoothing.hpp); below 0: epsilon_for(cfl).
  double smoothing_epsilon = -1.0;
  // The executor the residual, the smoothing and the updates split over grid rows on (the
  // caller's, e.g. the server's thread pool; not owned, must outlive the solver); nullptr: serial.
  // Any executor gives the same bits (engine/core/parallel_rows.hpp).
  ParallelRows* parallel = nullptr;
};

struct SteadyControls {
  // The Courant number rises linearly from min(cfl, cfl_start) to cfl over the first
  // cfl_ramp_iterations (the start from uniform flow is the strongest transient).
  double cfl_start = 6.0;
  int cfl_ramp_iterations = 0;
  int max_iterations = 5000;
  double residual_drop_orders = 8.0;
  int report_every = 50;
};

/// The Courant-number ramps solve_steady tries, one after another, when a steady solve without a
/// ramp diverges (docs/engine.md, "A steady solve that diverges").
struct SteadyRestart {
  double cfl_start;
  int ramp_iterations;
  int coarse_levels;  // the multigrid's coarse levels used, at most (-1: all)
  double cfl;         // the Courant number ramped to (0: the solver's, numerics.cfl)
};
inline constexpr SteadyRestart steady_restarts[] = {
    {2.0, 20, -1, 0.0}, {1.0, 50, -1, 0.0}, {1.0, 50, 1, 0.0}, {1.0, 50, 0, default_cfl_single_grid}};

/// The attempt in words: "from 2 over 20 iterations", "... on 2 grid levels", "... on the fine grid
/// alone, to 6" (the notes and the error of a steady solve that diverged).
std::string steady_restart_text(const SteadyRestart& restart);

struct SteadyResult {
  int iterations = 0;                 // iterations (multigrid: cycles)
  int growing = 0;                    // iterations after which the residual was larger than before
  double residual_drop_orders = 0.0;  // log10(first / last) of the RMS density residual
  bool converged = false;
  std::vector<std::pair<int, double>> history;  // (iteration, RMS density residual)
  // Restarts after a divergence (solve_steady): how many, the iteration the first attempt diverged
  // in, and the attempt that converged. history and the counts above are its own.
  int restarts = 0;
  int diverged_at_iteration = 0;
  SteadyRestart restart{};
  int restart_levels = 0;  // grid levels of the converging attempt, the fine one included
};

struct StageInfo {
  int stage;                  // 1..5
  double alpha;               // alpha_k
  double t_stage;             // t_n + alpha_k dt
  const SectionLoads& loads;  // of the previous stage
};
using StageCallback = std::function<SectionPose(const StageInfo&)>;

/// What the current iterate of a dual-time step is, so that the structure knows which pose its
/// loads belong to: the result of pseudo-time iterations at the pose last returned, the flow at t_n
/// (a step's start from U_n, or a start again from it), or the extrapolation 2 U_n - U_n-1.
enum class IterateOrigin { iterated, previous_level, extrapolation };

struct SubiterationInfo {
  int subiteration;           // 0..n-1
  double t_new;               // t_n + dt
  const SectionLoads& loads;  // of the current iterate
  IterateOrigin origin = IterateOrigin::iterated;
};
using SubiterationCallback = std::function<SectionPose(const SubiterationInfo&)>;

/// The inner (pseudo-time) iterations of a dual-time step: until the density residual fell by
/// drop_orders from the step's first iteration, at most max_iterations (drop_orders 0: always
/// max_iterations, the fixed count).
struct InnerIterations {
  int max_iterations = 30;
  double drop_orders = 0.0;
  double residual_floor = 0.0;  // > 0: also stop once the RMS density residual is at or below this
};
/// How far a dual-time step's inner iterations went.
struct InnerConvergence {
  int iterations = 0;
  double drop_orders =
      0.0;  // log10(first / last) of the RMS density residual (last: at the last iteration's start)
  bool reached = false;  // drop_orders >= the target or the residual at the floor (always true without one)
  double first_residual = 0.0;      // RMS density residual at the first iteration's start (of U_n)
  bool extrapolated_start = false;  // the iterations started from 2 U_n - U_n-1 (and kept it)
};

/// A flow to start from: the state, the pose it is on and the far-field states of its steady
/// iterations (EulerSolver::snapshot / restore; same mesh and options).
struct FlowSnapshot {
  SectionPose pose;
  std::vector<Conserved> U;
  std::vector<Conserved> farfield_states;
};

/// A lower bound of EulerSolver::explicit_time_step() on the mesh at node positions x, for any flow
/// whose total enthalpy is the freestream's (a steady Euler flow's, shocks included, to the
/// discretisation error), without solving it. The step is min over nodes of cfl_explicit V_n /
/// lambda_n, lambda_n = sum over the node's dual faces of |u.n - w| + c |n| <= (q + c)_max sum |n|
/// (faces at rest); with c^2 + (gamma - 1)/2 q^2 = 1 + (gamma - 1)/2 M^2 (in a_inf^2) the largest
/// q + c is sqrt((gamma + 1)/(gamma - 1) (1 + (gamma - 1)/2 M^2)): 2.62 at M 0.85, where the
/// freestream's is 1.85. How far below the real step the bound lies depends on the flow at the
/// node that limits the step (tests/engine/runs/work_estimate_test.cpp measures it).
double explicit_time_step_lower_bound(const mesh::OMesh& mesh, const std::vector<Vec2>& x,
                                      double cfl_explicit, double mach);
/// The largest q + c (in a_inf) of a flow with the freestream's total enthalpy at Mach `mach`.
double largest_wave_speed(double mach);

class EulerSolver {
 public:
  EulerSolver(const geometry::Airfoil& airfoil, const mesh::OMeshOptions& mesh_options,
              const SolverOptions& options);
  EulerSolver(const EulerSolver&) = delete;  // holds pointers into itself
  EulerSolver& operator=(const EulerSolver&) = delete;
  /// Takes over the flow, pose, time and far-field state of a solver on the same mesh (restarts).
  void copy_flow_from(const EulerSolver& other);
  /// The flow, pose and far-field state, to restore later into this or another solver with the same
  /// mesh and options (e.g. one steady start shared by the trials of a flutter search).
  FlowSnapshot snapshot() const { return {pose_, U_, residual_.farfield_states()}; }
  /// Back to a snapshot's flow and pose (forgets the dual-time history; time is unchanged).
  void restore(const FlowSnapshot& s);

  // --- state ---
  void set_uniform_flow();  // freestream everywhere (the start)
  const std::vector<Conserved>& state() const { return U_; }
  std::vector<Conserved>& state() { return U_; }
  double time() const { return t_; }
  const SectionPose& pose() const { return pose_; }
  const mesh::OMesh& mesh() const { return mesh_; }
  const std::vector<Vec2>& positions() const { return x_; }
  const SolverOptions& options() const { return options_; }  // cfl resolved
  /// Grid levels in use, the fine one included (fewer than asked where the mesh is too small).
  int multigrid_levels() const { return 1 + static_cast<int>(coarse_.size()); }
  /// The BDF order the next dual-time step takes: 1 after a start, then up to
  /// SolverOptions::time_order as the earlier levels accumulate (a coupled structure matches it).
  int next_dual_time_order() const { return history_ + 1; }

  /// Moves the mesh to `pose` without time passing (before a steady solve or a run's start).
  void set_pose(const SectionPose& pose);

  // --- steady ---
  /// Steady iterations from the current flow until controls' drop or max_iterations. A solve
  /// without a Courant-number ramp (controls.cfl_ramp_iterations 0) that diverges starts again from
  /// the same flow with each ramp of steady_restarts in turn; the result says so (restarts). Throws
  /// DivergenceError when every attempt diverges.
  SteadyResult solve_steady(const SteadyControls& controls, const RunControl& control);
  /// One steady iteration (local time steps, residual smoothing); returns the RMS density residual.
  double steady_iteration();

  // --- unsteady ---
  /// Largest stable explicit time step of the current state (global, cfl_explicit).
  double explicit_time_step() const;
  void step_explicit(double dt, const StageCallback& on_stage);
  InnerConvergence step_dual_time(double dt, const InnerIterations& inner,
                                  const SubiterationCallback& on_subiteration);
  /// The loads after the first pseudo-time sub-iteration of a dual-time step of `dt` toward `pose`,
  /// without taking the step (the state is left as it was). Differences of these for perturbed poses
  /// are the flow's per-sub-iteration load response, which a coupled sub-iteration must predict.
  SectionLoads trial_subiteration(double dt, const SectionPose& pose);

  // --- results ---
  SectionLoads loads() const;
  std::vector<SurfacePoint> surface() const;

  /// Throws DivergenceError naming node, position and `when` (and `where_it_began`, if given) if
  /// the state has NaN or p, rho <= 0.
  void check_state(const std::string& when, const std::string& where_it_began = {}) const;
  /// Whether some node's state has NaN or p, rho <= 0 (what check_state throws on).
  bool has_unphysical_node() const;

 private:
  /// f(n0, n1) over the fine mesh's nodes, split by grid rows on options().parallel.
  template <class F>
  void for_nodes(F&& f) const;
  struct DualTimeLevel {
    std::vector<Vec2> x_n, x_new;
    std::vector<double> V_n, V_new;
    std::vector<Conserved> U_n;
    SectionPose pose;
    std::string first_unphysical;  // where the iterations first left a node unphysical (empty: nowhere)
  };
  /// The sub-iterations of a dual-time step on U_ (the rest of the state unchanged); `level` gets
  /// the old level and the new mesh. `predict`: start from the extrapolation 2 U_n - U_n-1 when
  /// SolverOptions::dual_time_extrapolate asks for it.
  InnerConvergence dual_time_subiterations(double dt, const InnerIterations& inner,
                                           const SubiterationCallback& on_sub, DualTimeLevel& level,
                                           bool predict);
  /// The unphysical nodes (check_state's text) of the state on node positions x; empty if none.
  std::string unphysical_nodes_text(const std::vector<Vec2>& x) const;
  SectionLoads loads_of(const std::vector<Conserved>& U, const std::vector<Vec2>& x,
                        const SectionPose& pose) const;
  void update_farfield_vortex();
  PseudoTimeProblem steady_problem() const;
  SteadyResult iterate_steady(const SteadyControls& controls, const RunControl& control);
  int steady_iterations_done_ = 0;      // of the steady attempt running or last run
  int steady_coarse_levels_ = -1;       // coarse levels a steady iteration uses (-1: all)
  double steady_cfl_limit_ = 0.0;       // the steady Courant number after its ramp (0: options_.cfl)
  double steady_progress_floor_ = 0.0;  // the fraction a steady solve's attempts have reported
  double steady_cfl_ = 0.0;             // the steady iterations' Courant number now (0: options_.cfl)
  // Dual time smooths each level's local update, not its left-hand side, on a mesh with the
  // trailing edge's fan (PseudoTimeProblem::smooth_update); elsewhere the form every calibration
  // was made with.
  bool smooth_dual_time_update_ = false;

  geometry::Airfoil airfoil_;
  mesh::OMesh mesh_;
  mesh::EdgeTopology topo_;
  SolverOptions options_;
  mesh::MeshDeformer deformer_;
  EulerResidual residual_;
  ResidualSmoothing smoothing_;
  CoarseLevels coarse_;

  SectionPose pose_;
  double t_ = 0.0;
  std::vector<Vec2> x_;                 // current node positions
  std::vector<double> V_;               // current dual areas
  mesh::FaceGeometry static_geometry_;  // at x_, no motion (steady)
  std::vector<Conserved> U_;
  // Dual time: how many earlier levels the next step's BDF has (0 after a start, at most 2).
  int history_ = 0;
  // The last dual-time step's inner iterations reached their target (else the next does not extrapolate).
  bool previous_step_reached_ = true;
  // Dual time: the faces and areas of the mesh position before the last one (their arrays reused).
  mesh::MovingFaces moving_;
  std::vector<Vec2> x_prev_, x_prev2_;  // the levels n-1 and (BDF3) n-2
  std::vector<double> V_prev_, V_prev2_;
  std::vector<Conserved> U_prev_, U_prev2_;
  // Scratch
  Residual res_;
  PseudoTimeScratch scratch_;
  std::vector<Conserved> L_;  // the fine level's left-hand side, for the coarse levels
};

template <class F>
void EulerSolver::for_nodes(F&& f) const {
  const std::size_t ni = static_cast<std::size_t>(mesh_.ni());
  for_rows(options_.parallel, mesh_.nj(), mesh_.ni(), [&](int, int j0, int j1) {
    f(static_cast<std::size_t>(j0) * ni, static_cast<std::size_t>(j1) * ni);
  });
}

}  // namespace flutterlab::flow
