#pragma once
// A synchronous run (POST /v1/run): a short case run under a wall-clock bound and answered with its
// result document. With `serve --executor processes` or `slurm` it runs in a worker process of the
// server's own binary (`serve --sync-worker`), so that a fault of the engine there (a crash, an
// abort, the out-of-memory killer) ends that process, never the server, and a run that does not
// stop at its bound is ended from outside; `--executor local` runs it in the server's own thread.
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "server/jobs/executor.hpp"

namespace flutterlab::jobs {

/// The process of a synchronous run ended before it answered, or could not be started: what
/// happened to it ("was killed by signal 11 (Segmentation fault)", "could not be started: ...").
class SyncRunFault : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The error of a run past its bound: InvalidInput on timeline.tbar_end, pointing to POST /v1/jobs.
InvalidInput sync_run_too_long(double wall_seconds);

/// The case run here under `wall_seconds` through the engine's cancel flag, checked at each progress
/// report; the result document's text (run_to_result_text). Throws sync_run_too_long past the
/// bound, DivergenceError when the run diverged, InvalidInput as the engine does.
std::string run_sync_here(const JobRunner& runner, const simulation::ValidatedCase& c, double wall_seconds);

class SyncRunner {
 public:
  virtual ~SyncRunner() = default;
  /// As run_sync_here; a ProcessSyncRunner also throws SyncRunFault.
  virtual std::string run(const simulation::ValidatedCase& c, double wall_seconds) = 0;
};

/// In the calling thread (executor local).
class InProcessSyncRunner final : public SyncRunner {
 public:
  explicit InProcessSyncRunner(JobRunner runner) : runner_(std::move(runner)) {}
  std::string run(const simulation::ValidatedCase& c, double wall_seconds) override {
    return run_sync_here(runner_, c, wall_seconds);
  }

 private:
  JobRunner runner_;
};

/// In worker processes: `worker_command` (argv; the program is always /proc/self/exe) started when
/// a run finds none idle, its descriptor 3 reading requests and 4 writing answers, and kept for the
/// next run. A run whose process has not answered `grace_seconds` after its bound (an engine stuck
/// where it does not look at the cancel flag) has the process killed and gets the bound's error; a
/// process that ends under a run gives SyncRunFault, and the next run starts another.
class ProcessSyncRunner final : public SyncRunner {
 public:
  explicit ProcessSyncRunner(std::vector<std::string> worker_command, double grace_seconds = 2.0);
  ~ProcessSyncRunner() override;  // ends the idle processes (the runs are over by then)
  std::string run(const simulation::ValidatedCase& c, double wall_seconds) override;
  /// The idle worker processes (tests).
  std::vector<long> idle_pids() const;

 private:
  struct Child {
    long pid = -1;
    int to = -1, from = -1;  // requests to its descriptor 3, answers from its 4
  };
  Child take();
  /// Closes its pipes (SIGKILL first if `kill_first`) and waits for it to end; its wait status.
  int end(Child& c, bool kill_first);
  std::vector<std::string> command_;
  double grace_seconds_;
  mutable std::mutex mutex_;
  std::vector<Child> idle_;
};

/// The worker process's side (`serve --sync-worker`): each request read from `in` run by
/// run_sync_here and answered on `out`, until `in` ends (the server closed it or is gone).
int sync_worker_main(int in, int out, const JobRunner& runner);

}  // namespace flutterlab::jobs
