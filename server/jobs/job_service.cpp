#include "server/jobs/job_service.hpp"

#include <algorithm>

#include "common/number_text.hpp"
#include "engine/case/case_fields.hpp"
#include "engine/case/case_mesh.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/version.hpp"
#include "engine/runs/work_estimate.hpp"
#include "server/jobs/case_hash.hpp"
#include "server/jobs/result_files.hpp"
#include "server/json/case_json.hpp"

namespace flutterlab::jobs {

void check_limits(const simulation::ValidatedCase& validated, const ServiceLimits& limits) {
  const simulation::Case& c = validated.value();
  std::vector<InputError> errors;
  if (const long long nodes = simulation::effective_mesh_node_count(c.mesh); nodes > limits.max_mesh_nodes)
    errors.push_back({"mesh.ni", "mesh of " + std::to_string(nodes) +
                                     " nodes (ni x nj) exceeds this server's limit of " +
                                     std::to_string(limits.max_mesh_nodes)});
  if (c.timeline.tbar_end > limits.max_tbar_end)
    errors.push_back({"timeline.tbar_end", "simulated time " + general_text(c.timeline.tbar_end) +
                                               " exceeds this server's limit of " +
                                               general_text(limits.max_tbar_end)});
  if (!errors.empty()) throw InvalidInput(std::move(errors));
  // The whole job: a case of modest mesh and time can still ask for hours (a map of many seeds).
  const runs::WorkEstimate w = runs::estimate_work(c);
  auto refuse = [&](const std::string& what) {
    std::string names;
    for (const std::string& f : w.fields) names += (names.empty() ? "" : ", ") + f;
    for (const std::string& f : w.fields) errors.push_back({f, what + "; it grows with " + names});
    if (errors.empty()) errors.push_back({"kind", what});
    throw InvalidInput(std::move(errors));
  };
  if (w.node_updates > limits.max_node_updates)
    refuse("this job would take up to " + general_text(w.node_updates) + " node updates (" +
           general_text(w.runs) + " runs on " + general_text(w.mesh_nodes) +
           " nodes), past this server's budget of " + general_text(limits.max_node_updates));
  if (w.time_steps > limits.max_time_steps)
    refuse("this job would take up to " + general_text(w.time_steps) + " time steps (" +
           general_text(w.runs) + " runs), past this server's budget of " +
           general_text(limits.max_time_steps));
  if (w.history_rows > limits.max_result_rows) {
    // The smallest stride whose history fits (rows fall with the stride; a search from the ratio).
    const int stride_max = 100'000;  // output.history_stride's range
    int fits =
        std::max(c.output.history_stride,
                 static_cast<int>(std::min<double>(stride_max, w.history_steps / limits.max_result_rows)));
    while (fits < stride_max && runs::history_rows_of(w.history_steps, fits) > limits.max_result_rows) ++fits;
    const std::string fix = runs::history_rows_of(w.history_steps, fits) <= limits.max_result_rows
                                ? "; output.history_stride " + std::to_string(fits) + " or more fits"
                                : "; no output.history_stride fits, shorten the run";
    const std::string what = "the result's history would hold " + general_text(w.history_rows) + " rows (" +
                             general_text(w.history_steps) + " time steps at output.history_stride " +
                             std::to_string(c.output.history_stride) + "), past this server's limit of " +
                             general_text(limits.max_result_rows) + fix;
    errors.push_back({w.history_fields.front(), what});
    for (std::size_t i = 1; i < w.history_fields.size(); ++i)
      errors.push_back(
          {w.history_fields[i], "the result's history grows with it (see " + w.history_fields.front() + ")"});
  }
  if (w.sample_rows > limits.max_result_rows)
    errors.push_back(
        {"controller.sample_period_tau",
         "the result's table samples would hold " + general_text(w.sample_rows) +
             " rows (one per controller sample to timeline.tbar_end), past this server's limit of " +
             general_text(limits.max_result_rows) +
             " rows; a longer controller.sample_period_tau or a shorter timeline.tbar_end fits"});
  if (!errors.empty()) throw InvalidInput(std::move(errors));
}

void check_sync_run(const simulation::ValidatedCase& c, const ServiceLimits& limits) {
  check_limits(c, limits);
  if (c->flow.aero_model != simulation::AeroModel::theodorsen)
    throw InvalidInput("flow.aero_model",
                       "synchronous runs take aero_model 'theodorsen'; submit Euler cases to POST /v1/jobs");
  using simulation::CaseKind;
  if (c->kind != CaseKind::response && c->kind != CaseKind::flutter && c->kind != CaseKind::closed_loop)
    throw InvalidInput("kind", "synchronous runs take kind response, flutter or closed_loop; submit '" +
                                   std::string(simulation::to_string(c->kind)) + "' to POST /v1/jobs");
  if (c->timeline.tbar_end > limits.max_sync_tbar_end)
    throw InvalidInput("timeline.tbar_end", "synchronous runs simulate at most " +
                                                std::to_string(static_cast<int>(limits.max_sync_tbar_end)) +
                                                " tbar; submit longer runs to POST /v1/jobs");
}

JobService::JobService(store::JobStore& store, Executor& executor, JobEvents& events,
                       std::filesystem::path data_dir, ServiceLimits limits)
    : store_(store), executor_(executor), events_(events), data_dir_(std::move(data_dir)), limits_(limits) {}

Submission JobService::submit(const simulation::ValidatedCase& c,
                              const std::optional<std::string>& idempotency_key,
                              const std::optional<std::string>& label) {
  check_limits(c, limits_);
  store::NewJob job;
  job.kind = std::string(simulation::to_string(c->kind));
  job.case_json = server::canonical_case_text(c);
  job.input_hash = input_hash_of(c);
  job.idempotency_key = idempotency_key;
  job.label = label;
  job.max_queued = limits_.max_queued;
  find_intact_result(store_, data_dir_, job.input_hash);  // a damaged cached result leaves the cache here
  store::InsertResult r = store_.insert(job);
  if (r.outcome == store::InsertOutcome::created) executor_.job_queued();
  if (r.outcome == store::InsertOutcome::created || r.outcome == store::InsertOutcome::cached)
    events_.notify();
  return {r.outcome, std::move(r.job)};
}

store::CancelOutcome JobService::cancel(store::JobId id) {
  const store::CancelOutcome o = store_.request_cancel(id);
  if (o == store::CancelOutcome::requested) executor_.cancel_running(id);
  if (o == store::CancelOutcome::canceled || o == store::CancelOutcome::requested) events_.notify();
  return o;
}

std::string JobService::result_text(const store::JobRecord& job) {
  if (!job.result_path) throw ResultLost("no result file is recorded");
  const std::optional<store::ResultEntry> entry = store_.result_entry(job.input_hash);
  const std::optional<std::string> sha256 =
      entry && entry->path == *job.result_path ? entry->sha256 : std::nullopt;
  try {
    return read_result(data_dir_, *job.result_path, sha256);
  } catch (const ResultLost& e) {
    store_.forget_result(job.input_hash, e.what());
    set_aside_damaged(data_dir_, *job.result_path);
    events_.notify();
    throw;
  }
}

}  // namespace flutterlab::jobs
