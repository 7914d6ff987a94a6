#pragma once
// The Euler aerodynamic model: the 2-D Euler flow (engine/flow/euler_solver.hpp) about the typical
// section, advanced together with the section (paper, "Integration of the Aerodynamic and
// Structural Equations", Eqs. 8-9; docs/design.md 3.4).
//
// Time (docs/design.md 2): the flow's t is in c / a_inf, the structure's tau = omega_alpha t with
// omega_alpha = 2 M / Ubar (c / a_inf)^-1, so dt = dtau Ubar / (2 M) (one tbar = pi Ubar / M).
// Geometry: the mesh pitches about the elastic axis x / c = (1 + a_h) / 2, the flap about the hinge
// x / c = (1 + c_beta) / 2; Cm is about the elastic axis, Ch about the hinge (before delta_n).
//
// Schemes (numerics.scheme):
//  explicit   the structure x = (q, q') advanced by the same five Runge-Kutta stages as the flow,
//             x(k) = x(0) + alpha_k dtau f(x(k-1), loads(k-1))  (SectionDynamics::rk_stage); the
//             time step is the flow's stable explicit step (a step the caller asks for that is longer
//             is split into equal sub-steps below it).
//  dual_time  BDF2 in physical time (numerics.steps_per_tbar, numerics.subiterations); before each
//             pseudo-time sub-iteration the structure's BDF2 step is solved exactly with the current
//             flow loads (SectionDynamics::bdf2_step): strong coupling. The first step after the
//             start is BDF1 for flow and structure (bdf2_step(x, x, load, 3/2 dtau) is exactly BDF1).
//             The sub-iterations are Newton-like: the structure's BDF2 solve carries the flow's
//             measured per-sub-iteration load response dQ/dq as a predictor (SectionDynamics'
//             LoadPredictor; measured by finite differences of EulerSolver::trial_subiteration at the
//             first two steps and once per tbar). Plain Gauss-Seidel sub-iterations diverge on the
//             paper's light flap (r_beta^2 = 0.0036) at M 0.3 from Ubar ~2.7: the flap angle flips
//             sign and grows by ~1.5 each sub-iteration (the flow's first-sub-iteration hinge-moment
//             response is ~6 x Theodorsen's, an acoustic rather than an incompressible reaction, so an
//             apparent-mass predictor from thin-airfoil theory is not enough).
// Start: the converged steady flow at the initial pose (numerics.max_iterations, residual drop
// min(numerics.residual_drop_orders, 6)). Impulsive velocity changes (a plunge velocity step, a
// driven flap's rate jump, which keeps the free coordinates' generalized momentum continuous) keep
// the flow; for BDF2 the previous level is shifted as if the new velocity had held over the last step.
#include <memory>

#include "engine/core/progress.hpp"
#include "engine/simulation/coupled_run.hpp"
#include "engine/structure/section_state.hpp"

namespace flutterlab::flow {
enum class IterateOrigin;
}

namespace flutterlab::simulation {

/// The section's coordinates that a dual-time iterate's loads belong to, the predictor's q_about
/// (structure::LoadPredictor, whose J is the loads' response to a move from there): q_n for the
/// step's start from U_n (or a start again from it), 2 q_n - q_n-1 for the start from the flow's
/// extrapolation 2 U_n - U_n-1, else `last`, the estimate the flow was last iterated at.
Eigen::Vector3d iterate_coordinates(flow::IterateOrigin origin, const structure::SectionState& now,
                                    const structure::SectionState& previous,
                                    const structure::SectionState& last);

/// The Euler model of case `c` (airfoil, mesh, flow, numerics, structure, speed), flap free or
/// driven; the steady start is solved here at the case's initial pose (and again in initialize if
/// the state given there is another pose), or taken from `start` when it holds one at that pose
/// (see SteadyStartCache: only for cases that differ in speed, controller and actuator alone). `control` is
/// checked during the steady solves and the explicit sub-steps (CoupledRun checks it every step). The step an
/// Euler model prefers, in tau: dual time 2 pi / numerics.steps_per_tbar; explicit, the largest whole
/// fraction of a tbar not longer than the flow's stable step `stable_dtau` (its
/// EulerSolver::explicit_time_step at the start, in tau). A step the caller asks for that is longer
/// than stable_dtau is split into euler_explicit_substeps equal sub-steps.
double euler_preferred_dtau(bool dual_time, int steps_per_tbar, double stable_dtau);
/// Explicit sub-steps of one coupled step dtau: ceil(dtau / stable_dtau).
int euler_explicit_substeps(double dtau, double stable_dtau);

std::unique_ptr<AerodynamicModel> make_euler_model(const Case& c, structure::FlapMode flap,
                                                   const RunControl& control = {},
                                                   SteadyStartCache* start = nullptr);

}  // namespace flutterlab::simulation
