// POST /v1/run: a short Theodorsen-model run or a classical flutter point, answered synchronously.
// Bounded in simulated time, wall-clock time and concurrency; anything larger goes to POST /v1/jobs.
// Run by the context's SyncRunner: in a worker process with executor processes or slurm, so a
// fault of the engine ends that process and this request, never the server.
#include <httplib.h>

#include <atomic>
#include <iostream>

#include "engine/core/errors.hpp"
#include "server/http/guarded_server.hpp"
#include "server/http/problem.hpp"
#include "server/http/routes.hpp"
#include "server/json/case_json.hpp"

namespace flutterlab::http {
using nlohmann::json;

namespace {
struct SyncSlot {
  std::atomic<int>& count;
  ~SyncSlot() { count.fetch_sub(1); }
};
}  // namespace

void register_run_routes(GuardedServer& server, RouteContext& ctx) {
  server.Post("/v1/run", [&ctx](const httplib::Request& req, httplib::Response& res) {
    json doc;
    if (!parse_json_body(req, res, doc)) return;
    const simulation::ValidatedCase c = server::case_from_json(doc);
    const jobs::ServiceLimits& limits = ctx.service->limits();
    jobs::check_sync_run(c, limits);
    if (ctx.sync_runs.fetch_add(1) >= ctx.options->max_sync_runs) {
      ctx.sync_runs.fetch_sub(1);
      res.set_header("Retry-After", "1");
      return send_problem(res, 429, "too many synchronous runs at once; retry, or submit to POST /v1/jobs");
    }
    SyncSlot slot{ctx.sync_runs};
    try {
      res.status = 200;
      res.set_content(ctx.sync->run(c, limits.sync_wall_seconds), "application/json");
    } catch (const DivergenceError& e) {
      send_problem(res, 422, std::string("the run diverged: ") + e.what());
    } catch (const jobs::SyncRunFault& e) {
      std::cerr << "flutterlab: POST /v1/run: its worker process " << e.what() << "\n";
      send_problem(res, 500,
                   std::string("the run's worker process ") + e.what() +
                       "; the server goes on (POST /v1/jobs runs a case with up to 3 attempts)");
    }
  });
}

}  // namespace flutterlab::http
