#include "server/store/job_store.hpp"

#include <chrono>

namespace flutterlab::store {

namespace {

constexpr const char* job_columns =
    "id, state, kind, case_json, input_hash, idempotency_key, cached, progress, stage, tbar, iteration, "
    "error_kind, error_message, error_field, attempts, max_attempts, cancel_requested, lease_owner, "
    "created_at, started_at, finished_at, result_path, label";

JobRecord read_job(const Statement& s) {
  JobRecord j;
  j.id = s.column_int(0);
  j.state = parse_job_state(s.column_text(1)).value_or(JobState::failed);
  j.kind = s.column_text(2);
  j.case_json = s.column_text(3);
  j.input_hash = s.column_text(4);
  j.idempotency_key = s.column_optional_text(5);
  j.cached = s.column_int(6) != 0;
  j.progress = s.column_double(7);
  j.stage = s.column_text(8);
  j.tbar = s.column_optional_double(9);
  j.iteration = s.column_optional_int(10);
  if (!s.is_null(11)) j.error = JobError{s.column_text(11), s.column_text(12), s.column_text(13)};
  j.attempts = static_cast<int>(s.column_int(14));
  j.max_attempts = static_cast<int>(s.column_int(15));
  j.cancel_requested = s.column_int(16) != 0;
  j.lease_owner = s.column_optional_text(17);
  j.created_at = s.column_double(18);
  j.started_at = s.column_optional_double(19);
  j.finished_at = s.column_optional_double(20);
  j.result_path = s.column_optional_text(21);
  j.label = s.column_optional_text(22);
  return j;
}

std::string select_jobs(const std::string& tail) {
  return std::string("SELECT ") + job_columns + " FROM jobs " + tail;
}

}  // namespace

double unix_now() {
  using namespace std::chrono;
  return duration<double>(system_clock::now().time_since_epoch()).count();
}

std::string_view to_string(JobState s) {
  switch (s) {
    case JobState::queued:
      return "queued";
    case JobState::running:
      return "running";
    case JobState::succeeded:
      return "succeeded";
    case JobState::failed:
      return "failed";
    case JobState::canceled:
      return "canceled";
  }
  return "failed";
}

std::optional<JobState> parse_job_state(std::string_view w) {
  for (JobState s :
       {JobState::queued, JobState::running, JobState::succeeded, JobState::failed, JobState::canceled})
    if (to_string(s) == w) return s;
  return std::nullopt;
}

JobStore::JobStore(const std::filesystem::path& db_file) : db_(db_file.string()) {}

void JobStore::log_transition(JobId id, JobState state, const std::string& note) {
  db_.prepare("INSERT INTO job_transitions (job_id, state, at, note) VALUES (?1, ?2, ?3, ?4)")
      .bind(1, id)
      .bind(2, to_string(state))
      .bind(3, unix_now())
      .bind(4, note)
      .run();
}

std::optional<JobRecord> JobStore::find_locked(JobId id) {
  Statement s = db_.prepare(select_jobs("WHERE id = ?1"));
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return read_job(s);
}

std::optional<JobRecord> JobStore::find(JobId id) {
  std::lock_guard lock(db_.mutex());
  return find_locked(id);
}

InsertResult JobStore::insert(const NewJob& job) {
  std::lock_guard lock(db_.mutex());
  WriteTransaction tx(db_);
  if (job.idempotency_key) {
    Statement s = db_.prepare(select_jobs("WHERE idempotency_key = ?1"));
    s.bind(1, *job.idempotency_key);
    if (s.step()) {
      JobRecord earlier = read_job(s);
      const bool same = earlier.input_hash == job.input_hash;
      return {same ? InsertOutcome::replayed : InsertOutcome::key_conflict, std::move(earlier)};
    }
  }
  const std::optional<std::string> cached = cached_result(job.input_hash);
  if (cached && !job.idempotency_key && !job.label) {
    // One cached job per case: repeated submissions of a computed case do not grow the table.
    Statement s =
        db_.prepare(select_jobs("WHERE input_hash = ?1 AND cached = 1 AND state = 'succeeded' AND "
                                "result_path = ?2 ORDER BY id DESC LIMIT 1"));
    s.bind(1, job.input_hash).bind(2, *cached);
    if (s.step()) return {InsertOutcome::cached, read_job(s)};
  }
  if (!cached) {
    Statement s = db_.prepare("SELECT count(*) FROM jobs WHERE state = 'queued'");
    s.step();
    if (static_cast<std::size_t>(s.column_int(0)) >= job.max_queued)
      return {InsertOutcome::queue_full, std::nullopt};
  }
  const double now = unix_now();
  const JobState state = cached ? JobState::succeeded : JobState::queued;
  db_.prepare(
         "INSERT INTO jobs (state, kind, case_json, input_hash, idempotency_key, cached, progress, "
         "max_attempts, created_at, started_at, finished_at, result_path, label) "
         "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?10, ?11, ?12)")
      .bind(1, to_string(state))
      .bind(2, job.kind)
      .bind(3, job.case_json)
      .bind(4, job.input_hash)
      .bind(5, job.idempotency_key)
      .bind(6, cached ? 1 : 0)
      .bind(7, cached ? 1.0 : 0.0)
      .bind(8, job.max_attempts)
      .bind(9, now)
      .bind(10, cached ? std::optional<double>(now) : std::nullopt)
      .bind(11, cached)
      .bind(12, job.label)
      .run();
  const JobId id = db_.last_insert_id();
  log_transition(id, JobState::queued, "submitted");
  if (cached) log_transition(id, JobState::succeeded, "cached");
  std::optional<JobRecord> record = find_locked(id);
  tx.commit();
  return {cached ? InsertOutcome::cached : InsertOutcome::created, std::move(record)};
}

JobPage JobStore::list(std::optional<JobState> state, std::optional<JobId> before, int limit,
                       const std::optional<std::string>& label) {
  std::lock_guard lock(db_.mutex());
  Statement s = db_.prepare(select_jobs(
      "WHERE (?1 IS NULL OR state = ?1) AND (?2 IS NULL OR id < ?2) AND (?4 IS NULL OR label = ?4) "
      "ORDER BY id DESC LIMIT ?3"));
  s.bind(4, label);
  if (state)
    s.bind(1, to_string(*state));
  else
    s.bind_null(1);
  s.bind(2, before);
  s.bind(3, limit + 1);
  JobPage page;
  while (s.step()) page.jobs.push_back(read_job(s));
  if (page.jobs.size() > static_cast<std::size_t>(limit)) {
    page.jobs.pop_back();
    page.next_before = page.jobs.back().id;
  }
  return page;
}

std::map<std::string, std::int64_t> JobStore::count_by_state() {
  std::lock_guard lock(db_.mutex());
  std::map<std::string, std::int64_t> counts;
  for (JobState st :
       {JobState::queued, JobState::running, JobState::succeeded, JobState::failed, JobState::canceled})
    counts[std::string(to_string(st))] = 0;
  Statement s = db_.prepare("SELECT state, count(*) FROM jobs GROUP BY state");
  while (s.step()) counts[s.column_text(0)] = s.column_int(1);
  return counts;
}

std::optional<Claim> JobStore::claim_next(const std::string& owner, double lease_seconds) {
  std::lock_guard lock(db_.mutex());
  WriteTransaction tx(db_);
  const double now = unix_now();
  // One statement: no two workers can take the same job.
  Statement s = db_.prepare(
      std::string(
          "UPDATE jobs SET state = 'running', lease_owner = ?1, lease_until = ?2, attempts = attempts + 1, "
          "started_at = coalesce(started_at, ?3) "
          "WHERE id = (SELECT id FROM jobs WHERE state = 'queued' ORDER BY id LIMIT 1) RETURNING ") +
      job_columns);
  s.bind(1, owner).bind(2, now + lease_seconds).bind(3, now);
  if (!s.step()) return std::nullopt;
  Claim c{read_job(s)};
  s.run();
  log_transition(c.job.id, JobState::running, "attempt " + std::to_string(c.job.attempts) + " by " + owner);
  tx.commit();
  return c;
}

bool JobStore::record_progress(JobId id, const std::string& owner, const ProgressUpdate& p,
                               double lease_seconds, bool& cancel_requested) {
  std::lock_guard lock(db_.mutex());
  WriteTransaction tx(db_, Durability::advisory);  // written again within 0.1-2 s
  Statement s = db_.prepare(
      "UPDATE jobs SET progress = ?3, stage = ?4, tbar = ?5, iteration = ?6, lease_until = ?7 "
      "WHERE id = ?1 AND lease_owner = ?2 AND state = 'running' RETURNING cancel_requested");
  s.bind(1, id).bind(2, owner).bind(3, p.fraction).bind(4, p.stage).bind(5, p.tbar).bind(6, p.iteration);
  s.bind(7, unix_now() + lease_seconds);
  const bool mine = s.step();
  if (mine) cancel_requested = s.column_int(0) != 0;
  s.run();
  tx.commit();
  return mine;
}

std::vector<JobId> JobStore::renew_leases(const std::string& owner, double lease_seconds) {
  std::lock_guard lock(db_.mutex());
  WriteTransaction tx(db_, Durability::advisory);
  Statement s = db_.prepare(
      "UPDATE jobs SET lease_until = ?2 WHERE lease_owner = ?1 AND state = 'running' "
      "RETURNING id, cancel_requested");
  s.bind(1, owner).bind(2, unix_now() + lease_seconds);
  std::vector<JobId> cancel;
  while (s.step())
    if (s.column_int(1) != 0) cancel.push_back(s.column_int(0));
  tx.commit();
  return cancel;
}

std::vector<JobId> JobStore::renew_leases(const std::string& owner, double lease_seconds,
                                          const std::vector<JobId>& ids) {
  std::lock_guard lock(db_.mutex());
  WriteTransaction tx(db_, Durability::advisory);
  std::vector<JobId> cancel;
  for (JobId id : ids) {
    Statement s = db_.prepare(
        "UPDATE jobs SET lease_until = ?3 WHERE id = ?1 AND lease_owner = ?2 AND state = 'running' "
        "RETURNING cancel_requested");
    s.bind(1, id).bind(2, owner).bind(3, unix_now() + lease_seconds);
    if (s.step() && s.column_int(0) != 0) cancel.push_back(id);
  }
  tx.commit();
  return cancel;
}

bool JobStore::complete_succeeded(JobId id, const std::string& owner, const std::string& result_path,
                                  bool cached, const std::string& engine_version,
                                  const std::optional<std::string>& sha256) {
  std::lock_guard lock(db_.mutex());
  WriteTransaction tx(db_);
  const double now = unix_now();
  Statement s = db_.prepare(
      "UPDATE jobs SET state = 'succeeded', progress = 1, finished_at = ?3, result_path = ?4, cached = ?5, "
      "lease_owner = NULL, lease_until = NULL "
      "WHERE id = ?1 AND lease_owner = ?2 AND state = 'running' RETURNING input_hash");
  s.bind(1, id).bind(2, owner).bind(3, now).bind(4, result_path).bind(5, cached ? 1 : 0);
  if (!s.step()) return false;
  const std::string hash = s.column_text(0);
  s.run();
  db_.prepare(
         "INSERT INTO results (input_hash, path, engine_version, job_id, created_at, sha256) "
         "VALUES (?1, ?2, ?3, ?4, ?5, ?6) ON CONFLICT (input_hash) DO NOTHING")
      .bind(1, hash)
      .bind(2, result_path)
      .bind(3, engine_version)
      .bind(4, id)
      .bind(5, now)
      .bind(6, sha256)
      .run();
  log_transition(id, JobState::succeeded, cached ? "cached" : "");
  tx.commit();
  return true;
}

bool JobStore::complete_failed(JobId id, const std::string& owner, const JobError& error) {
  std::lock_guard lock(db_.mutex());
  WriteTransaction tx(db_);
  db_.prepare(
         "UPDATE jobs SET state = 'failed', finished_at = ?3, error_kind = ?4, error_message = ?5, "
         "error_field = ?6, lease_owner = NULL, lease_until = NULL "
         "WHERE id = ?1 AND lease_owner = ?2 AND state = 'running'")
      .bind(1, id)
      .bind(2, owner)
      .bind(3, unix_now())
      .bind(4, error.kind)
      .bind(5, error.message)
      .bind(6, error.field)
      .run();
  if (db_.changes() != 1) return false;
  log_transition(id, JobState::failed, error.kind + ": " + error.message);
  tx.commit();
  return true;
}

bool JobStore::complete_canceled(JobId id, const std::string& owner) {
  std::lock_guard lock(db_.mutex());
  WriteTransaction tx(db_);
  db_.prepare(
         "UPDATE jobs SET state = 'canceled', finished_at = ?3, lease_owner = NULL, lease_until = NULL "
         "WHERE id = ?1 AND lease_owner = ?2 AND state = 'running'")
      .bind(1, id)
      .bind(2, owner)
      .bind(3, unix_now())
      .run();
  if (db_.changes() != 1) return false;
  log_transition(id, JobState::canceled, "while running");
  tx.commit();
  return true;
}

bool JobStore::release(JobId id, const std::string& owner) {
  std::lock_guard lock(db_.mutex());
  WriteTransaction tx(db_);
  db_.prepare(
         "UPDATE jobs SET state = 'queued', attempts = max(attempts - 1, 0), lease_owner = NULL, "
         "lease_until = NULL, progress = 0, stage = '', tbar = NULL, iteration = NULL "
         "WHERE id = ?1 AND lease_owner = ?2 AND state = 'running'")
      .bind(1, id)
      .bind(2, owner)
      .run();
  if (db_.changes() != 1) return false;
  log_transition(id, JobState::queued, "released at shutdown");
  tx.commit();
  return true;
}

CancelOutcome JobStore::request_cancel(JobId id) {
  std::lock_guard lock(db_.mutex());
  WriteTransaction tx(db_);
  std::optional<JobRecord> j = find_locked(id);
  if (!j) return CancelOutcome::not_found;
  if (is_terminal(j->state)) return CancelOutcome::already_terminal;
  if (j->state == JobState::queued) {
    db_.prepare(
           "UPDATE jobs SET state = 'canceled', cancel_requested = 1, finished_at = ?2 "
           "WHERE id = ?1 AND state = 'queued'")
        .bind(1, id)
        .bind(2, unix_now())
        .run();
    log_transition(id, JobState::canceled, "while queued");
    tx.commit();
    return CancelOutcome::canceled;
  }
  db_.prepare("UPDATE jobs SET cancel_requested = 1 WHERE id = ?1").bind(1, id).run();
  tx.commit();
  return CancelOutcome::requested;
}

int JobStore::recover(const std::function<bool(const std::string& owner)>& owner_alive) {
  std::lock_guard lock(db_.mutex());
  WriteTransaction tx(db_);
  const double now = unix_now();
  std::vector<JobRecord> stale;
  {
    Statement s =
        db_.prepare(std::string("SELECT ") + job_columns + ", lease_until FROM jobs WHERE state = 'running'");
    while (s.step()) {
      JobRecord j = read_job(s);
      const double lease_until = s.is_null(23) ? 0.0 : s.column_double(23);
      if (lease_until < now || !owner_alive(j.lease_owner.value_or(""))) stale.push_back(std::move(j));
    }
  }
  settle_stale(stale, "");
  tx.commit();
  return static_cast<int>(stale.size());
}

int JobStore::recover_lost_owner(const std::string& owner_prefix, const std::string& how) {
  std::lock_guard lock(db_.mutex());
  WriteTransaction tx(db_);
  std::vector<JobRecord> stale;
  {
    Statement s =
        db_.prepare(std::string("SELECT ") + job_columns +
                    " FROM jobs WHERE state = 'running' AND substr(lease_owner, 1, length(?1)) = ?1");
    s.bind(1, owner_prefix);
    while (s.step()) stale.push_back(read_job(s));
  }
  settle_stale(stale, how);
  tx.commit();
  return static_cast<int>(stale.size());
}

std::vector<std::pair<JobId, std::string>> JobStore::running_cancel_requested() {
  std::lock_guard lock(db_.mutex());
  Statement s = db_.prepare(
      "SELECT id, lease_owner FROM jobs WHERE state = 'running' AND cancel_requested = 1 AND lease_owner IS "
      "NOT NULL");
  std::vector<std::pair<JobId, std::string>> jobs;
  while (s.step()) jobs.emplace_back(s.column_int(0), s.column_text(1));
  return jobs;
}

int JobStore::running_under(const std::vector<std::string>& owner_prefixes) {
  std::lock_guard lock(db_.mutex());
  int n = 0;
  for (const std::string& prefix : owner_prefixes) {
    Statement s = db_.prepare(
        "SELECT count(*) FROM jobs WHERE state = 'running' AND substr(lease_owner, 1, length(?1)) = ?1");
    s.bind(1, prefix);
    s.step();
    n += static_cast<int>(s.column_int(0));
  }
  return n;
}

void JobStore::settle_stale(const std::vector<JobRecord>& stale, const std::string& how) {
  const double now = unix_now();
  for (const JobRecord& j : stale) {
    if (j.cancel_requested) {
      db_.prepare(
             "UPDATE jobs SET state = 'canceled', finished_at = ?2, lease_owner = NULL, lease_until = NULL "
             "WHERE id = ?1")
          .bind(1, j.id)
          .bind(2, now)
          .run();
      log_transition(j.id, JobState::canceled, "owner lost while canceling");
    } else if (j.attempts >= j.max_attempts) {
      const std::string message =
          how.empty() ? "server restarted during each of " + std::to_string(j.attempts) + " attempts"
                      : "the worker process running it " + how + " (attempt " + std::to_string(j.attempts) +
                            " of " + std::to_string(j.max_attempts) + ")";
      db_.prepare(
             "UPDATE jobs SET state = 'failed', finished_at = ?2, error_kind = 'system', error_message = ?3, "
             "error_field = '', lease_owner = NULL, lease_until = NULL WHERE id = ?1")
          .bind(1, j.id)
          .bind(2, now)
          .bind(3, message)
          .run();
      log_transition(j.id, JobState::failed, "attempts used up");
    } else {
      db_.prepare(
             "UPDATE jobs SET state = 'queued', lease_owner = NULL, lease_until = NULL, progress = 0, stage "
             "= '', "
             "tbar = NULL, iteration = NULL WHERE id = ?1")
          .bind(1, j.id)
          .run();
      log_transition(j.id, JobState::queued,
                     how.empty() ? "requeued: owner " + j.lease_owner.value_or("?") + " gone"
                                 : "requeued: its worker process " + how);
    }
  }
}

std::optional<std::string> JobStore::cached_result(const std::string& input_hash) {
  std::lock_guard lock(db_.mutex());
  Statement s = db_.prepare("SELECT path FROM results WHERE input_hash = ?1");
  s.bind(1, input_hash);
  if (!s.step()) return std::nullopt;
  return s.column_text(0);
}

std::optional<ResultEntry> JobStore::result_entry(const std::string& input_hash) {
  std::lock_guard lock(db_.mutex());
  Statement s = db_.prepare("SELECT path, sha256, job_id FROM results WHERE input_hash = ?1");
  s.bind(1, input_hash);
  if (!s.step()) return std::nullopt;
  return ResultEntry{s.column_text(0), s.column_optional_text(1), s.column_optional_int(2)};
}

void JobStore::record_result(const std::string& input_hash, const std::string& path,
                             const std::string& sha256, const std::string& engine_version) {
  std::lock_guard lock(db_.mutex());
  WriteTransaction tx(db_);
  db_.prepare(
         "INSERT OR IGNORE INTO results (input_hash, path, engine_version, job_id, created_at, sha256) "
         "VALUES (?1, ?2, ?3, NULL, ?4, ?5)")
      .bind(1, input_hash)
      .bind(2, path)
      .bind(3, engine_version)
      .bind(4, unix_now())
      .bind(5, sha256)
      .run();
  tx.commit();
}

void JobStore::forget_result(const std::string& input_hash, const std::string& why) {
  std::lock_guard lock(db_.mutex());
  WriteTransaction tx(db_);
  const std::string message = "the stored result was lost: " + why + "; submit the case again to compute it";
  std::vector<JobId> ids;
  {
    Statement s = db_.prepare(
        "UPDATE jobs SET state = 'failed', error_kind = 'storage', error_message = ?2, error_field = '', "
        "result_path = NULL WHERE input_hash = ?1 AND state = 'succeeded' RETURNING id");
    s.bind(1, input_hash).bind(2, message);
    while (s.step()) ids.push_back(s.column_int(0));
  }
  for (JobId id : ids) log_transition(id, JobState::failed, "storage: " + why);
  db_.prepare("DELETE FROM results WHERE input_hash = ?1").bind(1, input_hash).run();
  tx.commit();
}

int JobStore::transitions_into(JobId id, JobState state) {
  std::lock_guard lock(db_.mutex());
  Statement s = db_.prepare("SELECT count(*) FROM job_transitions WHERE job_id = ?1 AND state = ?2");
  s.bind(1, id).bind(2, to_string(state));
  s.step();
  return static_cast<int>(s.column_int(0));
}

}  // namespace flutterlab::store
