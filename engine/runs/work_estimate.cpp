#include "engine/runs/work_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "engine/case/case_fields.hpp"
#include "engine/case/case_mesh.hpp"
#include "engine/core/types.hpp"
#include "engine/flow/euler_solver.hpp"
#include "engine/mesh/deformation.hpp"
#include "engine/runs/closed_loop.hpp"
#include "engine/runs/flutter.hpp"
#include "engine/runs/flutter_sweep.hpp"
#include "engine/runs/response.hpp"
#include "engine/runs/suppression_map.hpp"
#include "engine/simulation/coupled_run.hpp"
#include "engine/simulation/euler_aero_model.hpp"
#include "engine/simulation/euler_setup.hpp"

namespace flutterlab::runs {
namespace {

using simulation::AeroModel;
using simulation::Case;
using simulation::CaseKind;
using simulation::TimeScheme;

constexpr double stages_per_rk5 = 5.0;  // residual evaluations of a Runge-Kutta step or sub-iteration
constexpr double load_response_stages = 4.0 * stages_per_rk5;  // four trial sub-iterations (dQ/dq)

/// Fine-mesh residual evaluations of one steady iteration or pseudo-time iteration: a five-stage
/// step, and with multigrid (flow/multigrid.hpp) one more evaluation for the restriction and, on
/// each coarse level l (a quarter of the nodes of the one above, visited 1 (V) or 2 (W) times per
/// visit of the one above), a step, its restriction and the forcing term.
double iteration_stages(const simulation::Case& c) {
  const int levels = std::max(1, c.numerics.multigrid_levels);
  if (levels == 1) return stages_per_rk5;
  const double visits = c.numerics.multigrid_cycle == flow::MultigridCycle::w ? 2.0 : 1.0;
  double stages = stages_per_rk5 + 1.0, weight = 1.0;
  for (int l = 1; l < levels; ++l) {
    weight *= visits / 4.0;
    stages += weight * (stages_per_rk5 + 2.0);
  }
  return stages;
}

const std::vector<std::string> mesh_fields = {"mesh.preset", "mesh.ni", "mesh.nj"};

std::vector<std::string> with_mesh(std::vector<std::string> fields) {
  fields.insert(fields.begin(), mesh_fields.begin(), mesh_fields.end());
  return fields;
}

/// The steps CoupledRun takes to tbar_end with step dtau: advance_to (a response) steps while
/// tau < 2 pi tbar_end - 1e-9 dtau; a closed loop while tbar < tbar_end - 1e-9 dtau.
double coupled_steps(double tbar_end, double dtau, bool closed_loop) {
  const auto reached = [&](double n) {
    return closed_loop ? n * dtau / (2.0 * pi) >= tbar_end - 1e-9 * dtau
                       : n * dtau >= 2.0 * pi * tbar_end - 1e-9 * dtau;
  };
  double n = std::ceil(2.0 * pi * tbar_end / dtau);
  while (n > 0.0 && reached(n - 1.0)) n -= 1.0;
  while (!reached(n)) n += 1.0;
  return n;
}

/// Adds to a term of the same name (its nodes and stages are the case's) or starts it.
void add(WorkEstimate& e, const std::string& what, double nodes, double steps, double stages,
         const std::vector<std::string>& fields, double runs = 1.0) {
  for (WorkTerm& t : e.terms)
    if (t.what == what) {
      t.runs += runs;
      t.steps += steps;
      return;
    }
  e.terms.push_back({what, runs, nodes, steps, stages, fields});
}

/// The explicit scheme's stable step bound in c / a_inf at the case's Mach, on the case's mesh at the
/// pose of a run's start; the mesh is built once per estimate (every run of a kind has the same mesh
/// and start pose, only Mach and Ubar differ). At rest (xi, alpha, beta all 0) the mesh is undeformed
/// (MeshDeformer gives its nodes to round-off) and the deformer, whose construction solves the spring
/// network (4.4 s at 300,000 nodes), is not built.
class ExplicitStepBound {
 public:
  explicit ExplicitStepBound(const Case& c) : c_(c) {}
  /// At Mach `mach` (flow.mach of the run), for a mesh pitching about pitch_axis_x at `pose`.
  double dt(double mach, double pitch_axis_x, const mesh::SectionPose& pose) {
    if (!at_mach_zero_) {
      const geometry::Airfoil airfoil = geometry::Airfoil::from_name(c_.airfoil.name);
      const mesh::OMesh m = mesh::make_o_mesh(airfoil, simulation::euler_mesh_options(c_));
      const bool at_rest = pose.xi == 0.0 && pose.alpha == 0.0 && pose.beta == 0.0;
      const std::vector<Vec2> x =
          at_rest ? m.nodes()
                  : mesh::MeshDeformer(m, airfoil, {pitch_axis_x, simulation::hinge_x_over_c(c_)})
                        .positions(pose);
      at_mach_zero_ = flow::explicit_time_step_lower_bound(m, x, c_.numerics.cfl_explicit, 0.0);
    }
    return *at_mach_zero_ * flow::largest_wave_speed(0.0) / flow::largest_wave_speed(mach);
  }

 private:
  const Case& c_;
  std::optional<double> at_mach_zero_;
};

mesh::SectionPose start_pose(const Case& c) {
  const structure::SectionState s = simulation::initial_state(c);
  mesh::SectionPose p;
  p.xi = s.q(0);
  p.alpha = s.q(1);
  p.beta = s.q(2);
  return p;
}

/// One coupled run (a response, a flutter trial or a closed loop) of case `run`, its steady start
/// not counted. Returns the steps of the run whose history a result would return (a response's
/// run at a finer step, numerics.min_steps_per_cycle, at most most_refinement times them).
double add_coupled_run(const Case& run, bool closed_loop, ExplicitStepBound& bound, WorkEstimate& e,
                       double* samples = nullptr) {
  // A closed loop's controller samples: at steps 0, s, 2s, ... before the last (s the steps a sample
  // period holds, CoupledRun::set_sample_hook).
  auto count_samples = [&](double n, double dtau) {
    if (samples == nullptr || !(n > 0.0)) return;
    const double s = std::max(1.0, std::ceil(run.controller.sample_period_tau / dtau - 1e-9));
    *samples = std::floor((n - 1.0) / s) + 1.0;
  };
  std::vector<std::string> step_fields = {"timeline.tbar_end"};
  if (closed_loop)
    step_fields.insert(step_fields.end(), {"controller.sample_period_tau", "sensor.filter_steps_per_sample"});
  const double tbar_end = run.timeline.tbar_end;
  e.runs += 1.0;
  if (run.flow.aero_model == AeroModel::theodorsen || run.flow.aero_model == AeroModel::euler_rom) {
    const double preferred = 2.0 * pi / simulation::linear_model_steps_per_tbar;
    const double dtau = closed_loop ? closed_loop_time_step(run, preferred) : preferred;
    const double n = coupled_steps(tbar_end, dtau, closed_loop);
    count_samples(n, dtau);
    e.time_steps += n;
    add(e, std::string(simulation::to_string(run.flow.aero_model)) + " time steps", 0.0, n, 0.0, step_fields);
    return n;
  }
  const double nodes = static_cast<double>(simulation::effective_mesh_node_count(run.mesh));
  const int steps_per_tbar = run.numerics.steps_per_tbar;
  if (run.numerics.scheme == TimeScheme::dual_time) {
    const double preferred = simulation::euler_preferred_dtau(true, steps_per_tbar, 0.0);
    const double dtau = closed_loop ? closed_loop_time_step(run, preferred) : preferred;
    const double n = coupled_steps(tbar_end, dtau, closed_loop);
    count_samples(n, dtau);
    double kept_steps = n;
    e.time_steps += n;
    std::vector<std::string> fields = step_fields;
    fields.insert(fields.end(), {"numerics.steps_per_tbar", "numerics.subiterations"});
    add(e, "time steps", nodes, n, iteration_stages(run) * run.numerics.subiterations, with_mesh(fields));
    if (!closed_loop && run.numerics.min_steps_per_cycle > 0) {
      // A response not resolved at its step runs again (runs::simulate_response). At worst its first
      // resolution_check_tbar at the case's step, most_resolution_reruns - 1 more of them at
      // most_refinement times the steps, and the last run to the end at that: beyond the one run
      // counted above, (most_refinement - 1 + share (1 + (reruns - 1) most_refinement)) runs.
      const double share = std::min(resolution_check_tbar, tbar_end) / std::max(tbar_end, 1e-12);
      const double again =
          n * ((most_refinement - 1.0) + share * (1.0 + (most_resolution_reruns - 1.0) * most_refinement));
      fields.push_back("numerics.min_steps_per_cycle");
      add(e, "time steps run again to resolve the response", nodes, again,
          iteration_stages(run) * run.numerics.subiterations, with_mesh(fields));
      kept_steps = most_refinement * n;
    }
    // EulerAeroModel::step_dual_time measures dQ/dq at steps 0 and 1 and at every steps_per_tbar-th.
    const double measurements =
        n < 1.0 ? 0.0 : std::min(n, 2.0) + std::floor((n - 1.0) / std::max(1, steps_per_tbar));
    add(e, "load response", nodes, measurements, load_response_stages,
        with_mesh({"timeline.tbar_end", "numerics.steps_per_tbar"}));
    return kept_steps;
  }
  // Explicit: the coupled step from the bounded stable step, and its sub-steps.
  e.explicit_bound = true;
  const double t_per_tau = run.speed.ubar / (2.0 * run.flow.mach);  // dt (c / a_inf) per dtau
  const double stable = bound.dt(run.flow.mach, 0.5 * (1.0 + run.structure.a_h), start_pose(run)) / t_per_tau;
  const double preferred = simulation::euler_preferred_dtau(false, steps_per_tbar, stable);
  const double dtau = closed_loop ? closed_loop_time_step(run, preferred) : preferred;
  const double n = coupled_steps(tbar_end, dtau, closed_loop);
  count_samples(n, dtau);
  e.time_steps += n;
  std::vector<std::string> fields = step_fields;
  fields.insert(fields.end(), {"numerics.cfl_explicit", "flow.mach", "speed.ubar"});
  add(e, "time steps", nodes, n * simulation::euler_explicit_substeps(dtau, stable), stages_per_rk5,
      with_mesh(fields));
  return n;
}

void add_steady_start(const Case& c, WorkEstimate& e) {
  add(e, "steady start", static_cast<double>(simulation::effective_mesh_node_count(c.mesh)),
      c.numerics.max_iterations, iteration_stages(c), with_mesh({"numerics.max_iterations"}));
}

/// The identification of an euler_rom model (run_aero_rom): its steady flow and the pulse and check
/// runs, every step at its cap of inner iterations (an upper bound; a stored model costs nothing).
void add_rom_identification(const Case& c, WorkEstimate& e) {
  const double nodes = static_cast<double>(simulation::effective_mesh_node_count(c.mesh));
  add(e, "model identification: steady flow", nodes, c.numerics.max_iterations, iteration_stages(c),
      with_mesh({"numerics.max_iterations"}));
  const double runs = simulation::hinge_x_over_c(c) < 1.0 ? 4.0 : 3.0;
  const double n = runs * (3.0 + std::round(c.rom.chords * c.rom.steps_per_chord));
  e.time_steps += n;
  add(e, "model identification: time steps", nodes, n, iteration_stages(c) * c.rom.inner_max,
      with_mesh({"rom.chords", "rom.steps_per_chord", "rom.inner_max"}));
}

/// Kind flutter at one Mach (a point of a sweep too).
void add_flutter(const Case& c, ExplicitStepBound& bound, WorkEstimate& e) {
  if (c.flow.aero_model == AeroModel::theodorsen) {
    e.runs += 1.0;  // the frequency-domain solution: no time steps
    return;
  }
  if (c.flow.aero_model == AeroModel::euler_rom) {
    e.runs += 1.0;  // the model, then eigenvalues
    add_rom_identification(c, e);
    return;
  }
  // The trials (response_estimate): kind response at trial speeds, one steady start among them. The
  // dual-time step does not depend on Ubar; the explicit one (in tau) shrinks as 1 / Ubar, so take
  // the bracket's fastest sequence: 0.6 Ubar, Ubar, then raised by 25 % each trial.
  add_steady_start(c, e);
  Case trial = c;
  trial.kind = CaseKind::response;
  if (c.numerics.scheme == TimeScheme::dual_time) {
    for (int k = 0; k < flutter_trials_at_most; ++k) add_coupled_run(trial, false, bound, e);
  } else {
    double u = 0.6 * c.speed.ubar;
    for (int k = 0; k < flutter_trials_at_most; ++k) {
      trial.speed.ubar = u;
      add_coupled_run(trial, false, bound, e);
      u = k == 0 ? c.speed.ubar : 1.25 * u;
    }
  }
  add(e, "static divergence", static_cast<double>(simulation::effective_mesh_node_count(c.mesh)),
      2.0 * c.numerics.max_iterations, iteration_stages(c), with_mesh({"numerics.max_iterations"}), 2.0);
}

/// Kind forced; returns its time steps.
double add_forced(const Case& c, WorkEstimate& e) {
  const double nodes = static_cast<double>(simulation::effective_mesh_node_count(c.mesh));
  add_steady_start(c, e);
  e.runs += 1.0;
  if (c.numerics.scheme == TimeScheme::dual_time) {
    const double n = static_cast<double>(std::lround(c.motion.cycles * c.numerics.steps_per_tbar));
    e.time_steps += n;
    add(e, "time steps", nodes, n, iteration_stages(c) * c.numerics.subiterations,
        with_mesh({"motion.cycles", "numerics.steps_per_tbar", "numerics.subiterations"}));
    return n;
  }
  e.explicit_bound = true;
  ExplicitStepBound bound(c);
  mesh::SectionPose mean;
  mean.alpha = c.motion.pitch_mean_deg * deg_to_rad;
  mean.beta = c.motion.flap_mean_deg * deg_to_rad;
  const double period = 2.0 * pi / (2.0 * c.motion.reduced_frequency * c.flow.mach);  // c / a_inf
  const double per_cycle = std::ceil(period / bound.dt(c.flow.mach, c.motion.pitch_axis_x_over_c, mean));
  const double n = static_cast<double>(std::lround(c.motion.cycles * per_cycle));
  e.time_steps += n;
  add(e, "time steps", nodes, n, stages_per_rk5,
      with_mesh({"motion.cycles", "motion.reduced_frequency", "numerics.cfl_explicit", "flow.mach"}));
  return n;
}

}  // namespace

double history_rows_of(double steps, int stride, long record_limit) {
  if (!(steps > 0.0)) return 1.0;
  // Rows at steps 0, k, 2k, ... and the last.
  const double k = static_cast<double>(simulation::history_record_stride(steps, record_limit));
  const double recorded = std::floor(steps / k) + 1.0 + (std::fmod(steps, k) != 0.0 ? 1.0 : 0.0);
  // thin_history: every (stride / k)-th row and the last.
  const double every = std::max(1.0, std::floor(std::max(1, stride) / k));
  if (every <= 1.0 || recorded < 3.0) return recorded;
  return std::floor((recorded - 1.0) / every) + 1.0 + (std::fmod(recorded - 1.0, every) != 0.0 ? 1.0 : 0.0);
}

double history_rows_of(double steps, int stride) {
  return history_rows_of(steps, stride, simulation::CoupledRunOptions{}.max_history_rows);
}

WorkEstimate estimate_work(const Case& c) {
  WorkEstimate e;
  ExplicitStepBound bound(c);
  switch (c.kind) {
    case CaseKind::steady:
      e.runs = 1.0;
      add(e, "steady", static_cast<double>(simulation::effective_mesh_node_count(c.mesh)),
          c.numerics.max_iterations, iteration_stages(c), with_mesh({"numerics.max_iterations"}));
      break;
    case CaseKind::forced:
      e.history_steps = add_forced(c, e);
      e.history_fields = {"output.history_stride", "motion.cycles", "numerics.steps_per_tbar"};
      break;
    case CaseKind::response:
      if (c.flow.aero_model == AeroModel::euler) add_steady_start(c, e);
      if (c.flow.aero_model == AeroModel::euler_rom) add_rom_identification(c, e);
      e.history_steps = add_coupled_run(c, false, bound, e);
      e.history_fields = {"output.history_stride", "timeline.tbar_end", "numerics.steps_per_tbar"};
      break;
    case CaseKind::closed_loop:
      if (c.flow.aero_model == AeroModel::euler) add_steady_start(c, e);
      if (c.flow.aero_model == AeroModel::euler_rom) add_rom_identification(c, e);
      e.history_steps = add_coupled_run(c, true, bound, e, &e.sample_rows);
      e.history_fields = {"output.history_stride", "timeline.tbar_end", "controller.sample_period_tau",
                          "sensor.filter_steps_per_sample"};
      break;
    case CaseKind::aero_rom:
      e.runs = 1.0;
      add_rom_identification(c, e);
      break;
    case CaseKind::flutter:
      add_flutter(c, bound, e);
      break;
    case CaseKind::flutter_sweep:
      for (const Case& point : expand_sweep(c)) add_flutter(point, bound, e);
      break;
    case CaseKind::suppression_map: {
      const std::vector<Case> runs = expand_map(c);
      if (c.map.aero_model == AeroModel::euler && !runs.empty()) add_steady_start(runs.front(), e);  // shared
      if (c.map.aero_model == AeroModel::euler_rom && !runs.empty()) add_rom_identification(runs.front(), e);
      for (const Case& run : runs) add_coupled_run(run, true, bound, e);
      break;
    }
  }
  for (const WorkTerm& t : e.terms) e.node_updates += t.node_updates();
  if (!e.history_fields.empty()) e.history_rows = history_rows_of(e.history_steps, c.output.history_stride);
  const bool uses_mesh =
      std::any_of(e.terms.begin(), e.terms.end(), [](const WorkTerm& t) { return t.nodes > 0.0; });
  e.mesh_nodes = uses_mesh ? static_cast<double>(simulation::effective_mesh_node_count(c.mesh)) : 0.0;

  // The fields, those of the largest term first; then what multiplies the runs of the kind.
  std::vector<const WorkTerm*> order;
  for (const WorkTerm& t : e.terms) order.push_back(&t);
  std::stable_sort(order.begin(), order.end(), [](const WorkTerm* a, const WorkTerm* b) {
    return a->node_updates() > b->node_updates() ||
           (a->node_updates() == b->node_updates() && a->steps > b->steps);
  });
  auto add_field = [&](const std::string& f) {
    if (std::find(e.fields.begin(), e.fields.end(), f) == e.fields.end()) e.fields.push_back(f);
  };
  for (const WorkTerm* t : order)
    for (const std::string& f : t->fields) add_field(f);
  if (c.kind == CaseKind::flutter_sweep) add_field("sweep.mach");
  if (c.kind == CaseKind::suppression_map)
    for (const char* f : {"map.beta_max_deg", "map.sample_period_tau", "map.rate_deg_per_tbar", "map.seeds"})
      add_field(f);
  // The model and the scheme decide which of the terms there are (Theodorsen: no node updates).
  if (c.kind == CaseKind::suppression_map) add_field("map.aero_model");
  if (c.kind != CaseKind::steady && c.kind != CaseKind::forced && c.kind != CaseKind::suppression_map)
    add_field("flow.aero_model");
  if (uses_mesh && c.kind != CaseKind::steady) add_field("numerics.scheme");
  return e;
}

}  // namespace flutterlab::runs
