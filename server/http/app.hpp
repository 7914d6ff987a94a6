#pragma once
// The server: HTTP (cpp-httplib, its own pool of request threads), the job store, the executor
// and the routes, with the hardening of stack-notes 2.1 (payload cap, keep-alive 1 s, timeouts,
// problem+json for every error, no exception text leaked). httplib.h stays out of this header.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "server/jobs/executor.hpp"
#include "server/jobs/job_service.hpp"
#include "server/slurm/slurm_client.hpp"

namespace flutterlab::http {

struct ServerOptions {
  std::string host = "127.0.0.1";
  int port = 8080;                       // 0: an ephemeral port (bind() returns it)
  std::filesystem::path data_dir = "var";
  std::filesystem::path web_dir;         // empty: no web pages
  int workers = 1;                       // solver threads
  int http_threads = 16;
  std::string token;                     // bearer token for writes; required off 127.0.0.1
  std::vector<std::string> public_hosts; // Host names accepted besides loopback and the bound address
  std::size_t max_body_bytes = 1 << 20;  // 413 past this (Content-Length, or as read when chunked)
  std::size_t max_header_bytes = 32 * 1024;  // request line and headers; 431 past this
  int max_headers = 100;                 // header lines; 431 past this
  int header_timeout_seconds = 5;        // to send the request line and headers
  int body_timeout_seconds = 10;         // to send the body
  int answer_timeout_seconds = 30;       // to take the whole answer (event streams excepted)
  int max_event_streams = 8;             // concurrent SSE streams, on threads of their own; 429 past this
  int max_sync_runs = 2;                 // concurrent POST /v1/run; 429 past this
  int keep_alive_seconds = 1;            // short, so stop() is quick (stack-notes 2.1)
  bool access_log = false;
  jobs::ServiceLimits limits;
  double lease_seconds = 30.0;
  std::string executor = "local";        // local: the worker pool; slurm: job arrays (issue 8)
  server::SlurmOptions slurm;            // with executor slurm
};

/// True for the addresses that need no token: 127.0.0.1, ::1, localhost.
bool is_default_loopback(const std::string& host);

/// The host name of a Host header ("127.0.0.1:8080" -> "127.0.0.1", "[::1]:80" -> "::1"), lower case.
std::string host_header_name(const std::string& host_header);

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

}  // namespace flutterlab::http
