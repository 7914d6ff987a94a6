#pragma once
// The default executor: N threads of its own (never the HTTP threads) that claim queued jobs from
// the store, run them with a progress callback and a cancel flag, write the result file atomically
// and then record completion under their lease. A housekeeping thread renews leases, passes cancel
// requests made by other processes to running jobs, and requeues jobs of dead owners.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "server/jobs/executor.hpp"

namespace flutterlab::jobs {

class LocalPoolExecutor final : public Executor {
 public:
  /// `core_share`: how many jobs share the machine's cores, for the threads a job takes
  /// (threads_for_run, tasks_for_run); 0: `workers` (a worker process of a process pool is one of
  /// several).
  LocalPoolExecutor(ExecutorContext context, int workers, int core_share = 0);
  ~LocalPoolExecutor() override;

  void start() override;
  void stop() override;
  void job_queued() override;
  void cancel_running(store::JobId id) override;
  ExecutorStatus status() const override;

 private:
  struct Running {
    std::atomic<bool> stop{false};
    std::atomic<bool> canceled_by_user{false};
    // When the engine last reported progress (or the result's write was last tried): the stall
    // watchdog's clock (ExecutorContext::stall_seconds).
    std::atomic<std::chrono::steady_clock::rep> last_sign{
        std::chrono::steady_clock::now().time_since_epoch().count()};
    void sign_of_life() { last_sign = std::chrono::steady_clock::now().time_since_epoch().count(); }
  };
  void worker_loop();
  void housekeeping_loop();
  /// With ExecutorContext::stall_seconds: a job whose engine has been silent that long fails, and
  /// the process ends (its one worker thread cannot be stopped otherwise).
  void end_stalled();
  void run_one(const store::JobRecord& job);
  /// Writes the job's result file, trying again while the write fails (ExecutorContext::
  /// storage_retry_seconds); throws Cancelled when the job is stopped, canceled or no longer this
  /// owner's meanwhile, StorageFailed when the time is up.
  StoredFile store_result(const store::JobRecord& job, const std::string& text, Running& running);
  void forget(store::JobId id);

  ExecutorContext ctx_;
  int n_workers_;
  int core_share_;
  std::vector<std::thread> threads_;
  std::thread housekeeping_;
  mutable std::mutex mutex_;
  std::mutex stop_mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  bool work_hint_ = false;  // a job was queued since a worker last looked
  bool started_ = false;
  std::map<store::JobId, std::shared_ptr<Running>> running_;
};

}  // namespace flutterlab::jobs
