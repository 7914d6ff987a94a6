#pragma once
// The service layer between the HTTP routes and the store (oatpp's controller -> service -> db):
// submission with the server's limits, the cache and idempotency; cancel; reading results. Knows
// nothing of HTTP: it returns outcomes, the routes choose status codes.
#include <filesystem>
#include <optional>
#include <string>

#include "engine/case/validate.hpp"
#include "server/jobs/executor.hpp"
#include "server/store/job_store.hpp"

namespace flutterlab::jobs {

/// What one request may ask of the machine.
struct ServiceLimits {
  std::size_t max_queued = 500;       // queued jobs; past this a submission is refused (503)
  long long max_mesh_nodes = 70'000;  // ni x nj of the effective mesh (fine is 16,384)
  // A job's work (runs::estimate_work, an upper bound): node updates of the Euler runs (one
  // node through one Runge-Kutta stage, about 2e-8 to 1e-7 s each: 1e12 is some hours to a day
  // on one core) and time steps of all runs (a Theodorsen step takes about a microsecond).
  double max_node_updates = 1e12;
  double max_time_steps = 1e9;
  // Rows of a result's history (kinds forced, response, closed_loop: runs::estimate_work's
  // history_rows). A row is about 200 bytes of JSON: 250,000 rows, some 50 MB, is what a browser
  // still draws; past it the case is refused, saying the output.history_stride that fits. The same
  // limit holds a closed loop's table samples (a row per controller sample, which no stride thins).
  double max_result_rows = 250'000;
  double max_tbar_end = 400.0;      // simulated time of a queued job
  double max_sync_tbar_end = 60.0;  // simulated time of a synchronous run
  double sync_wall_seconds = 10.0;  // a synchronous run taking longer is stopped
};

/// Throws InvalidInput naming the field when the case asks for more than the limits allow: the
/// mesh, the simulated time, the whole job's work (naming the fields it grows with) and the rows of
/// its result's history (naming output.history_stride and the stride that fits).
void check_limits(const simulation::ValidatedCase& c, const ServiceLimits& limits);

/// check_limits, and what a synchronous run (POST /v1/run) takes besides: aero_model theodorsen,
/// kind response, flutter or closed_loop, timeline.tbar_end up to limits.max_sync_tbar_end. Throws
/// InvalidInput naming the field.
void check_sync_run(const simulation::ValidatedCase& c, const ServiceLimits& limits);

struct Submission {
  store::InsertOutcome outcome;
  std::optional<store::JobRecord> job;
};

class JobService {
 public:
  JobService(store::JobStore& store, Executor& executor, JobEvents& events, std::filesystem::path data_dir,
             ServiceLimits limits);

  /// Queues a validated case (or answers from the cache / the idempotency key). Throws
  /// InvalidInput when a limit is exceeded.
  Submission submit(const simulation::ValidatedCase& c, const std::optional<std::string>& idempotency_key,
                    const std::optional<std::string>& label = std::nullopt);
  store::CancelOutcome cancel(store::JobId id);
  std::optional<store::JobRecord> find(store::JobId id) { return store_.find(id); }
  store::JobPage list(std::optional<store::JobState> state, std::optional<store::JobId> before, int limit,
                      const std::optional<std::string>& label = std::nullopt) {
    return store_.list(state, before, limit, label);
  }
  /// The stored result document of a succeeded job, checked against its SHA-256. A missing or
  /// altered file throws ResultLost, after the job (and every job of that case) was failed saying
  /// so and the case left the cache.
  std::string result_text(const store::JobRecord& job);

  const ServiceLimits& limits() const { return limits_; }
  store::JobStore& store() { return store_; }
  Executor& executor() { return executor_; }
  JobEvents& events() { return events_; }

 private:
  store::JobStore& store_;
  Executor& executor_;
  JobEvents& events_;
  std::filesystem::path data_dir_;
  ServiceLimits limits_;
};

}  // namespace flutterlab::jobs
