#pragma once
// The multigrid's choices (multigrid.hpp), apart so the case document can name them.
namespace flutterlab::flow {

enum class MultigridCycle { v, w };

// With multigrid every level's residual smoothing takes eps = epsilon_for(cfl, 8.5)
// (residual_smoothing.hpp): 0.25 at cfl 12. The measurements behind it and the Courant numbers
// below: docs/engine.md, "Multigrid and dual-time convergence" (the table of choices).
inline constexpr double multigrid_smoothing_cfl = 8.5;
// On a mesh with the trailing edge's fan (mesh.trailing_edge_fan_chords) 7.5 instead: eps 0.39 at
// cfl 12. The fan's cells at the trailing edge are slivers whose two families of lines meet at
// the trailing edge's half angle (about 8 deg on the NACA 0012), where the sum of the directional
// spectral radii overstates the stable step; with 0.25 the W cycle stalls from 256 points around,
// the wall nodes beside the trailing edge in a growing sawtooth (docs/engine.md, "Grid
// convergence against Vassberg & Jameson (2010)").
inline constexpr double multigrid_smoothing_cfl_fan = 7.5;
// On meshes of more than 256 points around, eps at least 0.7 on every level. With the rule's 0.25
// the 4-level W cycle diverges there from the impulsive start, or stalls after a restart, a
// disturbance running upstream from the upper shock (docs/engine.md, "Meshes of 512 nodes around
// or more"). NACA 0012 M 0.80 a 1.25, cycles to 6 orders: 384 x 96 154 (0.7: 179); 512 x 128
// diverges at 0.25, stalls at 0.5, 254 at 0.7, 359 at 1.0; 768 x 192 stalls at 0.5, 482 at 0.7;
// 1,024 x 256 642 at 0.7 (with the fan 0.6 stalls).
inline constexpr int fine_mesh_smoothing_ni = 256;
inline constexpr double fine_mesh_smoothing_epsilon = 0.7;
// The Courant numbers of the steady and pseudo-time iterations when the case leaves numerics.cfl
// at 0: 12 with multigrid, 6 on the single grid (the scheme is stable unsmoothed to about 7; at 12
// with smoothing the single grid stalls in a limit cycle).
inline constexpr double default_cfl_multigrid = 12.0;
inline constexpr double default_cfl_single_grid = 6.0;

struct MultigridOptions {
  int levels = 1;  // grid levels, the fine one included (1: single grid)
  // Grid levels of the pseudo-time cycles of a dual-time step that starts from the extrapolation
  // 2 U_n - U_n-1, the fine one included, at most `levels` (0: `levels`); a step from U_n cycles on
  // `levels`. In dual time the physical-time term damps the smooth errors the coarsest levels are
  // for where the step resolves the motion (docs/engine.md, "The start and the levels of the
  // dual-time cycles"; the case's numerics.subiteration_multigrid_levels, default 2, sets it).
  int dual_time_levels = 0;
  MultigridCycle cycle = MultigridCycle::w;
  double cfl_coarse = 12.0;           // Courant number on the coarse levels (with residual smoothing)
  double k2_coarse = 0.25;            // constant 2nd-difference dissipation coefficient of the coarse levels
  double correction_smoothing = 0.0;  // eps of the implicit smoothing of a prolongated correction
  double smoothing_epsilon = -1.0;    // coarse levels' residual smoothing eps (below 0: from cfl_coarse)
  bool hybrid_smoother = true;        // every level's smoother: Jameson's hybrid scheme (runge_kutta5.hpp)
};

}  // namespace flutterlab::flow
