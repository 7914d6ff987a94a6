#pragma once
// The engine's ParallelRows (engine/core/parallel_rows.hpp) on threads: the caller plus
// threads - 1 threads of the pool's own, kept for the pool's life. The solver hands it dozens of
// short loops per pseudo-time step (a few to a hundred microseconds each), so:
//  - chunk c of a loop belongs to thread c (the caller: 0), so a thread keeps working on the same
//    rows from loop to loop and finds them in its own cache; but a chunk is claimed, not handed
//    over: a thread that finished its own takes any chunk whose owner has not started it, so a
//    worker the scheduler has not run (a shared, loaded machine) delays a loop by nothing, never
//    by a time slice; which thread runs a chunk does not matter to the result (a chunk's scratch
//    is the chunk's, the arithmetic the serial code's);
//  - a worker spins for a few milliseconds after a loop before it sleeps on a condition
//    variable, so a loop costs a microsecond or two to hand out instead of the tens a wake-up takes.
//
// An adaptive pool (automatic threads, numerics.threads 0) uses its workers only while they pay:
// about once a second it times a few hundred trivial loops of two chunks, the caller waiting for
// the worker's (the round trip of a cache line between the cores, plus the scheduler's delay when
// the other core is busy), and while that stays under AdaptiveSplit::hand_out_limit_us it splits the
// loops as above; otherwise it runs every chunk of a loop in the caller, one after the other. The
// host of the 2-core virtual machine moves its vCPUs between a shared cache (0.05-0.3 us a loop;
// two threads 1.33-1.46x of one) and separate caches (1.0-1.9 us; two threads 0.64-0.72x) within
// seconds (docs/engine.md, "Threads"). Either way every chunk runs once, so the bits do not change.
//
// One caller at a time (the engine's run is single-threaded), and no run() from inside a chunk.
// One pool per run: the CLI's `flutterlab run` and each job of the local worker pool make one
// (threads_for_run below); the engine only sees it through RunControl::parallel.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

#include "engine/core/parallel_rows.hpp"

namespace flutterlab::server {

/// An adaptive pool's rule: split while a loop's hand-out costs less than `hand_out_limit_us`,
/// measured again every probe_interval by a probe that gives up (and does not split) after
/// `probe_budget`.
struct AdaptiveSplit {
  bool on = false;
  double hand_out_limit_us = 0.6;
  std::chrono::microseconds probe_budget{3000};
};
inline constexpr std::chrono::milliseconds adaptive_probe_interval{1000};

class RowThreadPool final : public ParallelRows {
 public:
  static constexpr int max_threads = 32;
  /// threads >= 1 (below 1: 1; at most max_threads); 1 runs every loop in the caller. min_nodes_per_chunk:
  /// see ParallelRows (tests take 1, to split even the coarsest multigrid level). Without `steal`
  /// every chunk runs on its own thread (tests: so each chunk's work really is on another thread).
  /// `adaptive.on`: split only while the probe above finds the hand-out cheap.
  explicit RowThreadPool(int threads, int min_nodes_per_chunk = default_min_nodes_per_chunk,
                         bool steal = true, AdaptiveSplit adaptive = {});
  ~RowThreadPool() override;
  RowThreadPool(const RowThreadPool&) = delete;
  RowThreadPool& operator=(const RowThreadPool&) = delete;

  int concurrency() const override { return threads_; }
  int min_nodes_per_chunk() const override { return min_nodes_; }
  void run(int n, int chunks, ChunkFunction f) override;

  /// Adaptive: whether loops are split now (the last probe's verdict), the probes so far and the
  /// last one's hand-out in microseconds. A pool that is not adaptive always splits.
  bool splitting() const { return splitting_; }
  long probes() const { return probes_; }
  double last_hand_out_us() const { return last_hand_out_us_; }

 private:
  void worker(int index);
  /// Claims (own chunk first, then with `steal` any unclaimed) and runs chunks of the current loop.
  void take_chunks(int own, bool steal);
  /// Hands the loop out to the threads and waits for every chunk (the caller steals with `steal`).
  void split(int n, int chunks, const ChunkFunction& f, bool steal);
  /// Times trivial loops the caller cannot finish alone and sets splitting_.
  void probe();

  int threads_, min_nodes_;
  bool steal_;
  AdaptiveSplit adaptive_;
  // Adaptive state (the caller's alone).
  bool splitting_ = true;
  long calls_ = 0, probes_ = 0;
  double last_hand_out_us_ = 0.0;
  std::chrono::steady_clock::time_point next_probe_{};
  std::vector<std::thread> workers_;
  // The current loop: (run id << 40) | (chunks << 32) | mask of the chunks claimed. f_ and n_ are
  // written by the caller before the word names the run, and read by a thread only after it
  // claimed a chunk of that run (so before the run can end).
  alignas(64) std::atomic<std::uint64_t> loop_{0};
  alignas(64) std::atomic<int> done_{0};  // chunks of the current loop finished
  const ChunkFunction* f_ = nullptr;
  int n_ = 0;
  std::uint64_t run_ = 0;  // the caller's count of loops
  std::atomic<int> sleepers_{0};
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
};

/// The cores this process may run on (its CPU affinity: taskset, a Slurm allocation), at least 1.
int available_cores();

/// The threads one run gets: `requested` (the case's numerics.threads) when above 0, never more
/// than `cores` (more threads than cores only wait for each other); automatic (0) the cores a pool
/// of `workers` leaves each run, max(1, cores / workers), on an adaptive pool (adaptive_rows).
int threads_for_run(int requested, int workers, int cores = available_cores());
/// The adaptive rule of the pool of a run that asked for `requested` threads: on for automatic (0).
inline AdaptiveSplit adaptive_rows(int requested) {
  AdaptiveSplit a;
  a.on = requested <= 0;
  return a;
}

/// The threads one run gets for its independent whole runs (RunControl::tasks: the reduced-order
/// identification's pulse runs), which do pay on two cores: `requested` when above 0 (at most
/// `cores`), automatic (0) the cores a pool of `workers` leaves each run, max(1, cores / workers).
int tasks_for_run(int requested, int workers, int cores = available_cores());

}  // namespace flutterlab::server
