#pragma once
// The Slurm executor (issue 8): every queued job becomes one Slurm job array, one task per point
// (a flutter_sweep's Mach numbers, a suppression_map's grid; one task for a single run). Each task
// runs `flutterlab run` on its point's case document from the shared directory; the server follows
// the array (squeue --json, scontrol, the result files), maps Slurm states to job states, reports
// the fraction of points done as progress, cancels with scancel, and gathers the points' results
// into the job's result. SQLite stays the record: the array is stored with the job
// (store::ClusterArrays), so a restarted server adopts it and follows it on. Points whose result is
// already in the cache are not submitted again.
#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "server/jobs/executor.hpp"
#include "server/slurm/slurm_client.hpp"
#include "server/store/cluster_arrays.hpp"

namespace flutterlab::jobs {

class SlurmExecutor final : public Executor {
 public:
  SlurmExecutor(ExecutorContext context, server::SlurmOptions options, double poll_seconds = 1.0);
  ~SlurmExecutor() override;

  void start() override;
  void stop() override;
  void job_queued() override;
  void cancel_running(store::JobId id) override;
  ExecutorStatus status() const override;

 private:
  struct Active;
  void loop();
  void submit(const store::JobRecord& job);
  void follow(store::JobId id);

  ExecutorContext ctx_;
  // Jobs whose result could not be written, since when (followed again each poll until it is).
  std::map<store::JobId, std::chrono::steady_clock::time_point> storage_failing_since_;
  // A result write failed, to be tried again at the next poll.
  struct StorageWait : std::runtime_error {
    using std::runtime_error::runtime_error;
  };
  store::ClusterArrays arrays_;
  server::SlurmClient client_;
  double poll_seconds_;
  std::thread thread_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  bool started_ = false;
  bool work_hint_ = false;
  int active_ = 0;
};

}  // namespace flutterlab::jobs
