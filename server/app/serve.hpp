#pragma once
// The life of the two long-running commands: `flutterlab serve` (the App until a stop signal) and
// `flutterlab worker` (a worker pool on a data folder, without HTTP), with the graceful stop on
// SIGTERM/SIGINT (a thread in sigwait, never work in a signal handler). The CLI parses their flags.
#include <filesystem>
#include <functional>
#include <thread>

#include "server/app/app.hpp"

namespace flutterlab::app {

/// Blocks SIGTERM and SIGINT in this thread and every thread it starts later; call first.
void block_stop_signals();

/// A thread that waits for SIGTERM/SIGINT and calls `on_stop` once. finish() ends it either way.
class StopSignalWatcher {
 public:
  explicit StopSignalWatcher(std::function<void()> on_stop);
  ~StopSignalWatcher();
  void finish();

 private:
  std::thread thread_;
  bool finished_ = false;
};

/// The production runner: runs::run_case.
jobs::JobRunner engine_runner();

/// Serves with `runner` until a stop signal (after block_stop_signals()): store, migrations,
/// executor and routes; prints the listening line on stdout; returns 0 after a graceful stop.
/// Throws what building or binding the server throws.
int serve(const ServerOptions& options, jobs::JobRunner runner);

/// What `flutterlab worker` (and a worker process of `serve --executor processes`) runs with.
struct WorkOptions {
  std::filesystem::path data_dir = "var";
  int workers = 1;     // threads taking jobs
  int core_share = 0;  // jobs sharing the cores (LocalPoolExecutor); 0: workers
  double lease_seconds = 30.0;
  double storage_retry_seconds = 600.0;
  double stall_seconds = 0.0;  // a worker process's stall watchdog (ExecutorContext::stall_seconds)
  // A worker process's wake pipe from its server (-1: none): a byte means a job was queued; its
  // end means the server is gone, and the worker stops as on SIGTERM.
  int wake_fd = -1;
};

/// Runs the queued jobs of the data folder until a stop signal (after block_stop_signals());
/// prints the worker line on stdout; returns 0.
int work(const WorkOptions& options, jobs::JobRunner runner);

}  // namespace flutterlab::app
