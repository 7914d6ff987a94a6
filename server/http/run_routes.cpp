// POST /v1/run: a short Theodorsen-model run or a classical flutter point, answered synchronously.
// Bounded in simulated time, wall-clock time and concurrency; anything larger goes to POST /v1/jobs.
#include <httplib.h>

#include <atomic>
#include <chrono>

#include "engine/core/errors.hpp"
#include "server/http/guarded_server.hpp"
#include "server/http/problem.hpp"
#include "server/http/routes.hpp"
#include "server/json/case_json.hpp"
#include "server/json/result_json.hpp"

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
    // A wall-clock bound through the engine's own cancel flag, checked at each progress report.
    std::atomic<bool> cancel{false};
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::milliseconds(static_cast<long>(limits.sync_wall_seconds * 1000));
    RunControl control;
    control.cancel = &cancel;
    control.on_progress = [&](const Progress&) {
      if (std::chrono::steady_clock::now() > deadline) cancel = true;
    };
    try {
      const simulation::RunResult r = ctx.runner(c, control);
      send_json(res, 200, server::result_to_json(r, c));
    } catch (const Cancelled&) {
      throw InvalidInput("timeline.tbar_end", "the run took longer than the synchronous limit of " +
                                                  std::to_string(static_cast<int>(limits.sync_wall_seconds)) +
                                                  " s; submit it to POST /v1/jobs");
    } catch (const DivergenceError& e) {
      send_problem(res, 422, std::string("the run diverged: ") + e.what());
    }
  });
}

}  // namespace flutterlab::http
