#include "server/slurm/slurm_executor.hpp"

#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "engine/core/version.hpp"
#include "engine/runs/point_decomposition.hpp"
#include "server/jobs/case_hash.hpp"
#include "server/jobs/result_files.hpp"
#include "server/json/case_json.hpp"
#include "server/json/result_json.hpp"
#include "server/store/cluster_arrays.hpp"

namespace flutterlab::jobs {
namespace fs = std::filesystem;
using nlohmann::json;
using store::JobError;
using store::JobId;

SlurmExecutor::SlurmExecutor(ExecutorContext context, server::SlurmOptions options, double poll_seconds)
    : ctx_(std::move(context)),
      arrays_(*ctx_.store),
      client_(std::move(options)),
      poll_seconds_(poll_seconds) {}

SlurmExecutor::~SlurmExecutor() { stop(); }

void SlurmExecutor::start() {
  std::lock_guard lock(mutex_);
  if (started_) return;
  started_ = true;
  stopping_ = false;
  // 1. Arrays that an earlier server followed: this server takes them over, so recovery below
  //    does not queue their jobs again while Slurm still runs them.
  if (const int adopted = arrays_.adopt_unfinished(ctx_.owner, ctx_.lease_seconds); adopted > 0)
    std::cerr << "flutterlab: following " << adopted << " Slurm array(s) again\n";
  // 2. Any other running job of a dead owner goes back to the queue.
  ctx_.store->recover(owner_is_alive);
  thread_ = std::thread([this] { loop(); });
}

void SlurmExecutor::stop() {
  {
    std::lock_guard lock(mutex_);
    if (!started_) return;
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  std::lock_guard lock(mutex_);
  started_ = false;
  // Arrays keep running in Slurm; the next server adopts them from cluster_arrays.
}

void SlurmExecutor::job_queued() {
  {
    std::lock_guard lock(mutex_);
    work_hint_ = true;
  }
  wake_.notify_all();
}

void SlurmExecutor::cancel_running(JobId) { job_queued(); }  // the loop reads cancel_requested

ExecutorStatus SlurmExecutor::status() const {
  std::lock_guard lock(mutex_);
  return {"slurm", client_.options().max_parallel, active_, client_.options().max_parallel};
}

void SlurmExecutor::loop() {
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      if (stopping_) return;
      work_hint_ = false;
    }
    try {
      // 1. Every queued job becomes an array.
      while (std::optional<store::Claim> claim = ctx_.store->claim_next(ctx_.owner, ctx_.lease_seconds)) {
        ctx_.events->notify();
        submit(claim->job);
        std::lock_guard lock(mutex_);
        if (stopping_) return;
      }
      // 2. Follow the arrays this server holds.
      const std::vector<JobId> ids = arrays_.followed_by(ctx_.owner);
      {
        std::lock_guard lock(mutex_);
        active_ = static_cast<int>(ids.size());
      }
      for (JobId id : ids) follow(id);
      ctx_.store->renew_leases(ctx_.owner, ctx_.lease_seconds);
      // 3. Finished rows whose job is no longer running (canceled elsewhere, recovered) are closed.
      arrays_.finish_where_not_running();
    } catch (const std::exception& e) {
      std::cerr << "flutterlab: slurm executor: " << e.what() << "\n";
    }
    std::unique_lock lock(mutex_);
    wake_.wait_for(lock, std::chrono::duration<double>(poll_seconds_),
                   [&] { return stopping_ || work_hint_; });
  }
}

void SlurmExecutor::submit(const store::JobRecord& job) {
  try {
    const simulation::ValidatedCase c = server::case_from_json(json::parse(job.case_json));
    const std::vector<simulation::Case> points =
        runs::expand_points(c).value_or(std::vector<simulation::Case>{c.value()});
    store::ClusterArray row;
    row.job_id = job.id;
    std::vector<std::string> documents;
    for (const simulation::Case& p : points) {
      const std::string hash = jobs::input_hash_of(p);
      if (const std::optional<store::ResultEntry> cached =
              find_intact_result(*ctx_.store, ctx_.data_dir, hash)) {
        row.points.push_back({hash, std::nullopt, cached->path});
      } else {
        row.points.push_back({hash, static_cast<int>(documents.size()), std::nullopt});
        documents.push_back(server::case_to_json(p).dump());
      }
    }
    const fs::path dir =
        client_.options().shared_dir / ("job-" + std::to_string(job.id) + "-" + job.input_hash.substr(0, 12));
    server::ArrayJob array;
    if (!documents.empty())
      array = client_.submit_array("flutterlab-" + std::to_string(job.id), dir, documents);
    row.array_job_id = static_cast<std::int64_t>(array.array_job_id);
    row.dir = dir.string();
    row.n_tasks = static_cast<int>(documents.size());
    arrays_.insert(row);
    bool cancel = false;  // the array's id in the job's stage from the start, for people and scripts
    ctx_.store->record_progress(
        job.id, ctx_.owner,
        {0.0,
         "slurm array " + std::to_string(array.array_job_id) + ": submitted " +
             std::to_string(documents.size()) + " of " + std::to_string(points.size()) + " points",
         std::nullopt, 0},
        ctx_.lease_seconds, cancel);
  } catch (const InvalidInput& e) {
    const InputError first = e.errors().empty() ? InputError{} : e.errors().front();
    ctx_.store->complete_failed(job.id, ctx_.owner, JobError{"input", e.what(), first.field});
  } catch (const std::exception& e) {
    ctx_.store->complete_failed(job.id, ctx_.owner, JobError{"system", e.what(), ""});
  }
  ctx_.events->notify();
}

void SlurmExecutor::follow(JobId id) {
  const std::optional<store::ClusterArray> row = arrays_.find(id);
  if (!row) return;
  server::ArrayJob array;
  array.array_job_id = static_cast<long>(row->array_job_id);
  array.dir = row->dir;
  array.n_tasks = row->n_tasks;
  const std::vector<store::ClusterPoint>& points = row->points;
  const std::optional<store::JobRecord> job = ctx_.store->find(id);
  if (!job || job->state != store::JobState::running || job->lease_owner != ctx_.owner) return;
  try {
    // 1. A cancel asked through the API: scancel the array.
    if (job->cancel_requested) {
      if (array.array_job_id != 0) client_.cancel(array);
      ctx_.store->complete_canceled(id, ctx_.owner);
      arrays_.finish(id);
      ctx_.events->notify();
      return;
    }
    // 2. Where each point stands.
    const std::vector<server::TaskStatus> tasks =
        array.n_tasks > 0 ? client_.poll(array) : std::vector<server::TaskStatus>{};
    const std::size_t n_points = points.size();
    std::size_t done = 0, running = 0;
    for (std::size_t i = 0; i < n_points; ++i) {
      if (points[i].cached) {
        ++done;
        continue;
      }
      const server::TaskStatus& t = tasks.at(static_cast<std::size_t>(*points[i].task));
      switch (t.state) {
        case server::TaskState::succeeded:
          ++done;
          break;
        case server::TaskState::running:
          ++running;
          break;
        case server::TaskState::queued:
          break;
        case server::TaskState::canceled:
          ctx_.store->complete_canceled(id, ctx_.owner);
          arrays_.finish(id);
          ctx_.events->notify();
          return;
        case server::TaskState::failed: {
          if (array.array_job_id != 0) client_.cancel(array);  // the rest cannot give a result
          ctx_.store->complete_failed(id, ctx_.owner,
                                      JobError{"system",
                                               "point " + std::to_string(i + 1) + "/" +
                                                   std::to_string(n_points) + " failed in Slurm: " + t.reason,
                                               ""});
          arrays_.finish(id);
          ctx_.events->notify();
          return;
        }
      }
    }
    if (done < n_points) {
      store::ProgressUpdate u{static_cast<double>(done) / static_cast<double>(n_points),
                              "slurm array " + std::to_string(array.array_job_id) + ": " +
                                  std::to_string(done) + "/" + std::to_string(n_points) + " points done, " +
                                  std::to_string(running) + " running",
                              std::nullopt, static_cast<std::int64_t>(done)};
      bool cancel = false;
      ctx_.store->record_progress(id, ctx_.owner, u, ctx_.lease_seconds, cancel);
      ctx_.events->notify();
      return;
    }
    // 3. Every point is done: gather, store the points in the cache, then the job's result. A write
    //    that fails (a full disk) leaves the job followed: the tasks' results stay on the shared
    //    disk and the next poll tries again, for ExecutorContext::storage_retry_seconds.
    const simulation::ValidatedCase c = server::case_from_json(json::parse(job->case_json));
    // A write or a row the store refuses: tried again at the next poll, until the time is up.
    const auto wait_or_give_up = [&](const std::string& reason) {
      const auto now = std::chrono::steady_clock::now();
      const auto since = storage_failing_since_.try_emplace(id, now).first->second;
      const double waited = std::chrono::duration<double>(now - since).count();
      if (waited < ctx_.storage_retry_seconds) throw StorageWait(reason);
      storage_failing_since_.erase(id);
      throw storage_given_up(reason, waited);
    };
    const auto store = [&](const std::string& hash, const std::string& text) {
      try {
        return ctx_.write_result(ctx_.data_dir, hash, text);
      } catch (const std::exception& e) {
        wait_or_give_up(e.what());
        throw;  // not reached: wait_or_give_up throws
      }
    };
    try {
      std::vector<simulation::RunResult> results;
      for (const store::ClusterPoint& p : points) {
        const fs::path file =
            p.cached ? ctx_.data_dir / *p.cached : server::SlurmClient::result_path(array, *p.task);
        const std::string text = read_file(file);
        results.push_back(server::result_from_json(json::parse(text)));
        if (!p.cached) {
          const std::string& hash = p.hash;
          if (!find_intact_result(*ctx_.store, ctx_.data_dir, hash)) {
            const StoredFile f = store(hash, text);
            ctx_.store->record_result(hash, f.relative_path, f.sha256, engine_version);
          }
        }
      }
      const simulation::RunResult gathered = runs::gather_points(c, results);
      const StoredFile f = store(job->input_hash, server::result_to_json(gathered, c).dump());
      ctx_.store->complete_succeeded(id, ctx_.owner, f.relative_path, false, engine_version, f.sha256);
    } catch (const store::DatabaseError& e) {
      wait_or_give_up(e.what());  // the store refused a row (its disk is full): not the job's failure
    }
    storage_failing_since_.erase(id);
    arrays_.finish(id);
    ctx_.events->notify();
  } catch (const StorageWait& e) {
    report_storage_wait(ctx_, id, e.what());
  } catch (const StorageFailed& e) {
    ctx_.store->complete_failed(id, ctx_.owner, JobError{"storage", e.what(), ""});
    arrays_.finish(id);
    ctx_.events->notify();
  } catch (const std::exception& e) {
    ctx_.store->complete_failed(id, ctx_.owner, JobError{"internal", e.what(), ""});
    arrays_.finish(id);
    ctx_.events->notify();
  }
}

}  // namespace flutterlab::jobs
