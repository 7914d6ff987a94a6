#pragma once
// Where queued jobs run. The queue (SQLite, JobStore) is the record; an executor takes jobs from it
// and reports back through it. The local worker pool is the default implementation; a cluster
// executor (Slurm, issue 8) implements the same interface, claiming jobs and following them
// outside this process.
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "engine/case/validate.hpp"
#include "engine/core/progress.hpp"
#include "engine/simulation/run_result.hpp"
#include "server/jobs/job_events.hpp"
#include "server/jobs/result_files.hpp"
#include "server/store/job_store.hpp"

namespace flutterlab::jobs {

/// Runs one case: runs::run_case in production; tests plug in a controllable computation.
using JobRunner = std::function<simulation::RunResult(const simulation::ValidatedCase&, const RunControl&)>;

/// What every executor is given.
struct ExecutorContext {
  store::JobStore* store = nullptr;
  JobEvents* events = nullptr;
  std::filesystem::path data_dir;  // results/ lives here
  JobRunner runner;
  std::string owner;            // this process's lease owner, see process_owner_id()
  double lease_seconds = 30.0;  // a lease not renewed for this long is taken back
  // Writes a job's result file: jobs::write_result (tests put a full disk here).
  using WriteResult = std::function<StoredFile(const std::filesystem::path& data_dir,
                                               const std::string& input_hash, const std::string& text)>;
  WriteResult write_result = jobs::write_result;
  // A result that cannot be written (a full disk) is tried again, 1, 2, 4, ... 30 s apart, for
  // this long before its job fails; the job says so in its progress meanwhile.
  double storage_retry_seconds = 600.0;
  // A worker process of a process pool (one job at a time) whose engine has reported no progress
  // for this long (stuck in a loop that neither reports nor looks at the cancel flag) fails its job
  // with kind `system` and ends itself, so the pool starts another (0: never; LocalPoolExecutor).
  double stall_seconds = 0.0;
};

struct ExecutorStatus {
  std::string name;
  int workers = 0;  // configured
  int busy = 0;     // running a job now
  int alive = 0;    // able to take a job now (worker processes: those running; a gap means restarts)
};

class Executor {
 public:
  virtual ~Executor() = default;
  /// Recovers jobs whose owner is gone, then starts taking queued jobs.
  virtual void start() = 0;
  /// Stops taking jobs; running jobs are interrupted and handed back to the queue. Blocks until done.
  virtual void stop() = 0;
  /// A job was queued: wake an idle worker.
  virtual void job_queued() = 0;
  /// The store recorded a cancel request for a running job: stop it soon.
  virtual void cancel_running(store::JobId id) = 0;
  virtual ExecutorStatus status() const = 0;
};

/// "host:pid:nonce", unique to this process.
const std::string& process_owner_id();
/// "host:pid:", how every owner id of the process `pid` of this host begins.
std::string process_owner_prefix(long pid);
/// False when `owner` is a process of this host that no longer exists (or an earlier process with
/// the same pid); true when it may be alive (then only its lease expiring frees its jobs).
bool owner_is_alive(const std::string& owner);

/// A job's result the disk refused (`reason`), to be tried again: said on stderr and in the job's
/// stage ("computed; the result could not be stored (reason), trying again"; advisory, as the store
/// may be on the same full disk). Returns what the store answered: keep trying, the job was
/// canceled, or it is no longer this owner's (its lease ran out and another worker took it).
enum class StorageWaitAnswer { keep_trying, canceled, not_mine };
StorageWaitAnswer report_storage_wait(const ExecutorContext& ctx, store::JobId id, const std::string& reason);
/// The error of a result given up on after `waited_seconds` of trying (job error kind storage).
StorageFailed storage_given_up(const std::string& reason, double waited_seconds);

/// The result of a case as the document stored and served (result_to_json), or throws.
std::string run_to_result_text(const JobRunner& runner, const simulation::ValidatedCase& c,
                               const RunControl& control);

}  // namespace flutterlab::jobs
