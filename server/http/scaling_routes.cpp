// GET /v1/scaling (the operations) and POST /v1/scaling/{operation}: the scaling module,
// synchronously (server/json/scaling_json.hpp). Built only when that header is in the tree.
#include <httplib.h>

#include "server/http/guarded_server.hpp"
#include "server/http/problem.hpp"
#include "server/http/routes.hpp"

#if __has_include("server/json/scaling_json.hpp")
#include "server/json/scaling_json.hpp"
#define FLUTTERLAB_HAS_SCALING 1
#else
#define FLUTTERLAB_HAS_SCALING 0
#endif

namespace flutterlab::http {
using nlohmann::json;

bool has_scaling_routes() { return FLUTTERLAB_HAS_SCALING != 0; }

void register_scaling_routes([[maybe_unused]] GuardedServer& server, [[maybe_unused]] RouteContext& ctx) {
#if FLUTTERLAB_HAS_SCALING
  server.Get("/v1/scaling", [](const httplib::Request&, httplib::Response& res) {
    send_json(res, 200, {{"operations", server::scaling_operations()}});
  });
  server.Post(R"(/v1/scaling/([a-z_]{1,40}))", [](const httplib::Request& req, httplib::Response& res) {
    const std::string operation = req.matches[1].str();
    const std::vector<std::string> known = server::scaling_operations();
    if (std::find(known.begin(), known.end(), operation) == known.end()) {
      std::string names;
      for (const std::string& n : known) names += (names.empty() ? "" : ", ") + n;
      return send_problem(res, 404, "no scaling operation '" + operation + "'; known: " + names, "operation");
    }
    json doc;
    if (!parse_json_body(req, res, doc)) return;
    send_json(res, 200, server::handle_scaling(operation, doc));  // InvalidInput -> 422
  });
#endif
}

}  // namespace flutterlab::http
