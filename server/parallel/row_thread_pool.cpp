#include "server/parallel/row_thread_pool.hpp"

#include <sched.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <exception>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define FLUTTERLAB_PAUSE() _mm_pause()
#else
#define FLUTTERLAB_PAUSE() std::atomic_signal_fence(std::memory_order_seq_cst)
#endif

namespace flutterlab::server {

namespace {
// A worker's wait for the next loop: a few pause instructions, then sched_yield (so that on a
// machine with fewer free cores than threads a waiting thread hands its core to the one with
// work, the caller among them), until spin_time after its last loop; then it sleeps. spin_time
// is longer than the gaps between the solver's loops within a step (the serial coarse multigrid
// levels, the loads), short enough that an idle pool soon stops taking a core.
constexpr std::chrono::microseconds spin_time{3000};
constexpr int pause_before_yield = 64;
// The caller's wait for chunks claimed by workers: the same pauses, then yields.

constexpr std::uint64_t run_of(std::uint64_t w) { return w >> 40; }
constexpr int chunks_of(std::uint64_t w) { return static_cast<int>((w >> 32) & 0xff); }
constexpr std::uint64_t claimed_of(std::uint64_t w) { return w & 0xffffffffULL; }
}  // namespace

RowThreadPool::RowThreadPool(int threads, int min_nodes_per_chunk, bool steal, AdaptiveSplit adaptive)
    : threads_(std::clamp(threads, 1, max_threads)),
      min_nodes_(std::max(1, min_nodes_per_chunk)),
      steal_(steal),
      adaptive_(adaptive) {
  adaptive_.on = adaptive_.on && threads_ > 1;
  for (int k = 1; k < threads_; ++k) workers_.emplace_back([this, k] { worker(k); });
}

RowThreadPool::~RowThreadPool() {
  stop_.store(true, std::memory_order_seq_cst);
  {
    std::lock_guard lock(mutex_);  // a worker between its check and its wait holds it
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void RowThreadPool::take_chunks(int own, bool steal) {
  std::uint64_t w = loop_.load(std::memory_order_acquire);
  for (;;) {
    const int chunks = chunks_of(w);
    const std::uint64_t all = (1ULL << chunks) - 1, free = all & ~claimed_of(w);
    const bool mine = own < chunks && (free >> own & 1ULL);
    if (free == 0 || (!steal && !mine)) return;
    const int chunk = mine ? own : std::countr_zero(free);
    if (!loop_.compare_exchange_weak(w, w | (1ULL << chunk), std::memory_order_acq_rel,
                                     std::memory_order_acquire))
      continue;
    const int n = n_;
    try {
      (*f_)(chunk, chunk_begin(n, chunk, chunks), chunk_begin(n, chunk + 1, chunks));
    } catch (...) {
      std::terminate();  // ParallelRows::run: f must not throw
    }
    done_.fetch_add(1, std::memory_order_release);
    w = loop_.load(std::memory_order_acquire);
  }
}

void RowThreadPool::run(int n, int chunks, ChunkFunction f) {
  chunks = std::clamp(chunks, 1, threads_);
  if (chunks == 1) {
    f(0, 0, n);
    return;
  }
  if (adaptive_.on) {
    if (calls_++ % 256 == 0 && std::chrono::steady_clock::now() >= next_probe_) probe();
    if (!splitting_) {  // every chunk in the caller, in order: the same chunks, so the same bits
      for (int c = 0; c < chunks; ++c) f(c, chunk_begin(n, c, chunks), chunk_begin(n, c + 1, chunks));
      return;
    }
  }
  split(n, chunks, f, steal_);
}

void RowThreadPool::probe() {
  int cells[2] = {0, 0};
  auto f = [&](int c, int, int) { ++cells[c]; };
  const ChunkFunction trivial(f);
  // The first loops wake a sleeping worker; the timed ones are its round trips. A worker the
  // scheduler keeps off its core (another process on it) would make each loop last a time slice:
  // the probe stops after `budget`, and the verdict is then not to split.
  using Clock = std::chrono::steady_clock;
  const auto budget = adaptive_.probe_budget;
  const auto start = Clock::now();
  for (int k = 0; k < 32 && Clock::now() - start < budget; ++k) split(2, 2, trivial, false);
  constexpr int timed = 200;
  const auto t0 = Clock::now();
  int done = 0;
  for (; done < timed && Clock::now() - start < budget; ++done) split(2, 2, trivial, false);
  const auto t1 = Clock::now();
  last_hand_out_us_ = done == timed
                          ? 1e6 * std::chrono::duration<double>(t1 - t0).count() / timed
                          : 1e6 * std::chrono::duration<double>(t1 - start).count() / std::max(1, done);
  splitting_ = done == timed && last_hand_out_us_ < adaptive_.hand_out_limit_us;
  ++probes_;
  next_probe_ = t1 + adaptive_probe_interval;
}

void RowThreadPool::split(int n, int chunks, const ChunkFunction& f, bool steal) {
  f_ = &f;
  n_ = n;
  done_.store(0, std::memory_order_relaxed);
  ++run_;
  loop_.store(((run_ & 0xffffffULL) << 40) | (static_cast<std::uint64_t>(chunks) << 32),
              std::memory_order_seq_cst);  // publishes f_, n_
  if (sleepers_.load(std::memory_order_seq_cst) > 0) {
    { std::lock_guard lock(mutex_); }
    wake_.notify_all();
  }
  take_chunks(0, steal);
  for (int spin = 0; done_.load(std::memory_order_acquire) < chunks; ++spin) {
    if (spin < pause_before_yield)
      FLUTTERLAB_PAUSE();
    else
      std::this_thread::yield();
  }
}

void RowThreadPool::worker(int index) {
  std::uint64_t seen = 0;
  for (;;) {
    auto since = std::chrono::steady_clock::now();
    for (int spin = 1; run_of(loop_.load(std::memory_order_acquire)) == seen; ++spin) {
      if (stop_.load(std::memory_order_relaxed)) return;
      if (spin < pause_before_yield) {
        FLUTTERLAB_PAUSE();
        continue;
      }
      std::this_thread::yield();
      if (spin % 16 != 0 || std::chrono::steady_clock::now() - since < spin_time) continue;
      std::unique_lock lock(mutex_);
      sleepers_.fetch_add(1, std::memory_order_seq_cst);
      wake_.wait(lock, [&] {
        return stop_.load(std::memory_order_seq_cst) || run_of(loop_.load(std::memory_order_seq_cst)) != seen;
      });
      sleepers_.fetch_sub(1, std::memory_order_relaxed);
      since = std::chrono::steady_clock::now();
    }
    seen = run_of(loop_.load(std::memory_order_acquire));
    take_chunks(index, steal_);
  }
}

int available_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

int threads_for_run(int requested, int workers, int cores) {
  cores = std::max(1, cores);
  if (requested > 0) return std::min(requested, cores);
  // Automatic: the cores a pool of `workers` leaves each run, on an adaptive pool (adaptive_rows),
  // which splits only while its probe finds the cores sharing a cache.
  return std::max(1, cores / std::max(1, workers));
}

int tasks_for_run(int requested, int workers, int cores) {
  cores = std::max(1, cores);
  if (requested > 0) return std::min(requested, cores);
  return std::max(1, cores / std::max(1, workers));
}

}  // namespace flutterlab::server
