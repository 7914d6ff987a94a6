#pragma once
// Every route the server answers, and the registration of each group. Only server/http/*.cpp
// include httplib.h.
#include <atomic>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "server/http/http_server.hpp"
#include "server/jobs/job_service.hpp"
#include "server/jobs/sync_run.hpp"

namespace httplib {
struct Response;
}

namespace flutterlab::http {
class GuardedServer;

/// One route as the contract names it: method and OpenAPI path template ("/v1/jobs/{id}").
struct RouteInfo {
  std::string method;
  std::string path;
};

/// The routes this build registers (the OpenAPI coverage test compares them with the spec).
std::vector<RouteInfo> route_table();

/// What the route groups share.
struct RouteContext {
  jobs::JobService* service = nullptr;
  std::unique_ptr<jobs::SyncRunner> sync;  // POST /v1/run
  const HttpOptions* options = nullptr;
  std::atomic<int> event_streams{0};
  std::atomic<int> sync_runs{0};
};

void register_job_routes(GuardedServer& server, RouteContext& ctx);
/// The stored result of a succeeded job as JSON; otherwise writes the problem (404, 409) and
/// returns nullopt. Shared by the result, full-scale and scaling routes.
std::optional<nlohmann::json> succeeded_result(store::JobId id, httplib::Response& res, RouteContext& ctx);
void register_catalog_routes(GuardedServer& server, RouteContext& ctx);
void register_run_routes(GuardedServer& server, RouteContext& ctx);
void register_scaling_routes(GuardedServer& server, RouteContext& ctx);
/// Whether this build has the scaling routes (server/json/scaling_json.hpp present).
bool has_scaling_routes();
/// The operations POST /v1/scaling/{operation} answers (each its own path in openapi.yaml).
std::vector<std::string> scaling_route_operations();

}  // namespace flutterlab::http
