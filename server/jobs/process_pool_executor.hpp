#pragma once
// Jobs in worker processes of their own (`flutterlab serve --executor processes`): N children of
// the server, each the same binary as a `flutterlab worker` of one thread, claiming queued jobs
// from the store under its own lease. A fault that ends a process (a crash or an abort in the
// engine, the kernel's out-of-memory killer) then ends only that child, never the server: the pool
// records what happened to the job the child ran (back to the queue, or failed with kind `system`
// naming the signal once its attempts are used up, JobStore::recover_lost_owner) and starts another
// child. Cancel requests reach the children through the store, and their progress and results go
// there as a worker's do; a worker that has not stopped a canceled job within the grace (an engine
// stuck where it does not look at the cancel flag) is killed, and the job ends canceled. A stop
// sends the children SIGTERM: they hand their running jobs back to
// the queue, as the local pool does. Each child reads a wake pipe (its descriptor 3): a byte when a
// job is queued, so it starts at once; the pipe's end, when the server is gone, stops the child
// (and PR_SET_PDEATHSIG sends it SIGTERM).
#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "server/jobs/executor.hpp"

namespace flutterlab::jobs {

class ProcessPoolExecutor final : public Executor {
 public:
  /// `worker_command`: the argv that starts one worker process on the store's data folder; the
  /// program is always the server's own binary (/proc/self/exe), argv[0] only its name.
  /// `cancel_grace_seconds`: a worker still running a job this long after its cancel was asked (an
  /// engine stuck where it does not look at the cancel flag) is killed, and the job canceled.
  ProcessPoolExecutor(ExecutorContext context, int workers, std::vector<std::string> worker_command,
                      double cancel_grace_seconds = 10.0);
  ~ProcessPoolExecutor() override;

  void start() override;
  void stop() override;
  void job_queued() override;                    // a byte down each child's wake pipe
  void cancel_running(store::JobId) override {}  // the children read the request from the store
  ExecutorStatus status() const override;

  /// The pids of the running children (tests kill one).
  std::vector<long> worker_pids() const;

 private:
  struct Child {
    long pid = -1;  // -1: none running (waiting for restart_at)
    std::chrono::steady_clock::time_point started, restart_at;
    int quick_deaths = 0;  // in a row, each within 10 s of its start: the restarts back off
    int wake_fd = -1;      // the write end of its wake pipe (its descriptor 3; --wake-fd)
  };
  void close_wake(Child& c);
  /// Kills the workers that have not stopped a canceled job within the grace (every second).
  void enforce_cancels();
  void monitor_loop();
  void spawn(Child& c);
  /// A child that ended: its jobs recovered, its restart scheduled.
  void reap(Child& c, int wait_status);

  ExecutorContext ctx_;
  std::vector<std::string> command_;
  std::vector<Child> children_;
  double cancel_grace_seconds_;
  std::map<store::JobId, std::chrono::steady_clock::time_point> cancel_seen_;  // first seen asked
  std::chrono::steady_clock::time_point next_cancel_check_{};
  std::thread monitor_;
  mutable std::mutex mutex_;
  std::mutex stop_mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  bool started_ = false;
};

}  // namespace flutterlab::jobs
