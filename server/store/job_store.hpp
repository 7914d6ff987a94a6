#pragma once
// The durable job record in SQLite (WAL): insert, claim, progress, completion, cancel, recovery,
// and the result cache keyed by input hash. Every write runs in BEGIN IMMEDIATE; every write a
// worker makes after claiming carries its lease owner (`... WHERE id = ? AND lease_owner = ?`), so a
// stale worker cannot finish a job another one holds.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "server/store/sqlite_db.hpp"

namespace flutterlab::store {

using JobId = std::int64_t;

enum class JobState { queued, running, succeeded, failed, canceled };
std::string_view to_string(JobState s);
std::optional<JobState> parse_job_state(std::string_view word);
inline bool is_terminal(JobState s) {
  return s == JobState::succeeded || s == JobState::failed || s == JobState::canceled;
}

struct JobError {
  std::string kind;  // input, divergence, system, internal
  std::string message;
  std::string field;  // the case field to blame, or empty
};

struct JobRecord {
  JobId id = 0;
  JobState state = JobState::queued;
  std::string kind;       // the case kind
  std::string case_json;  // canonical case document
  std::string input_hash;
  std::optional<std::string> idempotency_key;
  bool cached = false;
  double progress = 0.0;
  std::string stage;
  std::optional<double> tbar;
  std::optional<std::int64_t> iteration;
  std::optional<JobError> error;
  int attempts = 0;
  int max_attempts = 3;
  bool cancel_requested = false;
  std::optional<std::string> lease_owner;
  double created_at = 0.0;  // Unix seconds
  std::optional<double> started_at, finished_at;
  std::optional<std::string> result_path;  // relative to the data folder
  std::optional<std::string> label;        // given at submission
};

struct NewJob {
  std::string kind;
  std::string case_json;
  std::string input_hash;
  std::optional<std::string> idempotency_key;
  std::optional<std::string> label;
  int max_attempts = 3;
  std::size_t max_queued = 1000;  // refuse when this many jobs are already queued
};

enum class InsertOutcome {
  created,       // queued
  cached,        // the input hash had a result: a succeeded job marked cached
  replayed,      // the idempotency key named an earlier job with the same input: that job
  key_conflict,  // the idempotency key named an earlier job with a different input
  queue_full,    // nothing inserted
};

struct InsertResult {
  InsertOutcome outcome;
  std::optional<JobRecord> job;  // absent only for queue_full
};

struct Claim {
  JobRecord job;
};

struct ProgressUpdate {
  double fraction = 0.0;
  std::string stage;
  std::optional<double> tbar;
  std::optional<std::int64_t> iteration;
};

/// A computed result in the cache.
struct ResultEntry {
  std::string path;                   // relative to the data folder
  std::optional<std::string> sha256;  // of the file as written (absent for results stored before 003)
  std::optional<JobId> job_id;        // the job that computed it
};

enum class CancelOutcome { canceled, requested, already_terminal, not_found };

struct JobPage {
  std::vector<JobRecord> jobs;
  std::optional<JobId> next_before;  // pass as `before` to get the next page
};

class JobStore {
 public:
  /// Opens (creating) `db_file` and applies the migrations.
  explicit JobStore(const std::filesystem::path& db_file);

  InsertResult insert(const NewJob& job);
  std::optional<JobRecord> find(JobId id);
  /// Newest first; `before` is the id to start below (exclusive).
  JobPage list(std::optional<JobState> state, std::optional<JobId> before, int limit,
               const std::optional<std::string>& label = std::nullopt);
  std::map<std::string, std::int64_t> count_by_state();

  /// Takes the oldest queued job: state running, lease to `owner` until now + lease_seconds.
  std::optional<Claim> claim_next(const std::string& owner, double lease_seconds);
  /// Records progress and renews the lease. Returns false when the job is no longer this owner's
  /// running job; sets `cancel_requested` from the record.
  bool record_progress(JobId id, const std::string& owner, const ProgressUpdate& p, double lease_seconds,
                       bool& cancel_requested);
  /// Renews every lease of this owner; returns the ids of its running jobs whose cancel was asked.
  std::vector<JobId> renew_leases(const std::string& owner, double lease_seconds);
  /// Renews the leases of this owner's running jobs among `ids` only (the jobs a process is still
  /// running): a job it no longer runs, whose end it could not record, keeps its lease until it
  /// runs out, and recover() then hands it to the queue again. Returns those whose cancel was asked.
  std::vector<JobId> renew_leases(const std::string& owner, double lease_seconds,
                                  const std::vector<JobId>& ids);

  /// The job succeeded: records the result file in the cache (first writer wins) and the job.
  bool complete_succeeded(JobId id, const std::string& owner, const std::string& result_path, bool cached,
                          const std::string& engine_version, const std::optional<std::string>& sha256);
  bool complete_failed(JobId id, const std::string& owner, const JobError& error);
  bool complete_canceled(JobId id, const std::string& owner);
  /// Hands a running job back to the queue without counting the attempt (graceful shutdown).
  bool release(JobId id, const std::string& owner);

  CancelOutcome request_cancel(JobId id);

  /// Crash recovery: every running job whose owner is dead (`owner_alive` false) or whose lease
  /// expired goes back to queued, or to failed once its attempts are used up. Returns how many.
  int recover(const std::function<bool(const std::string& owner)>& owner_alive);
  /// The same for the running jobs of owners that begin with `owner_prefix` (a worker process
  /// that died, "host:pid:"), whatever their lease: `how` says what happened to the process
  /// ("was killed by signal 11 (Segmentation fault)"), in the failure once the attempts are used up
  /// and in the transition log. Returns how many.
  int recover_lost_owner(const std::string& owner_prefix, const std::string& how);
  /// The running jobs whose cancel was asked, with their lease owners.
  std::vector<std::pair<JobId, std::string>> running_cancel_requested();
  /// How many jobs run under owners that begin with one of `owner_prefixes`.
  int running_under(const std::vector<std::string>& owner_prefixes);

  /// The result file of an input hash, when it was computed before.
  std::optional<std::string> cached_result(const std::string& input_hash);
  std::optional<ResultEntry> result_entry(const std::string& input_hash);
  /// Records a result into the cache (first writer wins), e.g. a point of a cluster array.
  void record_result(const std::string& input_hash, const std::string& path, const std::string& sha256,
                     const std::string& engine_version);
  /// The result of `input_hash` was found damaged or missing (`why`): it leaves the cache, so the
  /// case is computed again, and every succeeded job that pointed to it fails saying so.
  void forget_result(const std::string& input_hash, const std::string& why);

  /// The number of transitions into `state` recorded for a job (the exactly-once checks).
  int transitions_into(JobId id, JobState state);

  Database& database() { return db_; }

 private:
  void log_transition(JobId id, JobState state, const std::string& note);
  std::optional<JobRecord> find_locked(JobId id);
  /// Back to the queue, canceled or failed (recover); `how`: what happened to their worker process.
  void settle_stale(const std::vector<JobRecord>& stale, const std::string& how);
  Database db_;
};

/// Seconds since the Unix epoch, with fractions.
double unix_now();

}  // namespace flutterlab::store
