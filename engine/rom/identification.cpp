#include "engine/rom/identification.hpp"

#include <cmath>
#include <string>

#include "engine/core/errors.hpp"

namespace flutterlab::rom {
namespace {

Eigen::Vector3d loads_vector(const flow::SectionLoads& l) { return {l.cl, l.cm_ea, l.ch}; }

mesh::SectionPose pose_of(const Eigen::Vector3d& u) {
  mesh::SectionPose p;
  p.xi = u(0);
  p.alpha = u(1);
  p.beta = u(2);
  return p;
}

constexpr int rest_levels = 2;

}  // namespace

Eigen::Vector3d validation_input(long n, const IdentificationOptions& o, double mach) {
  constexpr double pi = 3.14159265358979323846;
  const double k[3] = {0.05, 0.15, 0.3};
  const double t = n * o.dt, ramp_end = 0.25 * o.n_markov * o.dt;
  const double w = t >= ramp_end ? 1.0 : 0.5 * (1.0 - std::cos(pi * t / ramp_end));
  Eigen::Vector3d u;
  for (int j = 0; j < 3; ++j) u(j) = o.validation_amplitude * w * std::sin(2.0 * k[j] * mach * t);
  if (!o.with_flap) u(2) = 0.0;
  return u;
}

AeroRom identify(flow::EulerSolver& solver, const IdentificationOptions& o, const RunControl& control) {
  if (!(o.amplitude > 0.0)) throw InvalidInput("rom.amplitude_deg", "must be > 0");
  if (!(o.dt > 0.0)) throw InvalidInput("rom.steps_per_chord", "the identification step must be > 0");
  if (o.n_markov < 8) throw InvalidInput("rom.chords", "the pulse response is too short (fewer than 8 steps)");
  const flow::FlowSnapshot start = solver.snapshot();
  const Eigen::Vector3d y_steady = loads_vector(solver.loads());
  const int n_inputs = o.with_flap ? 3 : 2;
  const int n_runs = n_inputs + (o.validate ? 1 : 0);
  const long levels = rest_levels + 1 + o.n_markov;  // after the start level 0
  AeroRom rom;
  rom.mach = solver.options().freestream.mach;
  rom.amplitude = o.amplitude;
  rom.steady_loads = y_steady;

  // One run of prescribed positions u(n), n = 1 .. levels: the load perturbations at every level.
  // Each step iterates until its residual fell inner.drop_orders, or to tail_drop_orders below the
  // largest first residual of the run so far (the pulse's step): the steps of the decaying tail,
  // whose changes are small, stop once their residual is that small in absolute terms.
  int run_index = 0;
  auto run = [&](const auto& u_at) {
    solver.restore(start);
    double largest_first = 0.0;
    Eigen::MatrixXd y(3, levels + 1);
    y.col(0).setZero();
    for (long n = 1; n <= levels; ++n) {
      control.check_cancelled();
      const Eigen::Vector3d u = u_at(n);
      const mesh::SectionPose target = pose_of(u);
      // At rest the flow is the steady one: one iteration keeps it.
      flow::InnerIterations inner = u.isZero(0.0) && n <= rest_levels ? flow::InnerIterations{1, 0.0} : o.inner;
      if (o.tail_drop_orders > 0.0 && largest_first > 0.0)
        inner.residual_floor = largest_first * std::pow(10.0, -o.tail_drop_orders);
      const flow::InnerConvergence c =
          solver.step_dual_time(o.dt, inner, [&](const flow::SubiterationInfo&) { return target; });
      if (n > rest_levels) largest_first = std::max(largest_first, c.first_residual);
      rom.flow_steps += 1;
      rom.inner_iterations += c.iterations;
      y.col(n) = loads_vector(solver.loads()) - y_steady;
      if (n % 20 == 0) {
        Progress p;
        p.stage = "identification run " + std::to_string(run_index + 1) + " of " + std::to_string(n_runs);
        p.fraction = (run_index + static_cast<double>(n) / levels) / n_runs;
        p.iteration = n;
        control.report(p);
      }
    }
    ++run_index;
    return y;
  };

  // 1. Pulse responses.
  std::vector<Eigen::MatrixXd> markov(static_cast<std::size_t>(o.n_markov + 1), Eigen::MatrixXd::Zero(3, 3));
  const long pulse_level = rest_levels + 1;
  for (int j = 0; j < n_inputs; ++j) {
    const Eigen::MatrixXd y = run([&](long n) {
      Eigen::Vector3d u = Eigen::Vector3d::Zero();
      if (n == pulse_level) u(j) = o.amplitude;
      return u;
    });
    for (int k = 0; k <= o.n_markov; ++k) markov[static_cast<std::size_t>(k)].col(j) = y.col(pulse_level + k) / o.amplitude;
  }

  // 2. ERA, the order lowered while the model is unstable.
  EraOptions era = o.era;
  EraResult realized = realize(markov, o.dt, era);
  while (spectral_radius(realized.model.A) >= 1.0 && realized.order > 1) {
    era.max_order = realized.order - 1;
    realized = realize(markov, o.dt, era);
  }
  if (spectral_radius(realized.model.A) >= 1.0)
    throw DivergenceError("the identified load model is unstable at every order (rom)");
  rom.singular_values = realized.singular_values;
  set_continuous(rom, realized.model);

  // 3. Validation against a combined excitation the model was not fitted to.
  if (o.validate) {
    const Eigen::MatrixXd y = run([&](long n) { return validation_input(n, o, rom.mach); });
    Eigen::MatrixXd u(3, levels + 1);
    for (long n = 0; n <= levels; ++n) u.col(n) = n == 0 ? Eigen::Vector3d::Zero() : validation_input(n, o, rom.mach);
    const Eigen::MatrixXd y_model = simulate(realized.model, u);
    for (int i = 0; i < 3; ++i) {
      const double norm = y.row(i).norm();
      rom.validation_error(i) = norm > 0.0 ? (y.row(i) - y_model.row(i)).norm() / norm : 0.0;
    }
  }
  solver.restore(start);
  control.report({1.0, "identification", std::numeric_limits<double>::quiet_NaN(), -1});
  return rom;
}

}  // namespace flutterlab::rom
