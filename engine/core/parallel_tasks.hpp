#pragma once
// Independent whole pieces of work (the reduced-order identification's pulse runs) spread over
// cores on the engine's executor interface (parallel_rows.hpp); the threads are the server's, passed
// in through RunControl::tasks. Each task is computed by one thread from start to end, so its result
// is the serial one whatever the thread count; the caller combines the results in task order.
#include <algorithm>
#include <atomic>
#include <exception>
#include <vector>

#include "engine/core/parallel_rows.hpp"

namespace flutterlab {

/// The threads for_tasks would use for n tasks on `tasks` (null: 1).
inline int task_threads(const ParallelRows* tasks, int n) {
  if (tasks == nullptr || n < 2) return 1;
  return std::max(1, std::min(tasks->concurrency(), n));
}

/// task(i, lane) for every i in [0, n): on min(task_threads(tasks, n), max_lanes) threads, each lane
/// (0 .. threads-1)
/// taking the next task not yet taken, lane 0 in the caller (so only lane 0 may report progress to
/// the caller's callback). A task that throws does not stop the others; once all have ended, the
/// exception of the lowest-numbered task that threw is rethrown (serially: the first, at once).
template <class F>
void for_tasks(ParallelRows* tasks, int n, int max_lanes, F&& task) {
  const int lanes = std::min(task_threads(tasks, n), max_lanes);
  if (lanes <= 1 || tasks == nullptr) {  // (the null test also tells GCC's -Wnonnull what lanes implies)
    for (int i = 0; i < n; ++i) task(i, 0);
    return;
  }
  std::atomic<int> next{0};
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(n));
  auto lane = [&](int chunk, int, int) {
    for (int i = next.fetch_add(1); i < n; i = next.fetch_add(1)) {
      try {
        task(i, chunk);
      } catch (...) {
        errors[static_cast<std::size_t>(i)] = std::current_exception();
      }
    }
  };
  tasks->run(lanes, lanes, ChunkFunction(lane));
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace flutterlab
