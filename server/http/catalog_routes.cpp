// GET /v1/health, /v1/presets, /v1/airfoils, /v1/case-fields, /v1/summary-fields, /v1/openapi.yaml.
#include <httplib.h>

#include <string>

#include "engine/core/version.hpp"
#include "server/http/guarded_server.hpp"
#include "server/http/problem.hpp"
#include "server/http/routes.hpp"
#include "server/json/case_json.hpp"

namespace flutterlab::http {
using nlohmann::json;

namespace {
// api_spec/openapi.yaml, embedded at configure time by server/CMakeLists.txt in pieces.
const char* const openapi_pieces[] = {
#include "server/http/openapi_embedded.inc"
};
const std::string& openapi_yaml() {
  static const std::string text = [] {
    std::string t;
    for (const char* piece : openapi_pieces) t += piece;
    return t;
  }();
  return text;
}

json airfoils_json() {
  return json::array({
      {{"name", "NACA0012"},
       {"family", "naca_4digit"},
       {"description", "NACA 4-digit, 12 % thick, symmetric: the paper's NACA 0012 cases"}},
      {{"name", "NACA64A006"},
       {"family", "naca_64a"},
       {"description",
        "NACA 64A-series, 6 % thick (the 64A010 table scaled in thickness): the paper's 64A006 cases"}},
      {{"name", "NACA64A010"},
       {"family", "naca_64a"},
       {"description", "NACA 64A-series, 10 % thick, from tabulated ordinates"}},
      {{"name", "NACAmpxx"},
       {"family", "naca_4digit"},
       {"description",
        "any NACA 4-digit name: m = camber %, p = camber position /10, xx = thickness % "
        "(e.g. NACA2412)"}},
  });
}
}  // namespace

void register_catalog_routes(GuardedServer& server, RouteContext& ctx) {
  server.Get("/v1/health", [&ctx, &server](const httplib::Request&, httplib::Response& res) {
    const ConnectionCounts connections = server.counts();
    const jobs::ExecutorStatus ex = ctx.service->executor().status();
    const jobs::ServiceLimits& l = ctx.service->limits();
    json counts = json::object();
    for (const auto& [state, n] : ctx.service->store().count_by_state()) counts[state] = n;
    send_json(
        res, 200,
        {{"status", "ok"},
         {"engine_version", engine_version},
         {"schema_version", ctx.service->store().database().schema_version()},
         {"jobs", counts},
         {"executor", {{"name", ex.name}, {"workers", ex.workers}, {"busy", ex.busy}, {"alive", ex.alive}}},
         {"connections",
          {{"open", connections.open},
           {"reading", connections.reading},
           {"event_streams", ctx.event_streams.load()}}},
         {"limits",
          {{"max_body_bytes", ctx.options->max_body_bytes},
           {"max_queued", l.max_queued},
           {"max_mesh_nodes", l.max_mesh_nodes},
           {"max_node_updates", l.max_node_updates},
           {"max_time_steps", l.max_time_steps},
           {"max_result_rows", l.max_result_rows},
           {"max_tbar_end", l.max_tbar_end},
           {"max_sync_tbar_end", l.max_sync_tbar_end},
           {"max_event_streams", ctx.options->max_event_streams},
           {"max_header_bytes", ctx.options->max_header_bytes},
           {"max_reading_connections", server.limits().max_reading}}},
         {"scaling", has_scaling_routes()}});
  });
  server.Get("/v1/presets", [](const httplib::Request&, httplib::Response& res) {
    send_json(res, 200, {{"presets", server::presets_json()}});
  });
  server.Get("/v1/airfoils", [](const httplib::Request&, httplib::Response& res) {
    send_json(res, 200, {{"airfoils", airfoils_json()}});
  });
  server.Get("/v1/case-fields", [](const httplib::Request&, httplib::Response& res) {
    send_json(res, 200, {{"fields", server::case_fields_json()}});
  });
  server.Get("/v1/summary-fields", [](const httplib::Request&, httplib::Response& res) {
    send_json(res, 200, {{"fields", server::summary_fields_json()}});
  });
  server.Get("/v1/openapi.yaml", [](const httplib::Request&, httplib::Response& res) {
    res.status = 200;
    res.set_content(openapi_yaml(), "application/yaml");
  });
}

}  // namespace flutterlab::http
