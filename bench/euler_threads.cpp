// numerics.threads 2 against 1 on one run (issue 16 item 4): wall time of the same run on the
// server's thread pool (server/parallel/row_thread_pool.hpp) and serially, interleaved run by run
// (the machine is shared: the ratio of each round is the figure to trust), medians of several.
//   1. NACA 0012 M 0.80 alpha 1.25, paper mesh, multigrid (4 levels, W), 6 orders;
//   2. AGARD CT5, paper mesh, dual time with multigrid to a 2-order inner drop, 40 steps, one cycle.
// Each pair also checks that both runs ended on the same bits (the state vector and the loads).
// The machine is shared: each report gives the load average, the two-core capacity of the
// moment (two threads' work against one's; 2.0 = a free second core) and the pool's hand-out
// cost and the cost of reading a block the other core wrote (which say whether the two cores share
// a cache); --capacity prints only the capacity, --regime only those two costs
// (to wait for a quiet moment).
// Usage: bench_euler_threads [--runs N] [--threads T] [--min-nodes K] [--capacity | --regime]
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "engine/flow/euler_solver.hpp"
#include "server/parallel/row_thread_pool.hpp"

using namespace flutterlab;
using Clock = std::chrono::steady_clock;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
std::string load_average() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

const geometry::Airfoil naca0012 = geometry::Airfoil::from_name("NACA0012");

struct Outcome {
  std::vector<flow::Conserved> U;
  double cl = 0;
  int iterations = 0;
};

Outcome steady(ParallelRows* parallel) {
  flow::SolverOptions o;
  o.freestream = {0.80, 1.25 * deg_to_rad};
  o.hinge_x = 0.75;
  o.multigrid.levels = 4;
  o.parallel = parallel;
  flow::EulerSolver s(naca0012, mesh::o_mesh_preset("paper"), o);
  flow::SteadyControls c;
  c.residual_drop_orders = 6.0;
  const flow::SteadyResult r = s.solve_steady(c, {});
  return {s.state(), s.loads().cl, r.iterations};
}

struct Ct5 {
  flow::SolverOptions o;
  std::unique_ptr<flow::EulerSolver> start;
  double omega = 0, period = 0;
  mesh::SectionPose pose(double t) const {
    mesh::SectionPose p;
    p.alpha = (0.016 + 2.51 * std::sin(omega * t)) * deg_to_rad;
    return p;
  }
  Ct5() {
    const double mach = 0.755, k = 0.0814;
    omega = 2.0 * k * mach;
    period = 2.0 * pi / omega;
    o.freestream = {mach, 0.0};
    o.pitch_axis_x = 0.25;
    o.hinge_x = 0.75;
    o.multigrid.levels = 4;
    start = std::make_unique<flow::EulerSolver>(naca0012, mesh::o_mesh_preset("paper"), o);
    start->set_pose(pose(0.0));
    flow::SteadyControls sc;
    sc.residual_drop_orders = 6.0;
    start->solve_steady(sc, {});
  }
  Outcome run(ParallelRows* parallel) const {
    flow::SolverOptions od = o;
    od.parallel = parallel;
    flow::EulerSolver s(naca0012, mesh::o_mesh_preset("paper"), od);
    s.copy_flow_from(*start);
    const int steps = 40;
    const double dt = period / steps;
    int its = 0;
    for (int n = 1; n <= steps; ++n) {
      const mesh::SectionPose target = pose(n * dt);
      its +=
          s.step_dual_time(dt, {50, 2.0}, [&](const flow::SubiterationInfo&) { return target; }).iterations;
    }
    return {s.state(), s.loads().cl, its};
  }
};

// How much of a second core this process gets now: the work two threads of plain arithmetic do in
// 0.3 s against one thread's (2.0: two free cores; 1.0: the machine's other load takes the second).
double two_core_capacity() {
  auto work = [](double seconds) {
    const auto end = Clock::now() + std::chrono::duration<double>(seconds);
    long n = 0;
    volatile double x = 1.0;
    while (Clock::now() < end)
      for (int k = 0; k < 10000; ++k, ++n) x = x * 1.0000001 + 1e-9;
    return static_cast<double>(n);
  };
  const double one = work(0.3);
  double a = 0, b = 0;
  std::thread t([&] { a = work(0.3); });
  b = work(0.3);
  t.join();
  return (a + b) / one;
}

// What handing one loop to the pool costs now: microseconds per run() of a loop of two chunks of
// 64 additions each (the caller's and a worker's), over 20,000 loops. It is a round trip of a
// cache line between the two cores, so it says where the machine has put them: about 0.05-0.3 us
// when they share a cache, about 1 us when not (docs/engine.md, "Threads").
double hand_out_us(ParallelRows& pool) {
  std::vector<double> a(128, 1.0);
  auto f = [&](int, int begin, int end) {
    for (int k = begin; k < end; ++k) a[static_cast<std::size_t>(k)] += 1.0;
  };
  const int loops = 20000;
  const auto t0 = Clock::now();
  for (int k = 0; k < loops; ++k) pool.run(128, 2, ChunkFunction(f));
  return 1e6 * std::chrono::duration<double>(Clock::now() - t0).count() / loops;
}

// What reading a block the other core just wrote costs now: microseconds per 8-KB block (two rows
// of the paper mesh's 128 nodes, one component: a chunk's halo of one array), and nanoseconds per
// 64-byte line. Each round is two loops of two chunks on a pool that does not steal (each chunk on
// its own thread): the worker writes its block, then the caller sums the worker's block, against
// the same rounds with the caller summing a block of its own. The residual's chunks read a few such
// blocks of the rows beside theirs at every pass (docs/engine.md, "Threads").
struct RemoteRead {
  double block_us = 0.0;
  double line_ns() const { return 1e3 * block_us / (8192.0 / 64.0); }
};
RemoteRead remote_read_cost() {
  server::RowThreadPool pool(2, 1, false);
  std::vector<double> theirs(1024, 1.0), mine(1024, 1.0);
  double sink = 0.0;
  auto rounds = [&](bool remote) {
    auto write = [&](int c, int, int) {
      std::vector<double>& v = c == 1 ? theirs : mine;
      for (double& x : v) x += 1.0;
    };
    auto read = [&](int c, int, int) {
      if (c != 0) return;
      const std::vector<double>& v = remote ? theirs : mine;
      double t = 0.0;
      for (double x : v) t += x;
      sink += t;
    };
    const int n = 20000;
    const auto t0 = Clock::now();
    for (int k = 0; k < n; ++k) {
      pool.run(2, 2, ChunkFunction(write));
      pool.run(2, 2, ChunkFunction(read));
    }
    return 1e6 * std::chrono::duration<double>(Clock::now() - t0).count() / n;
  };
  rounds(true);  // warm up
  std::vector<double> extra;
  for (int r = 0; r < 5; ++r) extra.push_back(rounds(true) - rounds(false));
  RemoteRead out;
  out.block_us = std::max(0.0, median(extra));
  if (sink < 0.0) std::printf("%g", sink);  // keeps the sums
  return out;
}

// A serial executor that splits like a two-thread pool and times each chunk: what two free cores
// could do with the run, T - (time in split loops) + (the longer chunk of each loop), before the
// cost of handing the loops out (measured: about a microsecond a loop on the shared machine).
class TimingRows final : public ParallelRows {
 public:
  TimingRows(int threads, int min_nodes) : threads_(threads), min_nodes_(min_nodes) {}
  int concurrency() const override { return threads_; }
  int min_nodes_per_chunk() const override { return min_nodes_; }
  void run(int n, int chunks, ChunkFunction f) override {
    double longest = 0.0;
    for (int c = 0; c < chunks; ++c) {
      const auto t0 = Clock::now();
      f(c, chunk_begin(n, c, chunks), chunk_begin(n, c + 1, chunks));
      const double t = std::chrono::duration<double>(Clock::now() - t0).count();
      in_loops += t;
      longest = std::max(longest, t);
    }
    critical += longest;
    ++loops;
  }
  double in_loops = 0.0, critical = 0.0;
  long loops = 0;

 private:
  int threads_, min_nodes_;
};

}  // namespace

int main(int argc, char** argv) {
  int runs = 5, threads = 2, min_nodes = default_min_nodes_per_chunk;
  for (int k = 1; k < argc; ++k)
    if (std::strcmp(argv[k], "--runs") == 0 && k + 1 < argc)
      runs = std::max(1, std::atoi(argv[++k]));
    else if (std::strcmp(argv[k], "--threads") == 0 && k + 1 < argc)
      threads = std::max(1, std::atoi(argv[++k]));
    else if (std::strcmp(argv[k], "--min-nodes") == 0 && k + 1 < argc)
      min_nodes = std::max(1, std::atoi(argv[++k]));
    else if (std::strcmp(argv[k], "--capacity") == 0) {  // only the two-core capacity of the moment
      std::printf("%.2f\n", two_core_capacity());
      return 0;
    } else if (std::strcmp(argv[k], "--regime") == 0) {  // only the hand-out and remote-read costs
      // The hand-out as automatic threads see it: the adaptive pool's own probe at its first loop.
      server::AdaptiveSplit rule;
      rule.on = true;
      server::RowThreadPool adaptive(2, 1, true, rule);
      auto nothing = [](int, int, int) {};
      adaptive.run(2, 2, ChunkFunction(nothing));
      const RemoteRead remote = remote_read_cost();
      std::printf("hand-out %.2f us a loop (automatic threads split: %s); 8 KB of the other core's %.2f us\n",
                  adaptive.last_hand_out_us(), adaptive.splitting() ? "yes" : "no", remote.block_us);
      return 0;
    }
  server::RowThreadPool pool(threads, min_nodes);
  const RemoteRead remote = remote_read_cost();
  std::printf(
      "cores available %d; load average before: %s; two-core capacity %.2f; hand-out %.2f us a loop; "
      "a block of 8 KB the other core wrote %.2f us to read (%.0f ns a line)\n",
      server::available_cores(), load_average().c_str(), two_core_capacity(), hand_out_us(pool),
      remote.block_us, remote.line_ns());
  const Ct5 ct5;
  struct Case {
    const char* name;
    std::function<Outcome(ParallelRows*)> run;
    std::vector<double> wall1, wallT, cpu1, cpuT, ratio;
    bool same = true;
    int iterations = 0;
  };
  std::vector<Case> cases = {
      {"steady NACA 0012 M 0.80 a 1.25, paper mesh, multigrid, 6 orders", steady, {}, {}, {}, {}, {}},
      {"CT5 dual time, paper mesh, multigrid to 2 orders, 40 steps (one cycle)",
       [&](ParallelRows* p) { return ct5.run(p); },
       {},
       {},
       {},
       {},
       {}}};
  for (int r = 0; r < runs; ++r)
    for (Case& c : cases) {
      auto timed = [&](ParallelRows* p, std::vector<double>& wall, std::vector<double>& cpu) {
        const double c0 = cpu_seconds();
        const auto t0 = Clock::now();
        Outcome o = c.run(p);
        wall.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
        cpu.push_back(cpu_seconds() - c0);
        return o;
      };
      // Alternate which goes first, so a change of the machine's load does not favour one.
      Outcome a, b;
      if (r % 2 == 0) {
        a = timed(nullptr, c.wall1, c.cpu1);
        b = timed(&pool, c.wallT, c.cpuT);
      } else {
        b = timed(&pool, c.wallT, c.cpuT);
        a = timed(nullptr, c.wall1, c.cpu1);
      }
      c.ratio.push_back(c.wall1.back() / c.wallT.back());
      c.iterations = a.iterations;
      c.same = c.same && a.iterations == b.iterations && a.cl == b.cl && a.U.size() == b.U.size() &&
               std::memcmp(a.U.data(), b.U.data(), a.U.size() * sizeof(flow::Conserved)) == 0;
      std::printf("  round %d, %s: 1 thread %.3f s, %d threads %.3f s, ratio %.2f\n", r + 1, c.name,
                  c.wall1.back(), threads, c.wallT.back(), c.ratio.back());
    }
  std::printf("threads 1 against %d (min %d nodes per chunk), medians of %d runs, wall seconds:\n", threads,
              min_nodes, runs);
  for (const Case& c : cases)
    std::printf(
        "%s (%d iterations): 1 thread %.3f s (cpu %.3f) | %d threads %.3f s (cpu %.3f) | ratio of medians "
        "%.2fx, median of ratios %.2fx | same bits: %s\n",
        c.name, c.iterations, median(c.wall1), median(c.cpu1), threads, median(c.wallT), median(c.cpuT),
        median(c.wall1) / median(c.wallT), median(c.ratio), c.same ? "yes" : "NO");
  // The split's own limit, from one serial run per case timed chunk by chunk.
  for (Case& c : cases) {
    TimingRows timing(threads, min_nodes);
    const auto t0 = Clock::now();
    c.run(&timing);
    const double total = std::chrono::duration<double>(Clock::now() - t0).count();
    const double two = total - timing.in_loops + timing.critical;
    std::printf(
        "%s: split loops %.0f %% of the serial run (%ld loops, %.1f us each on average); on %d free cores "
        "at most %.2fx before the hand-out cost (%.2fx at 1 us a loop)\n",
        c.name, 100.0 * timing.in_loops / total, timing.loops, 1e6 * timing.in_loops / timing.loops, threads,
        total / two, total / (two + 1e-6 * timing.loops));
  }
  std::printf("load average after: %s; two-core capacity %.2f; hand-out %.2f us a loop\n",
              load_average().c_str(), two_core_capacity(), hand_out_us(pool));
  bool all_same = true;
  for (const Case& c : cases) all_same = all_same && c.same;
  return all_same ? 0 : 1;
}
