#include "server/app/app.hpp"

#include <iostream>
#include <mutex>

#include "server/jobs/local_pool_executor.hpp"
#include "server/jobs/process_pool_executor.hpp"
#include "server/jobs/result_files.hpp"
#include "server/slurm/slurm_executor.hpp"
#include "server/store/job_store.hpp"

namespace flutterlab::app {

namespace {
/// The executor the options name: the local worker pool, worker processes, or Slurm job arrays.
std::unique_ptr<jobs::Executor> make_executor(const ServerOptions& o, jobs::ExecutorContext ctx) {
  ctx.write_result = o.write_result;
  ctx.storage_retry_seconds = o.storage_retry_seconds;
  if (o.executor == "slurm") return std::make_unique<jobs::SlurmExecutor>(std::move(ctx), o.slurm);
  if (o.executor == "processes")
    return std::make_unique<jobs::ProcessPoolExecutor>(std::move(ctx), o.workers, o.worker_command,
                                                       o.cancel_grace_seconds);
  return std::make_unique<jobs::LocalPoolExecutor>(std::move(ctx), o.workers);
}

/// Where POST /v1/run runs: worker processes when the options name their command, else here.
std::unique_ptr<jobs::SyncRunner> make_sync_runner(const ServerOptions& o, const jobs::JobRunner& runner) {
  if (!o.sync_worker_command.empty()) return std::make_unique<jobs::ProcessSyncRunner>(o.sync_worker_command);
  return std::make_unique<jobs::InProcessSyncRunner>(runner);
}

/// Removes the temporary files of result writes an earlier process left, saying so; returns how many.
int remove_leftover_temporaries(const std::filesystem::path& data_dir) {
  const int removed = jobs::remove_orphaned_temporaries(data_dir);
  if (removed > 0)
    std::cerr << "flutterlab: removed " << removed << " unfinished result file(s) of an earlier run\n";
  return removed;
}
}  // namespace

struct App::Impl {
  ServerOptions options;
  store::JobStore store;
  jobs::JobEvents events;
  std::unique_ptr<jobs::Executor> executor;
  jobs::JobService service;
  int leftover_temporaries;  // removed before the routes are built
  http::HttpServer http;
  bool bound = false;
  std::mutex stop_mutex;

  Impl(ServerOptions o, jobs::JobRunner runner)
      : options(std::move(o)),
        store(
            (std::filesystem::create_directories(options.data_dir), options.data_dir / "flutterlab.sqlite3")),
        executor(
            make_executor(options, jobs::ExecutorContext{&store, &events, options.data_dir, runner,
                                                         jobs::process_owner_id(), options.lease_seconds})),
        service(store, *executor, events, options.data_dir, options.limits),
        leftover_temporaries(remove_leftover_temporaries(options.data_dir)),
        http(options, service, make_sync_runner(options, runner)) {}
};

App::App(ServerOptions options, jobs::JobRunner runner) {
  if (!http::is_default_loopback(options.host) && options.token.empty())
    throw std::runtime_error("binding " + options.host +
                             " (not 127.0.0.1) needs a token for writes: --token T or FLUTTERLAB_TOKEN");
  impl_ = std::make_unique<Impl>(std::move(options), std::move(runner));
}

App::~App() { stop(); }

int App::bind() {
  const int port = impl_->http.bind();
  impl_->bound = true;
  impl_->executor->start();
  return port;
}

void App::listen() {
  if (!impl_->bound) bind();
  impl_->http.listen();
}

void App::stop() {
  if (!impl_) return;
  // One stop at a time (the signal watcher and main may both call it); the second waits.
  std::lock_guard lock(impl_->stop_mutex);
  impl_->http.stop();
  impl_->executor->stop();
}

bool App::is_running() const { return impl_->http.is_running(); }
jobs::JobService& App::service() { return impl_->service; }
const ServerOptions& App::options() const { return impl_->options; }

}  // namespace flutterlab::app
