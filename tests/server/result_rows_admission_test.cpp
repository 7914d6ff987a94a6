// A case whose result would hold more history rows than the server allows
// (ServiceLimits::max_result_rows) is refused at admission: POST /v1/jobs and POST /v1/run answer 422
// naming output.history_stride, with the stride that fits; that stride is accepted and its result
// fits, and the one below it is refused. A closed loop's table of controller samples is held to the
// same limit. The class is generated: Theodorsen free responses and
// closed loops (fig4) over timelines and strides, each run first by the engine itself (the test's
// own oracle of how many rows its history has), on a server whose limit is lowered to 1,500 rows so
// that short runs cross it.
#include <gtest/gtest.h>

#include <random>
#include <regex>
#include <string>

#include "engine/case/presets.hpp"
#include "engine/case/validate.hpp"
#include "engine/runs/run_case.hpp"
#include "server/app/serve.hpp"
#include "server/json/case_json.hpp"
#include "tests/server/server_fixture.hpp"

using flutterlab::testing::body_json;
using flutterlab::testing::post_json;
using flutterlab::testing::TestServer;
using nlohmann::json;

namespace {

constexpr double row_limit = 1500.0;

struct Generated {
  json doc;         // the request: a preset and overrides
  double rows = 0;  // rows of its history, run by the engine here
};

/// The rows the engine's own run of `doc` has in its history (the case as the server reads it).
double engine_rows(const json& doc) {
  const flutterlab::simulation::ValidatedCase c = flutterlab::server::case_from_json(doc);
  const flutterlab::simulation::RunResult r = flutterlab::runs::run_case(c);
  EXPECT_EQ(r.number("stopped_by_amplitude"), 0.0) << doc.dump();  // the run went to tbar_end
  return static_cast<double>(r.history->size());
}

json with_stride(json doc, int stride) {
  doc["overrides"]["output.history_stride"] = stride;
  return doc;
}

std::vector<Generated> generated_cases() {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> response_tbar(5.0, 60.0), loop_tbar(2.0, 7.0);
  const int strides[] = {1, 1, 2, 1, 3, 2};
  std::vector<Generated> out;
  for (int i = 0; i < 12; ++i) {
    json doc;
    if (i % 2 == 0)
      doc = {{"preset", "open_loop_64a006"},
             {"overrides", {{"flow.aero_model", "theodorsen"}, {"timeline.tbar_end", response_tbar(rng)}}}};
    else
      doc = {{"preset", "fig4"},
             {"overrides",
              {{"flow.aero_model", "theodorsen"},
               {"timeline.tbar_end", loop_tbar(rng)},
               {"controller.sample_period_tau", i % 4 == 1 ? 0.5 : 1.0}}}};
    doc = with_stride(doc, strides[i % 6]);
    out.push_back({doc, engine_rows(doc)});
  }
  return out;
}

/// The stride a refusal says fits ("output.history_stride N or more fits"), or 0.
int stride_that_fits(const json& problem) {
  std::smatch m;
  const std::string detail = problem.value("detail", "");
  if (!std::regex_search(detail, m, std::regex("output\\.history_stride ([0-9]+) or more fits"))) return 0;
  return std::stoi(m[1]);
}

void expect_refused_naming_the_stride(const httplib::Result& r, const std::string& what) {
  ASSERT_TRUE(r) << what;
  ASSERT_EQ(r->status, 422) << what << ": " << r->body.substr(0, 300);
  const json p = json::parse(r->body);
  EXPECT_EQ(p["field"], "output.history_stride") << what << ": " << p.dump().substr(0, 400);
  EXPECT_NE(p["detail"].get<std::string>().find("rows"), std::string::npos) << p["detail"];
}

/// A server whose result row limit is row_limit, synchronous runs up to 60 s.
flutterlab::app::ServerOptions row_limited() {
  flutterlab::app::ServerOptions o;
  o.limits.max_result_rows = row_limit;
  o.limits.sync_wall_seconds = 60.0;
  return o;
}

}  // namespace

TEST(ResultRowsAdmission, AResultPastTheRowLimitIsRefusedSayingTheStrideThatFits) {
  TestServer server(row_limited(), 0, flutterlab::app::engine_runner());
  auto c = server.client();
  int refused = 0, accepted = 0;
  for (const Generated& g : generated_cases()) {
    const std::string what = g.doc.dump() + " (" + std::to_string(g.rows) + " rows)";
    if (g.rows <= row_limit) {
      const json result = body_json(post_json(c, "/v1/run", g.doc));
      ASSERT_TRUE(result.contains("history")) << what << ": " << result.dump().substr(0, 300);
      EXPECT_EQ(result["history"]["tbar"].size(), g.rows) << what;
      ++accepted;
      continue;
    }
    ++refused;
    for (const char* route : {"/v1/jobs", "/v1/run"}) {
      const httplib::Result r = post_json(c, route, g.doc);
      expect_refused_naming_the_stride(r, what + " on " + route);
      if (std::string(route) != "/v1/run") continue;
      const int fits = stride_that_fits(json::parse(r->body));
      ASSERT_GT(fits, g.doc["overrides"]["output.history_stride"].get<int>()) << what << ": " << r->body;
      // The stride it names fits: accepted, and the result's history is within the limit.
      const json doc_fits = with_stride(g.doc, fits);
      const double rows_fits = engine_rows(doc_fits);
      EXPECT_LE(rows_fits, row_limit) << what << " at stride " << fits;
      const json result = body_json(post_json(c, "/v1/run", doc_fits));
      ASSERT_TRUE(result.contains("history")) << what << ": " << result.dump().substr(0, 300);
      EXPECT_EQ(result["history"]["tbar"].size(), rows_fits);
      // It is the least that fits: the stride below it does not (and is refused).
      const json doc_below = with_stride(g.doc, fits - 1);
      EXPECT_GT(engine_rows(doc_below), row_limit) << what << " at stride " << fits - 1;
      expect_refused_naming_the_stride(post_json(c, "/v1/jobs", doc_below), what + " below the stride");
    }
  }
  EXPECT_GE(refused, 3);
  EXPECT_GE(accepted, 3);
  EXPECT_EQ(body_json(c.Get("/v1/jobs"))["jobs"].size(), 0u);  // nothing refused was queued
}

// A closed loop's table samples has a row per controller sample, which no stride thins: a case with
// more samples than the limit is refused naming controller.sample_period_tau, one with fewer is
// accepted; generated sample periods about the limit (the history thinned to fit by its stride).
TEST(ResultRowsAdmission, ATableOfSamplesPastTheRowLimitIsRefusedNamingTheSamplePeriod) {
  TestServer server(row_limited(), 0, flutterlab::app::engine_runner());
  auto c = server.client();
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> tbar_of(4.0, 7.0), factor_of(0.6, 1.6);
  int refused = 0, accepted = 0;
  for (int i = 0; i < 8; ++i) {
    const double tbar = tbar_of(rng);
    // About row_limit samples: Te = 2 pi tbar / row_limit, scaled either way.
    const double te = factor_of(rng) * 2.0 * 3.141592653589793 * tbar / row_limit;
    const json doc = {{"preset", "fig4"},
                      {"overrides",
                       {{"flow.aero_model", "theodorsen"},
                        {"timeline.tbar_end", tbar},
                        {"controller.sample_period_tau", te},
                        {"output.history_stride", 1000}}}};
    const flutterlab::simulation::RunResult r =
        flutterlab::runs::run_case(flutterlab::server::case_from_json(doc));
    ASSERT_EQ(r.number("stopped_by_amplitude"), 0.0) << doc.dump();
    const double samples = static_cast<double>(r.table("samples")->rows.size());
    ASSERT_LE(static_cast<double>(r.history->size()), row_limit) << doc.dump();
    const httplib::Result answer = post_json(c, "/v1/run", doc);
    ASSERT_TRUE(answer);
    if (samples > row_limit) {
      ++refused;
      ASSERT_EQ(answer->status, 422) << doc.dump() << " (" << samples
                                     << " samples): " << answer->body.substr(0, 300);
      const json p = json::parse(answer->body);
      EXPECT_EQ(p["field"], "controller.sample_period_tau") << p.dump().substr(0, 400);
      EXPECT_NE(p["detail"].get<std::string>().find("samples"), std::string::npos) << p["detail"];
    } else {
      ++accepted;
      EXPECT_EQ(answer->status, 200) << doc.dump() << " (" << samples
                                     << " samples): " << answer->body.substr(0, 300);
      EXPECT_EQ(json::parse(answer->body)["tables"]["samples"]["rows"].size(), samples);
    }
  }
  EXPECT_GE(refused, 2);
  EXPECT_GE(accepted, 2);
}

// The limit is the server's: GET /v1/health says it.
TEST(ResultRowsAdmission, TheHealthDocumentSaysTheLimit) {
  TestServer server(row_limited());
  auto c = server.client();
  EXPECT_EQ(body_json(c.Get("/v1/health"))["limits"]["max_result_rows"], row_limit);
}
