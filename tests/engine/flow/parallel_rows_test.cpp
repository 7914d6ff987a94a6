// The solver's loops split over grid rows (engine/core/parallel_rows.hpp) on the server's thread
// pool give the serial bits for any thread count: steady single grid and multigrid, explicit and
// dual-time steps, and a trial sub-iteration, on 1, 2 and 3 threads (3: an odd split of the 16
// rings of the coarse mesh, and of every multigrid level, the pools splitting down to one node
// per chunk, each chunk on its own thread). States are compared with memcmp, loads with ==: no
// tolerance.
#include "engine/core/parallel_rows.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <thread>
#include <vector>

#include "engine/flow/euler_solver.hpp"
#include "engine/flow/residual_smoothing.hpp"
#include "engine/mesh/deformation.hpp"
#include "server/parallel/row_thread_pool.hpp"
#include "tests/engine/flow/flow_test_airfoil.hpp"

namespace flutterlab::flow {
namespace {

SolverOptions options(int levels, ParallelRows* parallel) {
  SolverOptions o;
  o.freestream = {0.8, 1.25 * deg_to_rad};
  o.hinge_x = 0.75;
  o.pitch_axis_x = 0.25;
  o.multigrid.levels = levels;
  o.parallel = parallel;
  return o;
}

mesh::SectionPose pose_at(double t) {
  mesh::SectionPose p;
  p.alpha = 0.5 * std::sin(0.12 * t) * deg_to_rad;
  p.xi = 0.01 * std::sin(0.12 * t);
  p.beta = 0.3 * std::sin(0.12 * t) * deg_to_rad;
  return p;
}

// What a run ended with: the state and the loads.
struct Outcome {
  std::vector<Conserved> U;
  SectionLoads loads;
  std::vector<double> residuals;  // the steady RMS history, or the inner drops of dual time
};

void expect_same_bits(const Outcome& a, const Outcome& b, const char* what, int threads) {
  SCOPED_TRACE(std::string(what) + " on " + std::to_string(threads) + " threads");
  ASSERT_EQ(a.U.size(), b.U.size());
  EXPECT_EQ(std::memcmp(a.U.data(), b.U.data(), a.U.size() * sizeof(Conserved)), 0);
  EXPECT_EQ(a.loads.cl, b.loads.cl);
  EXPECT_EQ(a.loads.cd, b.loads.cd);
  EXPECT_EQ(a.loads.cm_quarter, b.loads.cm_quarter);
  EXPECT_EQ(a.loads.ch, b.loads.ch);
  ASSERT_EQ(a.residuals.size(), b.residuals.size());
  for (std::size_t k = 0; k < a.residuals.size(); ++k) EXPECT_EQ(a.residuals[k], b.residuals[k]) << k;
}

// Each run from uniform flow, on the coarse mesh (64 x 16; multigrid 64 x 16, 32 x 9, 16 x 5).
Outcome steady(int levels, ParallelRows* parallel, int iterations) {
  EulerSolver s(naca0012, mesh::o_mesh_preset("coarse"), options(levels, parallel));
  SteadyControls c;
  c.max_iterations = iterations;
  c.residual_drop_orders = 20.0;
  const SteadyResult r = s.solve_steady(c, {});
  Outcome o{s.state(), s.loads(), {}};
  for (const auto& [it, rms] : r.history) o.residuals.push_back(rms);
  return o;
}

Outcome explicit_steps(ParallelRows* parallel) {
  EulerSolver s(naca0012, mesh::o_mesh_preset("coarse"), options(1, parallel));
  SteadyControls c;
  c.max_iterations = 60;
  s.solve_steady(c, {});
  const double dt = s.explicit_time_step();
  for (int n = 0; n < 6; ++n) s.step_explicit(dt, [](const StageInfo& st) { return pose_at(st.t_stage); });
  return {s.state(), s.loads(), {}};
}

Outcome dual_time_steps(int levels, ParallelRows* parallel) {
  EulerSolver s(naca0012, mesh::o_mesh_preset("coarse"), options(levels, parallel));
  SteadyControls c;
  c.max_iterations = 30;
  s.solve_steady(c, {});
  Outcome o;
  const double dt = 0.5;
  for (int n = 1; n <= 3; ++n) {
    const mesh::SectionPose target = pose_at(n * dt);
    const InnerConvergence ic =
        s.step_dual_time(dt, {8, 0.0}, [&](const SubiterationInfo&) { return target; });
    o.residuals.push_back(ic.drop_orders);
  }
  const SectionLoads trial = s.trial_subiteration(dt, pose_at(4 * dt));
  o.residuals.push_back(trial.cl);
  o.residuals.push_back(trial.cm_ea);
  o.U = s.state();
  o.loads = s.loads();
  return o;
}

class ThreadCounts : public ::testing::TestWithParam<int> {};

TEST_P(ThreadCounts, SteadySingleGridIsBitIdenticalToSerial) {
  const int threads = GetParam();
  server::RowThreadPool pool(threads, 1, false);
  expect_same_bits(steady(1, nullptr, 80), steady(1, &pool, 80), "steady single grid", threads);
}

TEST_P(ThreadCounts, SteadyMultigridIsBitIdenticalToSerial) {
  const int threads = GetParam();
  server::RowThreadPool pool(threads, 1, false);
  expect_same_bits(steady(3, nullptr, 12), steady(3, &pool, 12), "steady multigrid", threads);
}

TEST_P(ThreadCounts, ExplicitStepsAreBitIdenticalToSerial) {
  const int threads = GetParam();
  server::RowThreadPool pool(threads, 1, false);
  expect_same_bits(explicit_steps(nullptr), explicit_steps(&pool), "explicit steps", threads);
}

TEST_P(ThreadCounts, DualTimeStepsAreBitIdenticalToSerial) {
  const int threads = GetParam();
  server::RowThreadPool pool(threads, 1, false);
  expect_same_bits(dual_time_steps(1, nullptr), dual_time_steps(1, &pool), "dual time, single grid", threads);
  expect_same_bits(dual_time_steps(3, nullptr), dual_time_steps(3, &pool), "dual time, multigrid", threads);
}

INSTANTIATE_TEST_SUITE_P(ParallelRows, ThreadCounts, ::testing::Values(1, 2, 3));

TEST(ParallelRows, TheDefaultPoolSplitsByWorkAndGivesTheSameBits) {
  // The pool as the server makes it (128 nodes per chunk at least): the coarse mesh's 1,024 nodes
  // in three chunks, its 32 x 9 level in two, its 16 x 5 level serial.
  server::RowThreadPool pool(3);
  EXPECT_EQ(row_chunks(&pool, 16, 64), 3);
  EXPECT_EQ(row_chunks(&pool, 9, 32), 2);
  EXPECT_EQ(row_chunks(&pool, 5, 16), 1);
  EXPECT_EQ(row_chunks(nullptr, 32, 128), 1);
  expect_same_bits(steady(3, nullptr, 12), steady(3, &pool, 12), "steady multigrid, default pool", 3);
}

TEST(ParallelRows, ChunksCoverTheRangeOnceInOrder) {
  for (int threads : {1, 2, 3, 5}) {
    server::RowThreadPool pool(threads, 1);
    for (int n : {1, 2, 5, 16, 17}) {
      const int chunks = std::min(threads, n);
      std::vector<int> owner(static_cast<std::size_t>(n), -1), begins(static_cast<std::size_t>(chunks), -1);
      auto mark = [&](int chunk, int b, int e) {
        begins[static_cast<std::size_t>(chunk)] = b;
        for (int i = b; i < e; ++i) owner[static_cast<std::size_t>(i)] = chunk;
      };
      pool.run(n, chunks, ChunkFunction(mark));
      for (int c = 0; c < chunks; ++c) {
        EXPECT_EQ(begins[static_cast<std::size_t>(c)], n * c / chunks);
        for (int i = n * c / chunks; i < n * (c + 1) / chunks; ++i)
          EXPECT_EQ(owner[static_cast<std::size_t>(i)], c) << n;
      }
    }
  }
}

TEST(ParallelRows, ResidualSmoothingIsBitIdenticalOnAnySplit) {
  const int ni = 64, nj = 16;
  std::vector<Conserved> R(static_cast<std::size_t>(ni * nj));
  for (std::size_t k = 0; k < R.size(); ++k)
    for (int q = 0; q < 4; ++q) R[k][q] = std::sin(0.37 * static_cast<double>(k) + q) + 0.01 * q;
  const ResidualSmoothing smoothing(ni, nj, 0.6);
  std::vector<Conserved> serial = R;
  smoothing.apply(serial);
  for (int threads : {2, 3}) {
    server::RowThreadPool pool(threads, 1, false);
    std::vector<Conserved> split = R;
    smoothing.apply(split, &pool);
    EXPECT_EQ(std::memcmp(serial.data(), split.data(), R.size() * sizeof(Conserved)), 0) << threads;
  }
}

// The node work a caller fuses into the residual's passes (EulerResidual::RowWork): `before` sees
// every row once, ahead of the residual's reading of it (what it writes into U is what the
// residual evaluates), and `after` every row once, with the rows' final balances. On 1, 2 and 3
// threads, a chunk per row pair at the finest split.
TEST(ParallelRows, WorkFusedIntoTheResidualRunsOnceOnEveryRowAroundItsEvaluation) {
  const mesh::OMesh m = mesh::make_o_mesh(naca0012, mesh::o_mesh_preset("coarse"));
  const mesh::EdgeTopology t = mesh::make_edge_topology(m);
  const std::vector<Vec2>& x = m.nodes();
  const mesh::FaceGeometry g = mesh::compute_face_geometry(m, t, x);
  const int ni = m.ni(), nj = m.nj();
  std::vector<Conserved> start, target;
  for (const Vec2& p : x) {
    const double bump = std::exp(-std::hypot(p.x(), p.y()));
    start.push_back(conserved(1.0, 0.8, 0.0, 1.0 / gamma_gas));
    target.push_back(conserved(1.0 + 0.2 * bump, 0.8 - 0.3 * bump * std::cos(3.0 * p.y()),
                               0.1 * bump * std::sin(2.0 * p.x()), 1.0 / gamma_gas * (1.0 + 0.3 * bump)));
  }
  const EulerResidual plain(m, t, ResidualOptions{}, Freestream{0.8, 0.0});
  Residual expected;
  plain.evaluate(target, g, true, expected);
  for (int threads : {1, 2, 3}) {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    server::RowThreadPool pool(threads, 1, false);
    EulerResidual residual(m, t, ResidualOptions{}, Freestream{0.8, 0.0});
    residual.set_parallel(&pool);
    std::vector<Conserved> U = start;
    std::vector<int> before_calls(static_cast<std::size_t>(nj), 0), after_calls(before_calls);
    std::vector<Conserved> seen(U.size());
    Residual out;
    auto before = [&](int, int j0, int j1) {
      for (int j = j0; j < j1; ++j) {
        ++before_calls[static_cast<std::size_t>(j)];
        for (int i = 0; i < ni; ++i) U[m.node(i, j)] = target[m.node(i, j)];
      }
    };
    auto after = [&](int, int j0, int j1) {
      for (int j = j0; j < j1; ++j) {
        ++after_calls[static_cast<std::size_t>(j)];
        for (int i = 0; i < ni; ++i) seen[m.node(i, j)] = out.flux[m.node(i, j)];
      }
    };
    const ChunkFunction b(before), a(after);
    residual.evaluate(U, g, true, out, true, {&b, &a});
    EXPECT_EQ(before_calls, std::vector<int>(static_cast<std::size_t>(nj), 1));
    EXPECT_EQ(after_calls, std::vector<int>(static_cast<std::size_t>(nj), 1));
    EXPECT_EQ(std::memcmp(out.flux.data(), expected.flux.data(), U.size() * sizeof(Conserved)), 0);
    EXPECT_EQ(std::memcmp(out.dissipation.data(), expected.dissipation.data(), U.size() * sizeof(Conserved)),
              0);
    EXPECT_EQ(std::memcmp(seen.data(), expected.flux.data(), U.size() * sizeof(Conserved)), 0);
  }
}

// The mesh motion of a dual-time sub-iteration (normals, sweeps, dual areas of the moving mesh) is
// the serial one to the bit on 2 and 3 threads, split down to a row per chunk.
TEST(ParallelRows, MovingFacesAreBitIdenticalOnAnySplit) {
  const auto af = geometry::Airfoil::from_name("NACA64A006");
  const mesh::OMesh m = mesh::make_o_mesh(af, mesh::o_mesh_preset("coarse"));
  const mesh::EdgeTopology t = mesh::make_edge_topology(m);
  const mesh::MeshDeformer d(m, af, {0.4, 0.75});
  const std::vector<Vec2> x0 = d.positions({0.02, 0.03, 0.05}), x1 = d.positions({-0.05, 0.10, -0.12});
  mesh::MovingFaces serial;
  mesh::compute_moving_faces(m, t, x0, x1, 0.3, mesh::NormalsAt::end, serial);
  auto same = [](const auto& a, const auto& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0;
  };
  for (int threads : {2, 3}) {
    server::RowThreadPool pool(threads, 1, false);
    mesh::MovingFaces split;
    mesh::compute_moving_faces(m, t, x0, x1, 0.3, mesh::NormalsAt::end, split, &pool);
    EXPECT_TRUE(same(serial.areas, split.areas)) << threads;
    EXPECT_TRUE(same(serial.faces.edge_normal, split.faces.edge_normal)) << threads;
    EXPECT_TRUE(same(serial.faces.edge_sweep, split.faces.edge_sweep)) << threads;
    EXPECT_TRUE(same(serial.faces.wall_normal, split.faces.wall_normal)) << threads;
    EXPECT_TRUE(same(serial.faces.wall_sweep, split.faces.wall_sweep)) << threads;
    EXPECT_TRUE(same(serial.faces.far_normal, split.faces.far_normal)) << threads;
    EXPECT_TRUE(same(serial.faces.far_sweep, split.faces.far_sweep)) << threads;
  }
}

TEST(ParallelRows, ThreadsForARun) {
  // Automatic: the cores the workers leave the run, on an adaptive pool.
  EXPECT_EQ(server::threads_for_run(0, 1, 2), 2);
  EXPECT_EQ(server::threads_for_run(0, 2, 2), 1);
  EXPECT_EQ(server::threads_for_run(0, 3, 8), 2);
  EXPECT_EQ(server::threads_for_run(0, 16, 8), 1);
  EXPECT_TRUE(server::adaptive_rows(0).on);
  EXPECT_EQ(server::adaptive_rows(0).hand_out_limit_us, 0.6);
  EXPECT_EQ(server::threads_for_run(1, 1, 8), 1);   // serial asked
  EXPECT_EQ(server::threads_for_run(4, 4, 8), 4);   // asked: whatever the workers
  EXPECT_EQ(server::threads_for_run(64, 1, 8), 8);  // never more than the cores
  EXPECT_FALSE(server::adaptive_rows(1).on);
  EXPECT_FALSE(server::adaptive_rows(2).on);
  EXPECT_GE(server::available_cores(), 1);
}

// An adaptive pool splits while its probe finds the hand-out under the limit, and otherwise runs
// every chunk in the caller, each once, in order. The limits here force the verdict: no round
// trip takes 10^9 us (the probe given 10 s, so that a loaded machine cannot end it early), and
// none takes less than 0.
server::AdaptiveSplit forced(double limit_us) {
  server::AdaptiveSplit a;
  a.on = true;
  a.hand_out_limit_us = limit_us;
  a.probe_budget = std::chrono::seconds(10);
  return a;
}

std::vector<std::thread::id> chunk_threads(server::RowThreadPool& pool, int n, int chunks,
                                           std::vector<int>& owner) {
  std::vector<std::thread::id> ran(static_cast<std::size_t>(chunks));
  owner.assign(static_cast<std::size_t>(n), -1);
  auto mark = [&](int chunk, int b, int e) {
    ran[static_cast<std::size_t>(chunk)] = std::this_thread::get_id();
    for (int i = b; i < e; ++i) owner[static_cast<std::size_t>(i)] = chunk;
  };
  pool.run(n, chunks, ChunkFunction(mark));
  return ran;
}

TEST(ParallelRows, AnAdaptivePoolSplitsOnlyWhileItsProbeFindsTheHandOutCheap) {
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<int> owner;
  server::RowThreadPool cheap(2, 1, false, forced(1e9));
  for (int k = 0; k < 3; ++k) {
    const std::vector<std::thread::id> ran = chunk_threads(cheap, 17, 2, owner);
    EXPECT_EQ(ran[0], caller);
    EXPECT_NE(ran[1], caller);  // the worker's (the pool does not steal)
  }
  EXPECT_TRUE(cheap.splitting());
  EXPECT_EQ(cheap.probes(), 1);  // at the first loop, then once a second
  EXPECT_GT(cheap.last_hand_out_us(), 0.0);

  server::RowThreadPool dear(2, 1, false, forced(0.0));
  for (int k = 0; k < 3; ++k) {
    const std::vector<std::thread::id> ran = chunk_threads(dear, 17, 2, owner);
    EXPECT_EQ(ran[0], caller);
    EXPECT_EQ(ran[1], caller);
    for (int i = 0; i < 17; ++i) EXPECT_EQ(owner[static_cast<std::size_t>(i)], i < 8 ? 0 : 1) << i;
  }
  EXPECT_FALSE(dear.splitting());
  EXPECT_EQ(dear.probes(), 1);

  // A probe that runs out of its budget (a worker kept off its core) does not split, however
  // cheap the loops it did time.
  server::AdaptiveSplit no_time = forced(1e9);
  no_time.probe_budget = std::chrono::microseconds(0);
  server::RowThreadPool starved(2, 1, false, no_time);
  EXPECT_EQ(chunk_threads(starved, 17, 2, owner)[1], caller);
  EXPECT_FALSE(starved.splitting());

  server::RowThreadPool fixed(2, 1, false);  // not adaptive: always splits, never probes
  EXPECT_NE(chunk_threads(fixed, 17, 2, owner)[1], caller);
  EXPECT_EQ(fixed.probes(), 0);
}

TEST(ParallelRows, AnAdaptivePoolGivesTheSerialBitsEitherWay) {
  for (double limit : {1e9, 0.0}) {
    server::RowThreadPool pool(2, 1, true, forced(limit));
    expect_same_bits(dual_time_steps(3, nullptr), dual_time_steps(3, &pool), "dual time, multigrid, adaptive",
                     2);
  }
}

}  // namespace
}  // namespace flutterlab::flow
