// Euler engine benchmark (issue 2): one core, medians of several runs.
//   1. ns per node per Runge-Kutta stage (steady iterations, paper mesh, M 0.80, alpha 1.25);
//   2. iterations and wall time to a 6-order density-residual drop on the paper mesh, single grid
//      against multigrid (M 0.80, 0.50, 0.85), and the fine mesh with multigrid;
//   3. AGARD CT5 wall time per cycle on the paper mesh, dual time (128 steps x 30 single-grid
//      iterations against multigrid iterations to a residual drop, BDF2 and, as the agard_ct5
//      preset, BDF3 at 28 steps; with the loads' amplitudes and first harmonics) and explicit
//      (measured over a part of the cycle, scaled to the whole cycle).
// Usage: bench_euler_bench [--runs N] [--cpu]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <vector>

#include "engine/analysis/first_harmonic.hpp"
#include "engine/flow/euler_solver.hpp"

using namespace flutterlab;
using Clock = std::chrono::steady_clock;

namespace {

// Wall time, or with --cpu the process CPU time (the machine is shared: on a loaded machine the CPU
// time is the better estimate of what one dedicated core would take).
bool use_cpu_time = false;
double now_seconds() {
  if (use_cpu_time) return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
  return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}
struct Timer {
  double t0 = now_seconds();
};
double seconds_since(const Timer& t) { return now_seconds() - t.t0; }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

flow::SolverOptions steady_options() {
  flow::SolverOptions o;
  o.freestream = {0.80, 1.25 * deg_to_rad};
  o.hinge_x = 0.75;
  return o;
}

const geometry::Airfoil naca0012 = geometry::Airfoil::from_name("NACA0012");

}  // namespace

int main(int argc, char** argv) {
  int runs = 5;
  for (int k = 1; k < argc; ++k)
    if (std::strcmp(argv[k], "--runs") == 0 && k + 1 < argc)
      runs = std::max(1, std::atoi(argv[++k]));
    else if (std::strcmp(argv[k], "--cpu") == 0)
      use_cpu_time = true;
  std::printf("timing: %s\n", use_cpu_time ? "process CPU time (--cpu)" : "wall clock");
  const mesh::OMeshOptions paper = mesh::o_mesh_preset("paper");

  // 1. Cost of one RK stage per node.
  std::vector<double> ns;
  for (int r = 0; r < runs; ++r) {
    flow::EulerSolver s(naca0012, paper, steady_options());
    for (int it = 0; it < 50; ++it) s.steady_iteration();  // a developed flow
    const int iterations = 200;
    const Timer t0;
    for (int it = 0; it < iterations; ++it) s.steady_iteration();
    ns.push_back(seconds_since(t0) * 1e9 / (iterations * 5.0 * static_cast<double>(s.mesh().n_nodes())));
  }
  std::printf("steady RK stage, paper mesh (%d nodes): %.1f ns per node per stage (median of %d)\n",
              static_cast<int>(paper.ni * paper.nj), median(ns), runs);

  // 2. Six orders on the paper mesh: single grid and multigrid side by side, interleaved run by
  //    run (the machine is shared: the ratio of one round is the figure to trust).
  struct Steady {
    const char* name;
    flow::SolverOptions o;
    std::vector<double> wall, iters;
    double cl = 0, cd = 0;
  };
  std::vector<Steady> steady;
  for (const auto& [mach, alpha] : {std::pair{0.80, 1.25}, std::pair{0.50, 1.25}, std::pair{0.85, 1.0}}) {
    flow::SolverOptions single = steady_options(), multi = steady_options();
    single.freestream = multi.freestream = {mach, alpha * deg_to_rad};
    multi.multigrid.levels = 4;
    steady.push_back({"single grid", single, {}, {}});
    steady.push_back({"multigrid 4 levels W", multi, {}, {}});
  }
  for (int r = 0; r < std::max(1, runs / 2 + 1); ++r)
    for (Steady& st : steady) {
      flow::EulerSolver s(naca0012, paper, st.o);
      flow::SteadyControls c;
      c.residual_drop_orders = 6.0;
      c.max_iterations = 20000;
      const Timer t0;
      const flow::SteadyResult res = s.solve_steady(c, {});
      st.wall.push_back(seconds_since(t0));
      st.iters.push_back(res.iterations);
      st.cl = s.loads().cl;
      st.cd = s.loads().cd;
    }
  for (std::size_t k = 0; k < steady.size(); k += 2) {
    const Steady &a = steady[k], &b = steady[k + 1];
    std::printf(
        "steady M %.2f a %.2f, paper mesh, 6 orders: %s %.0f iterations %.3f s (cl %.5f cd %.5f) | %s %.0f "
        "cycles %.3f s (cl %.5f cd %.5f) | ratio %.1fx (median of %zu)\n",
        a.o.freestream.mach, a.o.freestream.alpha * rad_to_deg, a.name, median(a.iters), median(a.wall), a.cl,
        a.cd, b.name, median(b.iters), median(b.wall), b.cl, b.cd, median(a.wall) / median(b.wall),
        a.wall.size());
  }
  {  // The same drop on the fine mesh (256 x 64; 5 levels).
    flow::SolverOptions multi = steady_options();
    multi.multigrid.levels = 5;
    flow::EulerSolver s(naca0012, mesh::o_mesh_preset("fine"), multi);
    flow::SteadyControls c;
    c.residual_drop_orders = 6.0;
    const Timer t0;
    const flow::SteadyResult res = s.solve_steady(c, {});
    std::printf(
        "steady M 0.80 a 1.25, fine mesh, 6 orders: multigrid %d levels W %d cycles %.3f s (cl %.5f)\n",
        s.multigrid_levels(), res.iterations, seconds_since(t0), s.loads().cl);
  }

  // 3. CT5 cycles.
  const double mach = 0.755, k = 0.0814, omega = 2.0 * k * mach, period = 2.0 * pi / omega;
  auto ct5_pose = [&](double t) {
    mesh::SectionPose p;
    p.alpha = (0.016 + 2.51 * std::sin(omega * t)) * deg_to_rad;
    return p;
  };
  flow::SolverOptions o;
  o.freestream = {mach, 0.0};
  o.pitch_axis_x = 0.25;
  o.hinge_x = 0.75;
  flow::EulerSolver start(naca0012, paper, o);
  start.set_pose(ct5_pose(0.0));
  flow::SteadyControls sc;
  sc.residual_drop_orders = 6.0;
  start.solve_steady(sc, {});
  // Dual time: the old fixed count (128 steps x 30 single-grid iterations) against iterations to a
  // residual drop with multigrid, the loads' amplitudes over the second cycle beside the time.
  struct Dual {
    const char* name;
    int levels, steps;
    flow::InnerIterations inner;
    int time_order = 2;
    std::vector<double> wall;
    double cl_amp = 0, cm_amp = 0, cl_harmonic = 0, cm_harmonic = 0, iterations = 0, drop_min = 0;
  };
  std::vector<Dual> dual = {{"single grid, 128 steps x 30 iterations", 1, 128, {30, 0.0}, 2, {}},
                            {"multigrid, 40 steps, drop 2 orders", 4, 40, {50, 2.0}, 2, {}},
                            {"multigrid, 40 steps, drop 3 orders", 4, 40, {50, 3.0}, 2, {}},
                            {"multigrid, BDF3, 28 steps, drop 2 orders (agard_ct5)", 4, 28, {50, 2.0}, 3, {}},
                            {"multigrid, BDF3, 28 steps, drop 3 orders", 4, 28, {50, 3.0}, 3, {}}};
  for (int r = 0; r < std::max(1, runs / 2); ++r)
    for (Dual& d : dual) {
      flow::SolverOptions od = o;
      od.multigrid.levels = d.levels;
      od.time_order = d.time_order;
      flow::EulerSolver s(naca0012, paper, od);
      s.copy_flow_from(start);
      const double dt = period / d.steps;
      double lo = 1e9, hi = -1e9, mlo = 1e9, mhi = -1e9, its = 0, dmin = 1e9;
      std::vector<double> tbar, cl, cm;  // the second cycle, for its first harmonics
      const Timer t0;
      for (int n = 1; n <= 2 * d.steps; ++n) {
        const mesh::SectionPose target = ct5_pose(n * dt);
        const flow::InnerConvergence ic =
            s.step_dual_time(dt, d.inner, [&](const flow::SubiterationInfo&) { return target; });
        its += ic.iterations;
        dmin = std::min(dmin, ic.drop_orders);
        if (n > d.steps) {
          tbar.push_back(static_cast<double>(n) / d.steps);
          cl.push_back(s.loads().cl);
          cm.push_back(s.loads().cm_quarter);
          lo = std::min(lo, s.loads().cl), hi = std::max(hi, s.loads().cl);
          mlo = std::min(mlo, s.loads().cm_quarter), mhi = std::max(mhi, s.loads().cm_quarter);
        }
      }
      d.wall.push_back(seconds_since(t0) / 2.0);
      d.cl_amp = 0.5 * (hi - lo);
      d.cm_amp = 0.5 * (mhi - mlo);
      d.cl_harmonic = std::abs(analysis::first_harmonic(tbar, cl));
      d.cm_harmonic = std::abs(analysis::first_harmonic(tbar, cm));
      d.iterations = its / (2.0 * d.steps);
      d.drop_min = dmin;
    }
  for (const Dual& d : dual)
    std::printf(
        "CT5 dual time, paper mesh, %s: %.2f s per cycle, %.1f iterations per step, smallest drop %.2f "
        "orders, cycle 2 Cl amplitude %.5f Cm amplitude %.5f (half the samples' range), first harmonics Cl "
        "%.6f Cm %.6f (median of %zu)\n",
        d.name, median(d.wall), d.iterations, d.drop_min, d.cl_amp, d.cm_amp, d.cl_harmonic, d.cm_harmonic,
        d.wall.size());
  std::vector<double> explicit_cycle;
  long steps_per_cycle = 0;
  for (int r = 0; r < std::max(1, runs / 2); ++r) {
    flow::EulerSolver s(naca0012, paper, o);
    s.copy_flow_from(start);
    steps_per_cycle = static_cast<long>(std::ceil(period / s.explicit_time_step()));
    const double dt = period / steps_per_cycle;
    const int measured = 1000;
    const Timer t0;
    for (int n = 0; n < measured; ++n)
      s.step_explicit(dt, [&](const flow::StageInfo& st) { return ct5_pose(st.t_stage); });
    explicit_cycle.push_back(seconds_since(t0) * static_cast<double>(steps_per_cycle) / measured);
  }
  std::printf(
      "CT5 explicit (%ld steps per cycle), paper mesh: %.1f s per cycle (from 1000 steps, median of %zu)\n",
      steps_per_cycle, median(explicit_cycle), explicit_cycle.size());
  return 0;
}
