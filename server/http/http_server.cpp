#include "server/http/http_server.hpp"

#include <httplib.h>
#include <openssl/crypto.h>
#include <sys/socket.h>

#include <chrono>
#include <iostream>
#include <thread>

#include "server/http/guarded_server.hpp"
#include "server/http/problem.hpp"
#include "server/http/routes.hpp"

namespace flutterlab::http {
using nlohmann::json;

bool is_default_loopback(const std::string& host) {
  return host == "127.0.0.1" || host == "localhost" || host == "::1";
}

std::string host_header_name(const std::string& header) {
  std::string name;
  if (!header.empty() && header.front() == '[') {
    const auto close = header.find(']');
    name = header.substr(1, close == std::string::npos ? std::string::npos : close - 1);
  } else {
    const auto colon = header.rfind(':');
    name = header.substr(0, colon);
  }
  for (char& ch : name) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return name;
}

std::vector<RouteInfo> route_table() {
  std::vector<RouteInfo> routes = {
      {"GET", "/"},
      {"GET", "/v1/health"},
      {"GET", "/v1/openapi.yaml"},
      {"GET", "/v1/presets"},
      {"GET", "/v1/airfoils"},
      {"GET", "/v1/case-fields"},
      {"GET", "/v1/summary-fields"},
      {"POST", "/v1/jobs"},
      {"GET", "/v1/jobs"},
      {"GET", "/v1/jobs/{id}"},
      {"POST", "/v1/jobs/{id}/cancel"},
      {"POST", "/v1/jobs/{id}/full-scale"},
      {"GET", "/v1/jobs/{id}/result"},
      {"GET", "/v1/jobs/{id}/events"},
      {"POST", "/v1/run"},
  };
  if (has_scaling_routes()) {
    routes.push_back({"GET", "/v1/scaling"});
    for (const std::string& op : scaling_route_operations()) routes.push_back({"POST", "/v1/scaling/" + op});
  }
  return routes;
}

struct HttpServer::Impl {
  const HttpOptions options;
  RouteContext ctx;
  GuardedServer server;
  bool bound = false;
  bool stopped = false;

  Impl(const HttpOptions& o, jobs::JobService& service, std::unique_ptr<jobs::SyncRunner> sync)
      : options(o), server(connection_limits(options)) {
    ctx.service = &service;
    ctx.sync = std::move(sync);
    ctx.options = &options;
    configure();
  }

  static ConnectionLimits connection_limits(const HttpOptions& o) {
    ConnectionLimits l;
    l.header_timeout = std::chrono::seconds(o.header_timeout_seconds);
    l.body_timeout = std::chrono::seconds(o.body_timeout_seconds);
    l.answer_timeout = std::chrono::seconds(o.answer_timeout_seconds);
    l.keep_alive = std::chrono::seconds(o.keep_alive_seconds);
    l.max_header_bytes = o.max_header_bytes;
    l.max_body_bytes = o.max_body_bytes;
    // Half the ordinary threads may wait for or read requests; the rest always serve answers.
    l.max_reading = std::max(1, o.http_threads / 2);
    return l;
  }

  bool authorized(const httplib::Request& req) const {
    const std::string expected = "Bearer " + options.token;
    const std::string got = req.get_header_value("Authorization");
    return got.size() == expected.size() && CRYPTO_memcmp(got.data(), expected.data(), got.size()) == 0;
  }

  /// The Host names this server answers to: loopback, the bound address, --public-host, and the
  /// address the client connected to (a DNS-rebinding page sends its own name, never that).
  bool allowed_host(const httplib::Request& req) const {
    const std::string name = host_header_name(req.get_header_value("Host"));
    if (is_default_loopback(name) || name == host_header_name(options.host) || name == req.local_addr)
      return true;
    for (const std::string& h : options.public_hosts)
      if (name == host_header_name(h)) return true;
    return false;
  }

  /// Same origin: the Origin's authority is the Host the request was sent to.
  static bool same_origin(const httplib::Request& req) {
    const std::string origin = req.get_header_value("Origin");
    const std::string host = req.get_header_value("Host");
    for (const char* scheme : {"http://", "https://"})
      if (origin.size() == std::string(scheme).size() + host.size() && origin.rfind(scheme, 0) == 0 &&
          std::equal(host.begin(), host.end(), origin.begin() + static_cast<long>(std::string(scheme).size()),
                     [](char a, char b) {
                       return std::tolower(static_cast<unsigned char>(a)) ==
                              std::tolower(static_cast<unsigned char>(b));
                     }))
        return true;
    return false;
  }

  /// The checks every request passes before its route: Host, header sizes, the announced body,
  /// then for writes the origin, the token and the media type. Answers and returns Handled when one fails.
  httplib::Server::HandlerResponse admit(const httplib::Request& req, httplib::Response& res) {
    using R = httplib::Server::HandlerResponse;
    if (!req.has_header("Host") && req.version != "HTTP/1.0") {
      send_problem(res, 400, "an HTTP/1.1 request needs a Host header", "Host");
      return R::Handled;
    }
    if (req.has_header("Host") && !allowed_host(req)) {
      send_problem(res, 421,
                   "this server does not answer to the host name '" +
                       req.get_header_value("Host").substr(0, 100) +
                       "'; use 127.0.0.1 or localhost, or start it with --public-host NAME",
                   "Host");
      return R::Handled;
    }
    // httplib adds REMOTE_ADDR, REMOTE_PORT, LOCAL_ADDR and LOCAL_PORT to the headers it read.
    if (static_cast<int>(req.headers.size()) > options.max_headers + 4) {
      GuardedServer::close_after_answer();
      send_problem(res, 431, "more than " + std::to_string(options.max_headers) + " header lines");
      return R::Handled;
    }
    if (req.has_header("Content-Length")) {
      const std::string v = req.get_header_value("Content-Length");
      std::uint64_t length = 0;
      const bool digits =
          !v.empty() && v.size() <= 19 && v.find_first_not_of("0123456789") == std::string::npos;
      if (digits) length = std::stoull(v);
      if (!digits || length > options.max_body_bytes) {
        GuardedServer::close_after_answer();  // the body is not read
        send_problem(res, digits ? 413 : 400,
                     digits ? "the request body of " + v + " bytes is larger than this server accepts (" +
                                  std::to_string(options.max_body_bytes) + " bytes)"
                            : "Content-Length must be a number of bytes",
                     "Content-Length");
        return R::Handled;
      }
    }
    const bool write = req.method != "GET" && req.method != "HEAD" && req.method != "OPTIONS";
    if (!write) return R::Unhandled;
    if (req.has_header("Origin") && !same_origin(req)) {
      GuardedServer::close_after_answer();
      send_problem(res, 403,
                   "cross-origin " + req.method + " requests are refused (Origin '" +
                       req.get_header_value("Origin").substr(0, 100) + "')",
                   "Origin");
      return R::Handled;
    }
    if (!options.token.empty() && !authorized(req)) {
      GuardedServer::close_after_answer();
      res.set_header("WWW-Authenticate", "Bearer realm=\"flutterlab\"");
      send_problem(res, 401,
                   "this server needs 'Authorization: Bearer <token>' for " + req.method + " requests",
                   "Authorization");
      return R::Handled;
    }
    const std::string type = req.get_header_value("Content-Type");
    if (type.substr(0, type.find(';')) != "application/json") {
      GuardedServer::close_after_answer();
      send_problem(res, 415,
                   req.method + " requests take Content-Type: application/json (got '" +
                       (type.empty() ? std::string("none") : type.substr(0, 100)) + "')",
                   "Content-Type");
      return R::Handled;
    }
    return R::Unhandled;
  }

  void configure() {
    // 1. Threads, sizes and timeouts (the .so's macros are frozen; use setters).
    //    Event streams hold a thread each for a job's life: they get threads of their own on top of
    //    the ordinary ones, and the cap keeps them from taking more.
    const int n = options.http_threads + options.max_event_streams;
    server.new_task_queue = [n] { return new httplib::ThreadPool(static_cast<std::size_t>(n)); };
    server.set_payload_max_length(options.max_body_bytes);
    server.set_keep_alive_timeout(options.keep_alive_seconds);
    server.set_keep_alive_max_count(1000);
    server.set_tcp_nodelay(true);  // small JSON answers: no 40 ms Nagle / delayed-ACK stalls
    server.set_read_timeout(5);
    server.set_write_timeout(5);

    // 2. Host, sizes, origin, token and media type before any route reads the body.
    server.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      try {
        return admit(req, res);
      } catch (...) {
        send_problem(res, 400, "the request could not be read");
        return httplib::Server::HandlerResponse::Handled;
      }
    });
    // A body announced as too large is refused before the client sends it.
    server.set_expect_100_continue_handler([this](const httplib::Request& req, httplib::Response& res) {
      const std::string v = req.get_header_value("Content-Length");
      if (!v.empty() && v.size() <= 19 && v.find_first_not_of("0123456789") == std::string::npos &&
          std::stoull(v) <= options.max_body_bytes)
        return 100;
      GuardedServer::close_after_answer();
      res.status = 413;
      return 413;
    });

    // 3. Errors: problem+json everywhere, nothing of an exception's text leaks except our own
    //    input messages, and no handler of an error can throw past itself.
    server.set_exception_handler(
        [](const httplib::Request& req, httplib::Response& res, std::exception_ptr ep) {
          try {
            try {
              std::rethrow_exception(ep);
            } catch (const MalformedDocument& e) {
              send_input_error(res, e, 400);
            } catch (const InvalidInput& e) {
              send_input_error(res, e, 422);
            } catch (const json::exception& e) {
              send_problem(res, 400, std::string("malformed document: ") + e.what());
            } catch (const std::exception& e) {
              std::cerr << "flutterlab: " << req.method << " " << req.path.substr(0, 200) << ": " << e.what()
                        << "\n";
              send_problem(res, 500, "internal error; the server log has the details");
            }
          } catch (...) {
            res.status = 500;
            res.set_content(
                R"({"type":"about:blank","title":"internal error","status":500,"detail":"internal error"})",
                "application/problem+json");
          }
        });
    server.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
      try {
        // What the connection's limits stopped (the read failed, httplib says 400).
        if (Connection* c = GuardedServer::current_connection()) {
          if (c->header_budget_exceeded)
            res.status = 431, res.body.clear();
          else if (c->body_budget_exceeded)
            res.status = 413, res.body.clear();
          else if (c->timed_out)
            res.status = 408, res.body.clear();
          // A request that could not be read leaves the connection at an unknown place: close it
          // after the answer rather than read what follows as the next request.
          if (c->phase == Phase::headers || c->phase == Phase::body) {
            c->close_after_answer = true;
            res.set_header("Connection", "close");
          }
        }
        if (!res.body.empty()) return;  // a route already wrote its problem document
        std::string detail = status_title(res.status);
        if (res.status == 404) detail = "no route " + req.method + " " + req.path.substr(0, 200);
        if (res.status == 408) detail = "the request was not sent in time";
        if (res.status == 413) detail = "the request body is larger than this server accepts";
        if (res.status == 414) detail = "the request line is longer than 8,192 bytes";
        if (res.status == 431) detail = "the request headers are larger than this server accepts";
        send_problem(res, res.status, detail);
      } catch (...) {
        res.set_content(R"({"type":"about:blank","title":"error","detail":"error"})",
                        "application/problem+json");
      }
    });
    if (options.access_log)
      server.set_logger([](const httplib::Request& req, const httplib::Response& res) {
        std::cerr << req.method << " " << req.path.substr(0, 200) << " " << res.status << "\n";
      });

    // 4. The routes; then the web pages at / (files cannot escape web_dir: httplib rejects '..';
    //    a v1 folder there would shadow the API, so it is refused).
    register_catalog_routes(server, ctx);
    register_job_routes(server, ctx);
    register_run_routes(server, ctx);
    register_scaling_routes(server, ctx);
    if (!options.web_dir.empty()) {
      if (std::filesystem::exists(options.web_dir / "v1"))
        throw std::runtime_error("the web folder " + options.web_dir.string() +
                                 " has a v1 entry, which would shadow the API");
      if (!server.set_mount_point("/", options.web_dir.string(), {{"Cache-Control", "no-cache"}}))
        throw std::runtime_error("cannot serve the web folder " + options.web_dir.string());
    }
  }
};

HttpServer::HttpServer(const HttpOptions& options, jobs::JobService& service,
                       std::unique_ptr<jobs::SyncRunner> sync)
    : impl_(std::make_unique<Impl>(options, service, std::move(sync))) {}

HttpServer::~HttpServer() = default;

int HttpServer::bind() {
  const HttpOptions& o = impl_->options;
  int port = o.port;
  if (port == 0) {
    port = impl_->server.bind_to_any_port(o.host);
    if (port < 0) throw std::runtime_error("cannot bind " + o.host);
  } else if (!impl_->server.bind_to_port(o.host, port)) {
    throw std::runtime_error("cannot bind " + o.host + ":" + std::to_string(port));
  }
  impl_->server.widen_backlog(512);
  impl_->bound = true;
  return port;
}

void HttpServer::listen() {
  if (!impl_->bound) bind();
  impl_->server.listen_after_bind();
}

void HttpServer::stop() {
  // httplib's stop() does nothing before listen runs: wait for it briefly.
  if (impl_->bound && !impl_->stopped) {
    impl_->stopped = true;
    for (int i = 0; i < 200 && !impl_->server.is_running(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    impl_->server.stop();
  }
}

bool HttpServer::is_running() const { return impl_->server.is_running(); }

}  // namespace flutterlab::http
