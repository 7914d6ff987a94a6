// The steady multigrid's convergence for one set of choices (a study tool; scripts/bench runs it
// with its defaults): cycles and wall time to a residual drop, the mean reduction per cycle, and
// the loads, so the choices of multigrid_options.hpp can be compared on one case.
// Usage: bench_multigrid_study [--mesh coarse|paper|fine|NIxNJ] [--mach M] [--alpha DEG]
//          [--levels L] [--cycle v|w] [--cfl C] [--cfl-coarse C] [--k2-coarse K] [--correction E]
//          [--orders N] [--max N] [--farfield R] [--te-fan L] [--k4 K] [--history] [--trace] [--nested]
//          [--ct5 STEPS [--cycles N] [--amplitude DEG] [--inner-drop D] [--inner-max N] [--dual-levels L]
//          [--extrapolate]]
// --ct5: then AGARD CT5 in dual time, STEPS per cycle (--amplitude: of the pitch, default 2.51 deg);
// --dual-levels: the levels of its cycles (MultigridOptions::dual_time_levels, 0: --levels); --extrapolate:
// each step from 2 U_n - U_n-1.
// --te-fan: mesh.trailing_edge_fan_chords (OMeshOptions::trailing_edge_fan_chords).
// --trace: the cycles stepped one at a time at the full Courant number from the first (no ramp, no
// restart), each printing where the density changed most (docs/engine.md, "Meshes of 512 nodes
// around or more"); it stops at the first NaN. --nested: the start is the solution of the mesh
// with half the nodes each way (itself started so, down to 256 around), solved to 3 orders with
// the defaults and interpolated bilinearly in index space.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "engine/analysis/first_harmonic.hpp"
#include "engine/flow/euler_solver.hpp"

using namespace flutterlab;

namespace {

// U of mesh `from` (ni_f x nj_f) at the nodes of a ni_t x nj_t mesh of the same family, bilinear in
// index space (periodic around).
std::vector<flow::Conserved> interpolated(const std::vector<flow::Conserved>& from, int ni_f, int nj_f,
                                          int ni_t, int nj_t) {
  std::vector<flow::Conserved> to(static_cast<std::size_t>(ni_t) * nj_t);
  for (int j = 0; j < nj_t; ++j)
    for (int i = 0; i < ni_t; ++i) {
      const double x = static_cast<double>(i) * ni_f / ni_t,
                   y = static_cast<double>(j) * (nj_f - 1) / (nj_t - 1);
      const int i0 = static_cast<int>(x), j0 = std::min(static_cast<int>(y), nj_f - 2), i1 = (i0 + 1) % ni_f;
      const double fx = x - i0, fy = y - j0;
      auto at = [&](int a, int b, int q) { return from[static_cast<std::size_t>(b) * ni_f + a][q]; };
      for (int q = 0; q < 4; ++q)
        to[static_cast<std::size_t>(j) * ni_t + i][q] =
            (1 - fy) * ((1 - fx) * at(i0, j0, q) + fx * at(i1, j0, q)) +
            fy * ((1 - fx) * at(i0, j0 + 1, q) + fx * at(i1, j0 + 1, q));
    }
  return to;
}

// The flow of mesh m / 2 (each way), solved to 3 orders with the default cycle (and itself started
// from m / 4 while that has 256 or more nodes around), on m's nodes.
std::vector<flow::Conserved> nested_start(const geometry::Airfoil& airfoil, const mesh::OMeshOptions& m,
                                          flow::SolverOptions o) {
  mesh::OMeshOptions half = m;
  half.ni = m.ni / 2;
  half.nj = m.nj / 2;
  o.multigrid = flow::MultigridOptions{};
  o.multigrid.levels = 4;  // the cases' default (numerics.multigrid_levels)
  flow::EulerSolver c(airfoil, half, o);
  if (half.ni / 2 >= 256) c.state() = nested_start(airfoil, half, o);
  flow::SteadyControls sc;
  sc.residual_drop_orders = 3.0;
  sc.max_iterations = 3000;
  sc.report_every = 1 << 30;
  const flow::SteadyResult r = c.solve_steady(sc, {});
  std::printf("start: %dx%d, %d cycles, drop %.2f, cl %.6f\n", half.ni, half.nj, r.iterations,
              r.residual_drop_orders, c.loads().cl);
  return interpolated(c.state(), half.ni, half.nj, m.ni, m.nj);
}

// Cycles one at a time from the solver's state at its full Courant number, each printed with where
// the density changed most; 0 when every cycle stayed finite.
int trace_cycles(flow::EulerSolver& s, int max_cycles) {
  flow::SteadyControls c;
  c.residual_drop_orders = 100.0;
  c.max_iterations = 1;
  c.cfl_ramp_iterations = 1;  // the first cycle at min(cfl, cfl_start): the full Courant number
  c.cfl_start = 1e9;
  c.report_every = 1 << 30;
  std::vector<flow::Conserved> previous = s.state();
  const double first = s.solve_steady(c, {}).history.front().second;
  const int ni = s.mesh().ni();
  for (int it = 1; it <= max_cycles; ++it) {
    const double rms = it == 1 ? first : s.steady_iteration();
    const std::vector<flow::Conserved>& U = s.state();
    double largest = 0.0;
    std::size_t at = 0;
    bool finite = std::isfinite(rms);
    for (std::size_t n = 0; n < U.size(); ++n) {
      finite = finite && std::isfinite(U[n][0]);
      const double d = std::abs(U[n][0] - previous[n][0]);
      if (d > largest) largest = d, at = n;
    }
    const Vec2& x = s.positions()[at];
    std::printf(
        "cycle %d rms %.3e largest density change %.3e at i %zu j %zu (x %.4f y %.4f), density %.4f\n", it,
        rms, largest, at % ni, at / ni, x[0], x[1], U[at][0]);
    if (!finite) return 1;
    previous = U;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string mesh_name = "paper";
  double mach = 0.8, alpha = 1.25, orders = 6.0, farfield = 0.0, te_fan = 0.0;
  int max_cycles = 3000;
  bool history = false, trace = false, nested = false;
  int ramp = 0, ct5_steps = 0;
  double ct5_cycles = 1.0, ct5_amplitude = 2.51;
  flow::InnerIterations inner{30, 0.0};
  flow::SolverOptions o;
  o.hinge_x = 0.75;
  o.multigrid.levels = 4;
  for (int k = 1; k < argc; ++k) {
    auto next = [&]() {
      return k + 1 < argc ? argv[++k] : (std::fprintf(stderr, "missing value\n"), std::exit(2), "");
    };
    const std::string a = argv[k];
    if (a == "--mesh")
      mesh_name = next();
    else if (a == "--mach")
      mach = std::atof(next());
    else if (a == "--alpha")
      alpha = std::atof(next());
    else if (a == "--levels")
      o.multigrid.levels = std::atoi(next());
    else if (a == "--cycle")
      o.multigrid.cycle = std::string(next()) == "v" ? flow::MultigridCycle::v : flow::MultigridCycle::w;
    else if (a == "--cfl")
      o.cfl = std::atof(next());
    else if (a == "--cfl-coarse")
      o.multigrid.cfl_coarse = std::atof(next());
    else if (a == "--k2-coarse")
      o.multigrid.k2_coarse = std::atof(next());
    else if (a == "--correction")
      o.multigrid.correction_smoothing = std::atof(next());
    else if (a == "--orders")
      orders = std::atof(next());
    else if (a == "--max")
      max_cycles = std::atoi(next());
    else if (a == "--farfield")
      farfield = std::atof(next());
    else if (a == "--te-fan")
      te_fan = std::atof(next());
    else if (a == "--k4")
      o.k4 = std::atof(next());
    else if (a == "--history")
      history = true;
    else if (a == "--trace")
      trace = true;
    else if (a == "--nested")
      nested = true;
    else if (a == "--ct5")
      ct5_steps = std::atoi(next());
    else if (a == "--inner-drop")
      inner.drop_orders = std::atof(next());
    else if (a == "--inner-max")
      inner.max_iterations = std::atoi(next());
    else if (a == "--amplitude")
      ct5_amplitude = std::atof(next());
    else if (a == "--cycles")
      ct5_cycles = std::atof(next());
    else if (a == "--ramp")
      ramp = std::atoi(next());
    else if (a == "--eps")
      o.smoothing_epsilon = o.multigrid.smoothing_epsilon = std::atof(next());
    else if (a == "--dual-levels")
      o.multigrid.dual_time_levels = std::atoi(next());
    else if (a == "--bdf3")
      o.time_order = 3;
    else if (a == "--extrapolate")
      o.dual_time_extrapolate = true;
    else if (a == "--paper-smoother")
      o.multigrid.hybrid_smoother = false;
    else {
      std::fprintf(stderr, "unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  mesh::OMeshOptions m;
  if (const auto p = mesh::find_o_mesh_preset(mesh_name)) {
    m = *p;
  } else if (std::sscanf(mesh_name.c_str(), "%dx%d", &m.ni, &m.nj) != 2) {
    std::fprintf(stderr, "--mesh: a preset or NIxNJ\n");
    return 2;
  }
  if (farfield > 0.0) m.farfield_chords = farfield;
  m.trailing_edge_fan_chords = te_fan;
  if (ct5_steps > 0) {
    mach = 0.755;
    alpha = 0.0;
  }
  o.freestream = {mach, alpha * deg_to_rad};
  const geometry::Airfoil airfoil = geometry::Airfoil::from_name("NACA0012");
  flow::EulerSolver s(airfoil, m, o);
  if (nested) s.state() = nested_start(airfoil, m, o);
  if (trace) return trace_cycles(s, max_cycles);
  flow::SteadyControls c;
  c.residual_drop_orders = orders;
  c.max_iterations = max_cycles;
  c.report_every = 1 << 30;
  c.cfl_ramp_iterations = ramp;
  const auto t0 = std::chrono::steady_clock::now();
  const flow::SteadyResult r = s.solve_steady(c, {});
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (history)
    for (const auto& [it, rms] : r.history) std::printf("%d %.6e\n", it, rms);
  const double rate = r.iterations > 1 ? std::pow(10.0, -r.residual_drop_orders / (r.iterations - 1)) : 0.0;
  std::printf(
      "mesh %dx%d M %.3f alpha %.2f levels %d cycle %s cfl %.2f: %d cycles, drop %.2f, %.3f per cycle, "
      "%d growing, %.3f s, cl %.6f cd %.6f cm %.6f%s\n",
      m.ni, m.nj, mach, alpha, o.multigrid.levels, o.multigrid.cycle == flow::MultigridCycle::v ? "v" : "w",
      o.cfl, r.iterations, r.residual_drop_orders, rate, r.growing, wall, s.loads().cl, s.loads().cd,
      s.loads().cm_quarter, r.converged ? "" : " (NOT converged)");
  if (ct5_steps > 0) {
    // AGARD CT5: alpha = 0.016 + 2.51 sin(omega t) deg about the quarter chord, k = 0.0814
    // (--amplitude: another amplitude than 2.51).
    const double k = 0.0814, omega = 2.0 * k * mach, period = 2.0 * pi / omega, dt = period / ct5_steps;
    auto pose = [&](double t) {
      mesh::SectionPose p;
      p.alpha = (0.016 + ct5_amplitude * std::sin(omega * t)) * deg_to_rad;
      p.alpha_rate = ct5_amplitude * deg_to_rad * omega * std::cos(omega * t);
      return p;
    };
    s.set_pose(pose(0.0));
    const flow::SteadyResult start = s.solve_steady(c, {});
    if (!start.converged)  // the dual-time steps would start from a flow that is not the steady one
      std::printf("CT5's steady start at its mean pose NOT converged: %.2f orders in %d cycles\n",
                  start.residual_drop_orders, start.iterations);
    const long n = std::lround(ct5_cycles * ct5_steps);
    double cl_lo = 1e9, cl_hi = -1e9, cm_lo = 1e9, cm_hi = -1e9, drop_min = 1e9, drop_sum = 0, it_sum = 0;
    int it_max = 0, capped = 0;
    std::vector<double> last_tbar, last_cl, last_cm;  // the last cycle, for its first harmonics
    const auto t1 = std::chrono::steady_clock::now();
    for (long step = 1; step <= n; ++step) {
      const mesh::SectionPose target = pose(step * dt);
      const flow::InnerConvergence ic =
          s.step_dual_time(dt, inner, [&](const flow::SubiterationInfo&) { return target; });
      drop_min = std::min(drop_min, ic.drop_orders);
      drop_sum += ic.drop_orders;
      it_sum += ic.iterations;
      it_max = std::max(it_max, ic.iterations);
      capped += !ic.reached;
      if (step > n - ct5_steps) {
        last_tbar.push_back(static_cast<double>(step) / ct5_steps);
        last_cl.push_back(s.loads().cl);
        last_cm.push_back(s.loads().cm_quarter);
        cl_lo = std::min(cl_lo, s.loads().cl), cl_hi = std::max(cl_hi, s.loads().cl);
        cm_lo = std::min(cm_lo, s.loads().cm_quarter), cm_hi = std::max(cm_hi, s.loads().cm_quarter);
      }
    }
    const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    std::printf(
        "CT5 %d steps/cycle, %.2f cycles: %.2f s per cycle, inner iterations mean %.1f max %d, drop min %.2f "
        "mean %.2f, %d at cap; last cycle Cl amplitude %.6f Cm amplitude %.6f (half the range of the "
        "samples); first harmonic Cl %.6f Cm %.6f\n",
        ct5_steps, ct5_cycles, w / ct5_cycles, it_sum / n, it_max, drop_min, drop_sum / n, capped,
        0.5 * (cl_hi - cl_lo), 0.5 * (cm_hi - cm_lo), std::abs(analysis::first_harmonic(last_tbar, last_cl)),
        std::abs(analysis::first_harmonic(last_tbar, last_cm)));
  }
  return r.converged ? 0 : 1;
}
