#pragma once
// How the engine spreads a loop over independent items (grid rows, nodes, columns) across cores
// without owning a thread (docs/design.md 1: threads live in server/). The engine declares this
// executor and calls it; the server passes one in (server/parallel/row_thread_pool.hpp) through
// flow::SolverOptions::parallel, from RunControl::parallel; nullptr, or serial_rows(), runs every
// loop in the caller.
//
// A loop split this way must give the same bits for any split: each item's arithmetic is the
// serial code's, done once by one chunk (or redundantly, identically, into a chunk's own
// scratch), and anything summed over items (an RMS) is summed after the loop, in the serial
// order. So the thread count never changes a result (tests/engine/flow/parallel_rows_test.cpp).
#include <algorithm>
#include <utility>

namespace flutterlab {

/// A non-owning reference to a callable void(int chunk, int begin, int end); the callable must
/// outlive the call it is passed to.
class ChunkFunction {
 public:
  template <class F>
  ChunkFunction(F& f)  // NOLINT: implicit, so a lambda can be passed as is
      : object_(const_cast<void*>(static_cast<const void*>(&f))),
        call_([](void* o, int chunk, int begin, int end) { (*static_cast<F*>(o))(chunk, begin, end); }) {}
  void operator()(int chunk, int begin, int end) const { call_(object_, chunk, begin, end); }

 private:
  void* object_;
  void (*call_)(void*, int, int, int);
};

class ParallelRows {
 public:
  virtual ~ParallelRows() = default;
  /// The most chunks run() takes: the threads it has, the caller's included (>= 1).
  virtual int concurrency() const = 0;
  /// The fewest nodes a chunk of for_rows gets (a smaller loop is split into fewer chunks).
  virtual int min_nodes_per_chunk() const;
  /// Splits [0, n) into `chunks` (1 <= chunks <= concurrency()) contiguous ranges, chunk c being
  /// [n c / chunks, n (c + 1) / chunks), calls f(c, begin, end) for every chunk at once (chunk 0
  /// in the caller), and returns when all have returned. f must not throw.
  virtual void run(int n, int chunks, ChunkFunction f) = 0;
};

/// Where chunk c of [0, n) in `chunks` begins: n c / chunks (chunk c ends where c + 1 begins).
inline int chunk_begin(int n, int chunk, int chunks) {
  return static_cast<int>(static_cast<long>(n) * chunk / chunks);
}

/// One chunk, in the caller.
class SerialRows final : public ParallelRows {
 public:
  int concurrency() const override { return 1; }
  void run(int n, int, ChunkFunction f) override { f(0, 0, n); }
};

/// The work below which a loop is not split: a chunk of fewer nodes costs more to hand to another
/// core than it saves (bench_euler_threads).
inline constexpr int default_min_nodes_per_chunk = 128;
inline int ParallelRows::min_nodes_per_chunk() const { return default_min_nodes_per_chunk; }

/// How many chunks a loop over n_rows rows of nodes_per_row nodes each takes on `parallel`.
inline int row_chunks(const ParallelRows* parallel, int n_rows, int nodes_per_row) {
  if (parallel == nullptr || n_rows < 2) return 1;
  const long nodes = static_cast<long>(n_rows) * nodes_per_row;
  const long by_work = std::max(1L, nodes / std::max(1, parallel->min_nodes_per_chunk()));
  return static_cast<int>(std::min<long>({static_cast<long>(parallel->concurrency()), by_work, n_rows}));
}

/// f(chunk, begin, end) over rows [0, n_rows) in row_chunks(...) chunks (serially in the caller
/// when that is 1).
template <class F>
void for_rows(ParallelRows* parallel, int n_rows, int nodes_per_row, F&& f) {
  const int chunks = row_chunks(parallel, n_rows, nodes_per_row);
  if (chunks <= 1) {
    f(0, 0, n_rows);
    return;
  }
  parallel->run(n_rows, chunks, ChunkFunction(f));
}

}  // namespace flutterlab
