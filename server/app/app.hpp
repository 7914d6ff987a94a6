#pragma once
// The composition root of the server: the one place that knows every layer and wires them
// together. It opens the job store under the data folder, builds the executor the options name
// (the local worker pool or Slurm job arrays), the job service over both, and the HTTP server with
// its routes over the service (docs/design.md 1).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "server/http/http_server.hpp"
#include "server/jobs/executor.hpp"
#include "server/jobs/job_service.hpp"
#include "server/slurm/slurm_client.hpp"

namespace flutterlab::app {

/// Everything `flutterlab serve` is configured with: the HTTP side and the rest.
struct ServerOptions : http::HttpOptions {
  std::filesystem::path data_dir = "var";
  int workers = 1;  // solver threads
  jobs::ServiceLimits limits;
  double lease_seconds = 30.0;
  // local: the worker pool's threads; processes: worker processes of their own
  // (ProcessPoolExecutor); slurm: job arrays (issue 8)
  std::string executor = "local";
  // With executor processes: the argv that starts one worker process (serve_main makes it), and
  // how long a worker may take to stop a canceled job before it is killed.
  std::vector<std::string> worker_command;
  double cancel_grace_seconds = 10.0;
  // A worker process whose engine has reported no progress this long fails its job and is
  // replaced (executor processes; 0: never).
  double stall_seconds = 1800.0;
  // The argv that starts a worker process of POST /v1/run (serve_main makes it with executor
  // processes or slurm); empty: the synchronous runs in the server's request threads.
  std::vector<std::string> sync_worker_command;
  server::SlurmOptions slurm;  // with executor slurm
  // A result the disk refuses is tried again for this long (jobs::ExecutorContext).
  double storage_retry_seconds = 600.0;
  jobs::ExecutorContext::WriteResult write_result = jobs::write_result;  // tests put a full disk here
};

class App {
 public:
  /// Opens the store under data_dir (creating it), builds the executor and the routes.
  /// Throws std::runtime_error (e.g. a token missing off loopback).
  App(ServerOptions options, jobs::JobRunner runner);
  ~App();

  /// Binds the listening socket; returns the port. Starts the executor.
  int bind();
  /// Serves until stop(); returns after in-flight requests are done.
  void listen();
  /// Stops HTTP, then the executor (running jobs go back to the queue). Safe from any thread.
  void stop();
  bool is_running() const;

  jobs::JobService& service();
  const ServerOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flutterlab::app
