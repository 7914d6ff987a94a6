#pragma once
// The HTTP side of the server: cpp-httplib (its own pool of request threads) with the routes and
// the hardening of docs/api.md "Limits" (payload cap, keep-alive 1 s, timeouts, problem+json for
// every error, no exception text leaked), in front of a job service that server/app/ builds.
// httplib.h stays out of this header.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "server/jobs/executor.hpp"
#include "server/jobs/job_service.hpp"
#include "server/jobs/sync_run.hpp"

namespace flutterlab::http {

/// What the HTTP side needs to know: where to listen, who may write, and the connection limits.
struct HttpOptions {
  std::string host = "127.0.0.1";
  int port = 8080;                // 0: an ephemeral port (bind() returns it)
  std::filesystem::path web_dir;  // empty: no web pages
  int http_threads = 16;
  std::string token;                         // bearer token for writes; required off 127.0.0.1
  std::vector<std::string> public_hosts;     // Host names accepted besides loopback and the bound address
  std::size_t max_body_bytes = 1 << 20;      // 413 past this (Content-Length, or as read when chunked)
  std::size_t max_header_bytes = 32 * 1024;  // request line and headers; 431 past this
  int max_headers = 100;                     // header lines; 431 past this
  int header_timeout_seconds = 5;            // to send the request line and headers
  int body_timeout_seconds = 10;             // to send the body
  int answer_timeout_seconds = 30;           // to take the whole answer (event streams excepted)
  int max_event_streams = 8;                 // concurrent SSE streams, on threads of their own; 429 past this
  int max_sync_runs = 2;                     // concurrent POST /v1/run; 429 past this
  int keep_alive_seconds = 1;                // short, so stop() is quick (docs/api.md, "Limits")
  bool access_log = false;
};

/// True for the addresses that need no token: 127.0.0.1, ::1, localhost.
bool is_default_loopback(const std::string& host);

/// The host name of a Host header ("127.0.0.1:8080" -> "127.0.0.1", "[::1]:80" -> "::1"), lower case.
std::string host_header_name(const std::string& host_header);

class HttpServer {
 public:
  /// Builds the routes over `service`; `sync` runs POST /v1/run. Throws std::runtime_error
  /// (e.g. a web folder that would shadow the API).
  HttpServer(const HttpOptions& options, jobs::JobService& service, std::unique_ptr<jobs::SyncRunner> sync);
  ~HttpServer();

  /// Binds the listening socket; returns the port.
  int bind();
  /// Serves until stop(); returns after in-flight requests are done. Binds first if bind() was not called.
  void listen();
  /// Stops serving (after bind(); once). Not safe to call from two threads at once: App serialises it.
  void stop();
  bool is_running() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flutterlab::http
