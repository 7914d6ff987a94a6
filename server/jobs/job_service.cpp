#include "server/jobs/job_service.hpp"

#include "engine/core/errors.hpp"
#include "engine/core/version.hpp"
#include "engine/simulation/case_fields.hpp"
#include "server/jobs/case_hash.hpp"
#include "server/jobs/result_files.hpp"
#include "server/json/case_json.hpp"

namespace flutterlab::jobs {

namespace {
std::string format_number(double x) {
  std::string s = std::to_string(x);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}
}  // namespace

long long effective_mesh_nodes(const simulation::MeshSpec& m) {
  long long ni = 128, nj = 32;  // paper
  if (m.preset == "coarse") ni = 64, nj = 16;
  if (m.preset == "fine") ni = 256, nj = 64;
  if (m.ni > 0) ni = m.ni;
  if (m.nj > 0) nj = m.nj;
  return ni * nj;
}

void check_limits(const simulation::Case& c, const ServiceLimits& limits) {
  std::vector<InputError> errors;
  if (const long long nodes = effective_mesh_nodes(c.mesh); nodes > limits.max_mesh_nodes)
    errors.push_back({"mesh.ni", "mesh of " + std::to_string(nodes) + " nodes (ni x nj) exceeds this server's limit of " +
                                     std::to_string(limits.max_mesh_nodes)});
  if (c.timeline.tbar_end > limits.max_tbar_end)
    errors.push_back({"timeline.tbar_end", "simulated time " + format_number(c.timeline.tbar_end) +
                                               " exceeds this server's limit of " + format_number(limits.max_tbar_end)});
  if (!errors.empty()) throw InvalidInput(std::move(errors));
}

JobService::JobService(store::JobStore& store, Executor& executor, JobEvents& events, std::filesystem::path data_dir,
                       ServiceLimits limits)
    : store_(store), executor_(executor), events_(events), data_dir_(std::move(data_dir)), limits_(limits) {}

Submission JobService::submit(const simulation::Case& c, const std::optional<std::string>& idempotency_key,
                              const std::optional<std::string>& label) {
  check_limits(c, limits_);
  store::NewJob job;
  job.kind = std::string(simulation::to_string(c.kind));
  job.case_json = server::canonical_case_text(c);
  job.input_hash = case_input_hash(job.case_json, engine_version);
  job.idempotency_key = idempotency_key;
  job.label = label;
  job.max_queued = limits_.max_queued;
  find_intact_result(store_, data_dir_, job.input_hash);  // a damaged cached result leaves the cache here
  store::InsertResult r = store_.insert(job);
  if (r.outcome == store::InsertOutcome::created) executor_.job_queued();
  if (r.outcome == store::InsertOutcome::created || r.outcome == store::InsertOutcome::cached) events_.notify();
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
  const std::optional<std::string> sha256 = entry && entry->path == *job.result_path ? entry->sha256 : std::nullopt;
  try {
    return read_result(data_dir_, *job.result_path, sha256);
  } catch (const ResultLost& e) {
    store_.forget_result(job.input_hash, e.what());
    events_.notify();
    throw;
  }
}

}  // namespace flutterlab::jobs
