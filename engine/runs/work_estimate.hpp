#pragma once
// What a case will cost, before it runs: for a job budget (the server refuses, with 422 naming the
// fields, a case whose estimate exceeds its limit). A pure function of the case: nothing is solved.
// Arithmetic only (microseconds), except for numerics.scheme explicit, where the mesh is built to
// bound the time step: 4 ms on the paper mesh, 0.14 s at 300,000 nodes, and for a start pose off
// zero (initial.xi, alpha_deg, beta_deg, or motion.pitch_mean_deg / flap_mean_deg of kind forced)
// also its deformation, 4.4 s at 300,000 nodes (the spring network is solved once).
//
// The unit of work is a node update: one mesh node through one residual evaluation (a Runge-Kutta
// stage: the edge fluxes with their dissipation, the local step and the update of the node). A
// steady iteration is 5 of them per node, an explicit time step 5, a dual-time sub-iteration 5
// (the pseudo-time stages). Theodorsen runs update no nodes: their cost is their time steps, each
// one exact update of a state of about ten numbers (microseconds).
//
//   node_updates = sum over the terms of  nodes x steps x stages_per_step
//
//   term              nodes       steps (summed over the term's runs)             stages per step
//   steady start      ni x nj     numerics.max_iterations, once per steady start   5
//                                 (its 6-order drop may end it earlier)
//   time steps        ni x nj     dual time: the coupled run's steps (*)           5 x numerics.subiterations
//                                 explicit: the same with the bounded step (**)    5
//   time steps run    ni x nj     dual time, responses (not closed loops) with      5 x
//   numerics.subiterations
//     again                       numerics.min_steps_per_cycle > 0: up to
//                                 (most_refinement - 1 + share (1 + (reruns - 1) most_refinement))
//                                 x the steps, share = min(2, tbar_end) / tbar_end
//   load response     ni x nj     dual time, coupled runs: the measurements of     4 x 5 (four trial
//                                 dQ/dq, at the first two steps and once per tbar   sub-iterations)
//                                 (numerics.steps_per_tbar steps)
//   static divergence ni x nj     2 x numerics.max_iterations per Euler flutter    5
//   steady            ni x nj     numerics.max_iterations (kind steady)            5
//
//   (*)  response: timeline.tbar_end x numerics.steps_per_tbar; closed loop: the step is shortened to
//        a whole number per filter tick (controller.sample_period_tau / sensor.filter_steps_per_sample),
//        runs::closed_loop_time_step; forced: motion.cycles x numerics.steps_per_tbar.
//   (**) explicit: the flow's stable step is known only from the converged start; it is bounded below
//        by flow::explicit_time_step_lower_bound on the case's mesh at its start pose (the largest
//        q + c a flow of the freestream's total enthalpy can have), so the step count is an upper
//        bound; the coupled steps are those of simulation::euler_preferred_dtau with that step.
//
// Runs of each kind: steady, forced, response, closed_loop 1; flutter (Euler) at most 12 trial
// responses (runs::run_flutter's bracket: BracketOptions::max_evaluations) sharing one steady
// start, plus the static divergence's two steady solves; flutter (Theodorsen) none (frequency
// domain); flutter_sweep one flutter per sweep.mach value; suppression_map the runs of
// runs::expand_map (grid points x map.seeds, each with its own timeline.tbar_end and sampling
// period), sharing one steady start with map.aero_model euler.
//
// Everything here is an upper bound: steady solves stop at their residual drop, responses and closed
// loops at timeline.stop_alpha_deg, flutter searches after fewer trials. It is exact for the time
// steps of a run that goes to timeline.tbar_end.
//
// The result's size: kinds forced, response and closed_loop return the history of their run, one
// row per kept step (about 200 bytes of JSON each). history_rows is the rows of that history, from
// the run's steps as the run records them (every k-th beyond CoupledRunOptions::max_history_rows)
// and runs::thin_history keeps them (output.history_stride); a response that
// may run again at a finer step (numerics.min_steps_per_cycle) counts that run's most_refinement times the
// steps.
#include <string>
#include <vector>

#include "engine/case/case.hpp"

namespace flutterlab::runs {

/// One part of the work (see the table above): steps summed over its runs.
struct WorkTerm {
  std::string what;    // "steady start", "time steps", "load response", "static divergence", "steady"
  double runs = 0.0;   // runs (or solves) this term counts
  double nodes = 0.0;  // mesh nodes; 0 for Theodorsen time steps
  double steps = 0.0;  // time steps, sub-iteration measurements or iterations over all its runs
  double stages_per_step = 0.0;     // residual evaluations per step
  std::vector<std::string> fields;  // the case fields that set its factors
  double node_updates() const { return nodes * steps * stages_per_step; }
};

struct WorkEstimate {
  double node_updates = 0.0;  // Euler work: sum of the terms' node_updates
  double time_steps = 0.0;  // coupled time steps of all runs (Euler and Theodorsen): a Theodorsen run's cost
  double runs = 0.0;        // the runs the kind makes (trials, sweep points, map points x seeds)
  double mesh_nodes = 0.0;  // ni x nj of the case's mesh (0 when no run of the case uses it)
  bool explicit_bound = false;  // the explicit scheme's step count is a bound from the mesh (**)
  double history_rows = 0.0;    // rows of the result's history (0: the kind returns none)
  double history_steps = 0.0;   // time steps of the run whose history the result returns
  /// The case fields the history's rows grow with, output.history_stride first.
  std::vector<std::string> history_fields;
  double sample_rows = 0.0;  // kind closed_loop: rows of the table "samples", one per controller sample
  /// The case fields the estimate grows with, those of the largest term first (a server's 422 names them).
  std::vector<std::string> fields;
  std::vector<WorkTerm> terms;
};

/// The estimate of a valid case (simulation::validate empty; throws InvalidInput like the runs on
/// fields they cannot use).
WorkEstimate estimate_work(const simulation::Case& c);

/// Rows of a result's history of a run of `steps` time steps at output.history_stride `stride`:
/// the rows the run records (its first, every k-th step, the last; k = ceil(steps / record_limit))
/// that runs::thin_history keeps.
double history_rows_of(double steps, int stride, long record_limit);
/// history_rows_of at the runs' own bound (CoupledRunOptions::max_history_rows; kind forced keeps
/// the same, runs::run_forced).
double history_rows_of(double steps, int stride);

}  // namespace flutterlab::runs
