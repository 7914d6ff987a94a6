#include "server/jobs/local_pool_executor.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "engine/core/version.hpp"
#include "server/jobs/result_files.hpp"
#include "server/jobs/stored_models.hpp"
#include "server/json/case_json.hpp"
#include "server/parallel/row_thread_pool.hpp"

namespace flutterlab::jobs {

using store::JobError;
using store::JobId;
using store::JobRecord;

LocalPoolExecutor::LocalPoolExecutor(ExecutorContext context, int workers, int core_share)
    : ctx_(std::move(context)),
      n_workers_(workers < 1 ? 1 : workers),
      core_share_(core_share < 1 ? n_workers_ : core_share) {}

LocalPoolExecutor::~LocalPoolExecutor() { stop(); }

void LocalPoolExecutor::start() {
  std::lock_guard lock(mutex_);
  if (started_) return;
  started_ = true;
  stopping_ = false;
  // 1. Jobs that were running when an earlier process died go back to the queue.
  const int recovered = ctx_.store->recover(owner_is_alive);
  if (recovered > 0) std::cerr << "flutterlab: requeued " << recovered << " job(s) of a previous run\n";
  // 2. The workers and the housekeeping thread.
  for (int i = 0; i < n_workers_; ++i) threads_.emplace_back([this] { worker_loop(); });
  housekeeping_ = std::thread([this] { housekeeping_loop(); });
}

void LocalPoolExecutor::stop() {
  std::lock_guard stop_lock(stop_mutex_);  // two callers must not join the same threads
  {
    std::lock_guard lock(mutex_);
    if (!started_) return;
    stopping_ = true;
    for (auto& [id, r] : running_) r->stop = true;
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
  threads_.clear();
  if (housekeeping_.joinable()) housekeeping_.join();
  std::lock_guard lock(mutex_);
  started_ = false;
}

void LocalPoolExecutor::job_queued() {
  {
    std::lock_guard lock(mutex_);
    work_hint_ = true;
  }
  wake_.notify_all();
}

void LocalPoolExecutor::cancel_running(JobId id) {
  std::lock_guard lock(mutex_);
  if (auto it = running_.find(id); it != running_.end()) {
    it->second->canceled_by_user = true;
    it->second->stop = true;
  }
}

ExecutorStatus LocalPoolExecutor::status() const {
  std::lock_guard lock(mutex_);
  return {"local", n_workers_, static_cast<int>(running_.size()), started_ ? n_workers_ : 0};
}

void LocalPoolExecutor::worker_loop() {
  for (;;) {
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
      work_hint_ = false;
    }
    std::optional<store::Claim> claim;
    try {
      claim = ctx_.store->claim_next(ctx_.owner, ctx_.lease_seconds);
    } catch (const std::exception& e) {
      std::cerr << "flutterlab: claim failed: " << e.what() << "\n";
    }
    if (!claim) {
      std::unique_lock lock(mutex_);
      // Woken by job_queued(); the timeout also picks up jobs queued by other processes.
      wake_.wait_for(lock, std::chrono::milliseconds(500), [&] { return stopping_ || work_hint_; });
      continue;
    }
    ctx_.events->notify();
    run_one(claim->job);  // catches everything: no error of a job or of the store ends the worker
    ctx_.events->notify();
  }
}

namespace {
/// Runs a write of the job's end until the store takes it: a full disk or a locked database must
/// not end the worker (nor the process), and the job must not be left without an end while the
/// store can still be written. Gives up after about 6 s; the job's lease then runs out and
/// recovery hands it to the queue again.
void record_end(const std::function<void()>& write, JobId id) {
  for (int attempt = 1;; ++attempt) {
    try {
      write();
      return;
    } catch (const std::exception& e) {
      if (attempt == 6) {
        std::cerr << "flutterlab: job " << id << ": the store did not take the job's end: " << e.what()
                  << "\n";
        return;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200 * attempt));
  }
}
}  // namespace

void LocalPoolExecutor::run_one(const JobRecord& job) {
  auto running = std::make_shared<Running>();
  {
    std::lock_guard lock(mutex_);
    running_[job.id] = running;
    if (stopping_) running->stop = true;
  }
  if (job.cancel_requested) running->canceled_by_user = true, running->stop = true;
  auto fail = [&](const JobError& error) {
    record_end([&] { ctx_.store->complete_failed(job.id, ctx_.owner, error); }, job.id);
  };
  try {
    // A case computed since this job was queued: take the stored result (when its file is whole).
    if (const std::optional<store::ResultEntry> r =
            find_intact_result(*ctx_.store, ctx_.data_dir, job.input_hash)) {
      record_end(
          [&] {
            ctx_.store->complete_succeeded(job.id, ctx_.owner, r->path, true, engine_version, r->sha256);
          },
          job.id);
    } else if (const std::optional<StoredFile> w = find_unrecorded_result(ctx_.data_dir, job.input_hash)) {
      // Computed before, by this job or one like it, but the store never took the row: taken, not
      // computed again.
      std::cerr << "flutterlab: job " << job.id << ": takes the result " << w->relative_path
                << ", written before but not recorded\n";
      record_end(
          [&] {
            ctx_.store->complete_succeeded(job.id, ctx_.owner, w->relative_path, false, engine_version,
                                           w->sha256);
          },
          job.id);
    } else {
      // The stored canonical case, read and validated once here (the store is a boundary: a job
      // may have been queued by another process); the runner takes it as it is.
      const simulation::ValidatedCase c = server::case_from_json(nlohmann::json::parse(job.case_json));
      RunControl control;
      control.cancel = &running->stop;
      StoredModels models(*ctx_.store, ctx_.data_dir);  // euler_rom: identified models, shared by every job
      control.models = &models;
      // The cores the other workers leave this job: its independent runs spread over them
      // (tasks), and its grid loops while they pay (automatic threads: an adaptive pool), or as
      // numerics.threads asks (threads_for_run). The result is the same for any count.
      server::RowThreadPool rows(server::threads_for_run(c->numerics.threads, core_share_),
                                 default_min_nodes_per_chunk, true,
                                 server::adaptive_rows(c->numerics.threads));
      control.parallel = &rows;
      server::RowThreadPool tasks(server::tasks_for_run(c->numerics.threads, core_share_), 1);
      control.tasks = &tasks;
      auto last_write = std::chrono::steady_clock::now() - std::chrono::seconds(1);
      double shown = 0.0;  // the fraction a person saw: it only grows
      control.on_progress = [&](const Progress& p) {
        running->sign_of_life();
        const auto now = std::chrono::steady_clock::now();
        if (p.fraction < 1.0 && now - last_write < std::chrono::milliseconds(100)) return;
        last_write = now;
        shown = std::max(shown, std::isfinite(p.fraction) ? std::clamp(p.fraction, 0.0, 1.0) : 0.0);
        store::ProgressUpdate u{shown, p.stage, std::nullopt, std::nullopt};
        if (std::isfinite(p.tbar)) u.tbar = p.tbar;
        if (p.iteration >= 0) u.iteration = p.iteration;
        bool cancel = false;
        try {
          const bool mine = ctx_.store->record_progress(job.id, ctx_.owner, u, ctx_.lease_seconds, cancel);
          if (cancel) running->canceled_by_user = true;
          if (cancel || !mine) running->stop = true;
        } catch (const std::exception& e) {
          // Progress is advisory: a store that cannot take it now (a full disk) does not stop the run.
          std::cerr << "flutterlab: job " << job.id << ": progress not recorded: " << e.what() << "\n";
        }
        ctx_.events->notify();
      };
      const std::string text = run_to_result_text(ctx_.runner, c, control);
      StoredFile f;
      try {
        f = store_result(job, text, *running);  // 1. the file, whole
      } catch (const StorageFailed& e) {
        fail(JobError{"storage", e.what(), ""});
        forget(job.id);
        return;
      }
      record_end(
          [&] {  // 2. the row
            ctx_.store->complete_succeeded(job.id, ctx_.owner, f.relative_path, false, engine_version,
                                           f.sha256);
          },
          job.id);
    }
  } catch (const Cancelled&) {
    if (running->canceled_by_user)
      record_end([&] { ctx_.store->complete_canceled(job.id, ctx_.owner); }, job.id);
    else
      record_end([&] { ctx_.store->release(job.id, ctx_.owner); }, job.id);  // shutting down: run it again
  } catch (const InvalidInput& e) {
    const InputError first = e.errors().empty() ? InputError{} : e.errors().front();
    fail(JobError{"input", e.what(), first.field});
  } catch (const DivergenceError& e) {
    fail(JobError{"divergence", e.what(), ""});
  } catch (const std::exception& e) {
    fail(JobError{"internal", e.what(), ""});
  } catch (...) {
    fail(JobError{"internal", "unknown error", ""});
  }
  forget(job.id);
}

StoredFile LocalPoolExecutor::store_result(const JobRecord& job, const std::string& text, Running& running) {
  const auto start = std::chrono::steady_clock::now();
  double wait = 1.0;
  for (;;) {
    running.sign_of_life();  // waiting for a disk is not a stuck engine
    std::string error;
    try {
      return ctx_.write_result(ctx_.data_dir, job.input_hash, text);
    } catch (const std::exception& e) {
      error = e.what();
    }
    const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (waited >= ctx_.storage_retry_seconds) throw storage_given_up(error, waited);
    switch (report_storage_wait(ctx_, job.id, error)) {
      case StorageWaitAnswer::keep_trying:
        break;
      case StorageWaitAnswer::canceled:
        running.canceled_by_user = true;
        throw Cancelled();
      case StorageWaitAnswer::not_mine:  // its lease ran out and another worker has it: let go
        throw Cancelled();
    }
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait);
    while (std::chrono::steady_clock::now() < until) {
      if (running.stop) throw Cancelled();  // shutting down: run again; canceled: canceled
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    wait = std::min(2.0 * wait, 30.0);
  }
}

void LocalPoolExecutor::forget(JobId id) {
  std::lock_guard lock(mutex_);
  running_.erase(id);
}

void LocalPoolExecutor::housekeeping_loop() {
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait_for(lock, std::chrono::seconds(2), [&] { return stopping_; });
      if (stopping_) return;
    }
    try {
      // Only the jobs still running here: one whose end the store did not take keeps its lease
      // until it runs out, and recover() then hands it to the queue again.
      std::vector<JobId> mine;
      {
        std::lock_guard lock(mutex_);
        for (const auto& [id, r] : running_) mine.push_back(id);
      }
      for (JobId id : ctx_.store->renew_leases(ctx_.owner, ctx_.lease_seconds, mine)) cancel_running(id);
      end_stalled();
      if (ctx_.store->recover(owner_is_alive) > 0) {
        wake_.notify_all();
        ctx_.events->notify();
      }
    } catch (const std::exception& e) {
      std::cerr << "flutterlab: housekeeping: " << e.what() << "\n";
    }
  }
}

void LocalPoolExecutor::end_stalled() {
  if (ctx_.stall_seconds <= 0.0) return;
  std::vector<JobId> stalled;
  {
    std::lock_guard lock(mutex_);
    const auto now = std::chrono::steady_clock::now().time_since_epoch().count();
    const auto limit = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                           std::chrono::duration<double>(ctx_.stall_seconds))
                           .count();
    for (const auto& [id, r] : running_)
      if (now - r->last_sign.load() > limit) stalled.push_back(id);
  }
  if (stalled.empty()) return;
  const std::string seconds = std::to_string(std::lround(ctx_.stall_seconds));
  for (JobId id : stalled) {
    std::cerr << "flutterlab: job " << id << ": the engine has reported no progress for " << seconds
              << " s; failing the job and ending this worker process\n";
    record_end(
        [&] {
          ctx_.store->complete_failed(
              id, ctx_.owner,
              JobError{"system",
                       "the engine reported no progress for " + seconds +
                           " s (stuck where it neither reports nor looks at the cancel flag); its worker "
                           "process was ended and the job not tried again (flutterlab serve --stall-seconds)",
                       ""});
        },
        id);
  }
  ctx_.events->notify();
  std::_Exit(75);  // the stuck thread cannot be stopped; the pool starts another worker process
}

}  // namespace flutterlab::jobs
