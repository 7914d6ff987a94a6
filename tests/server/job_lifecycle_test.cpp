// The job lifecycle against a real server on a loopback port: submit -> progress events -> result
// (JSON and CSV), cancel (queued and running), cached resubmission, idempotent retries, listing.
#include <gtest/gtest.h>

#include "tests/server/server_fixture.hpp"

using flutterlab::testing::body_json;
using flutterlab::testing::is_terminal_state;
using flutterlab::testing::post_json;
using flutterlab::testing::short_case;
using flutterlab::testing::TestServer;
using flutterlab::testing::wait_for_job;
using nlohmann::json;

namespace {
struct Event {
  std::string name;
  json data;
};

/// Reads GET /v1/jobs/{id}/events to its end and splits it into events.
std::vector<Event> read_events(httplib::Client& c, long long id, std::string* content_type = nullptr) {
  std::string text;
  auto r = c.Get(("/v1/jobs/" + std::to_string(id) + "/events").c_str(), [&](const char* data, size_t n) {
    text.append(data, n);
    return true;
  });
  if (r && content_type) *content_type = r->get_header_value("Content-Type");
  std::vector<Event> events;
  std::size_t pos = 0;
  while (true) {
    const std::size_t end = text.find("\n\n", pos);
    if (end == std::string::npos) break;
    const std::string block = text.substr(pos, end - pos);
    pos = end + 2;
    Event e;
    std::istringstream lines(block);
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("event: ", 0) == 0) e.name = line.substr(7);
      if (line.rfind("data: ", 0) == 0) e.data = json::parse(line.substr(6));
    }
    if (!e.name.empty()) events.push_back(std::move(e));
  }
  return events;
}
}  // namespace

TEST(JobLifecycle, SubmitStreamsProgressThenServesTheResultAsJsonAndCsv) {
  TestServer server({}, 20);  // 31 steps of 20 ms: several progress records at 100 ms apart
  auto c = server.client();
  auto r = post_json(c, "/v1/jobs", short_case(3.0));
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 202) << r->body;
  const json job = json::parse(r->body);
  EXPECT_EQ(job["state"], "queued");
  EXPECT_EQ(r->get_header_value("Location"), "/v1/jobs/" + std::to_string(job["id"].get<long long>()));

  std::string type;
  const std::vector<Event> events = read_events(c, job["id"], &type);
  EXPECT_EQ(type, "text/event-stream");
  ASSERT_GE(events.size(), 3u);
  int progress_events = 0;
  double last_fraction = -1;
  for (std::size_t i = 0; i + 1 < events.size(); ++i) {
    ASSERT_EQ(events[i].name, "progress");
    const double f = events[i].data["progress"]["fraction"];
    EXPECT_GE(f, last_fraction);  // progress never goes back
    last_fraction = f;
    if (events[i].data["state"] == "running" && f > 0 && f < 1) ++progress_events;
  }
  EXPECT_GE(progress_events, 2);
  EXPECT_EQ(events.back().name, "state");
  EXPECT_EQ(events.back().data["state"], "succeeded");
  EXPECT_EQ(events.back().data["progress"]["fraction"], 1.0);

  auto res = c.Get(("/v1/jobs/" + std::to_string(job["id"].get<long long>()) + "/result").c_str());
  ASSERT_EQ(res->status, 200);
  EXPECT_EQ(res->get_header_value("Content-Type"), "application/json");
  const json result = json::parse(res->body);
  EXPECT_EQ(result["kind"], "response");
  EXPECT_EQ(result["history"]["tbar"].size(), 31u);
  EXPECT_EQ(result["case"]["timeline"]["tbar_end"], 3.0);

  auto csv = c.Get(("/v1/jobs/" + std::to_string(job["id"].get<long long>()) + "/result").c_str(),
                   {{"Accept", "text/csv"}});
  ASSERT_EQ(csv->status, 200);
  EXPECT_EQ(csv->get_header_value("Content-Type"), "text/csv");
  EXPECT_EQ(csv->body.substr(0, csv->body.find('\n')),
            "tbar,xi,alpha_deg,beta_deg,beta_cmd_deg,cl,cm,ch,sensor,power_coefficient");
  EXPECT_EQ(std::count(csv->body.begin(), csv->body.end(), '\n'), 32);  // header + 31 rows
}

TEST(JobLifecycle, CancelStopsARunningJobAndCancelsAQueuedOneAtOnce) {
  flutterlab::app::ServerOptions o;
  o.workers = 1;
  TestServer server(o, 50);  // 50 ms a step: a 20-tbar job takes 10 s
  auto c = server.client();
  const long long running = body_json(post_json(c, "/v1/jobs", short_case(20.0, 1.0)))["id"];
  const long long queued = body_json(post_json(c, "/v1/jobs", short_case(20.0, 2.0)))["id"];
  const json started =
      wait_for_job(c, running, [](const json& j) { return j["progress"]["fraction"] > 0.0; });
  ASSERT_EQ(started["state"], "running");

  auto q = c.Post(("/v1/jobs/" + std::to_string(queued) + "/cancel").c_str(), "{}", "application/json");
  ASSERT_EQ(q->status, 200) << q->body;
  EXPECT_EQ(json::parse(q->body)["state"], "canceled");

  const auto t0 = std::chrono::steady_clock::now();
  auto r = c.Post(("/v1/jobs/" + std::to_string(running) + "/cancel").c_str(), "{}", "application/json");
  ASSERT_EQ(r->status, 202) << r->body;
  EXPECT_TRUE(json::parse(r->body)["cancel_requested"].get<bool>());
  const json done = wait_for_job(c, running, is_terminal_state, 5.0);
  EXPECT_EQ(done["state"], "canceled");
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(2));  // not run to its end
  EXPECT_LT(done["progress"]["fraction"].get<double>(), 1.0);

  auto again = c.Post(("/v1/jobs/" + std::to_string(running) + "/cancel").c_str(), "{}", "application/json");
  EXPECT_EQ(again->status, 409);
  auto result = c.Get(("/v1/jobs/" + std::to_string(running) + "/result").c_str());
  EXPECT_EQ(result->status, 409);
  EXPECT_EQ(c.Post("/v1/jobs/999999/cancel", "{}", "application/json")->status, 404);
}

TEST(JobLifecycle, ResubmittingAComputedCaseReturnsTheStoredResultMarkedCached) {
  TestServer server({}, 1);
  auto c = server.client();
  const json first = body_json(post_json(c, "/v1/jobs", short_case(1.0, 1.5)));
  const json done = wait_for_job(c, first["id"], is_terminal_state);
  ASSERT_EQ(done["state"], "succeeded");
  EXPECT_FALSE(done["cached"].get<bool>());
  const int runs = server.runs();

  // The same case, written differently (key order, integer for a float, a default made explicit).
  json same = {{"timeline", {{"tbar_end", 1}}},
               {"initial", {{"alpha_deg", 1.5}}},
               {"flow", {{"mach", 0.3}, {"aero_model", "theodorsen"}, {"alpha_deg", 0}}},
               {"kind", "response"}};
  auto r = post_json(c, "/v1/jobs", same);
  ASSERT_EQ(r->status, 200) << r->body;
  const json cached = json::parse(r->body);
  EXPECT_NE(cached["id"], first["id"]);
  EXPECT_EQ(cached["state"], "succeeded");
  EXPECT_TRUE(cached["cached"].get<bool>());
  EXPECT_EQ(cached["input_hash"], first["input_hash"]);
  EXPECT_EQ(
      cached["result"]["history"]["alpha_deg"],
      json::parse(c.Get(("/v1/jobs/" + std::to_string(first["id"].get<long long>()) + "/result").c_str())
                      ->body)["history"]["alpha_deg"]);
  EXPECT_EQ(server.runs(), runs);  // computed once
  auto res = c.Get(("/v1/jobs/" + std::to_string(cached["id"].get<long long>()) + "/result").c_str());
  EXPECT_EQ(res->get_header_value("Flutterlab-Cached"), "true");

  // A different case is not a cache hit.
  auto other = post_json(c, "/v1/jobs", short_case(1.0, 1.6));
  EXPECT_EQ(other->status, 202);
}

TEST(JobLifecycle, IdempotencyKeyReturnsTheSameJobAndRefusesADifferentCase) {
  TestServer server({}, 1);
  auto c = server.client();
  const httplib::Headers key = {{"Idempotency-Key", "retry-7f3a"}};
  auto a = post_json(c, "/v1/jobs", short_case(1.0, 0.7), key);
  auto b = post_json(c, "/v1/jobs", short_case(1.0, 0.7), key);
  ASSERT_EQ(a->status, 202);
  ASSERT_EQ(b->status, 202);
  EXPECT_EQ(json::parse(a->body)["id"], json::parse(b->body)["id"]);
  EXPECT_EQ(b->get_header_value("Idempotent-Replayed"), "true");
  auto conflict = post_json(c, "/v1/jobs", short_case(1.0, 0.8), key);
  EXPECT_EQ(conflict->status, 409);
  EXPECT_EQ(json::parse(conflict->body)["field"], "Idempotency-Key");
  auto listed = body_json(c.Get("/v1/jobs"));
  EXPECT_EQ(listed["jobs"].size(), 1u);
}

TEST(JobLifecycle, ListingIsNewestFirstFiltersByStateAndPages) {
  TestServer server({}, 0);
  auto c = server.client();
  std::vector<long long> ids;
  for (int i = 0; i < 5; ++i)
    ids.push_back(body_json(post_json(c, "/v1/jobs", short_case(0.5, 1.0 + i)))["id"]);
  for (long long id : ids) wait_for_job(c, id, is_terminal_state);
  const json page1 = body_json(c.Get("/v1/jobs?limit=2&state=succeeded"));
  ASSERT_EQ(page1["jobs"].size(), 2u);
  EXPECT_EQ(page1["jobs"][0]["id"], ids[4]);
  EXPECT_EQ(page1["jobs"][1]["id"], ids[3]);
  ASSERT_TRUE(page1["next"].is_string());
  const json page2 = body_json(c.Get(page1["next"].get<std::string>().c_str()));
  EXPECT_EQ(page2["jobs"][0]["id"], ids[2]);
  const json page3 = body_json(c.Get(page2["next"].get<std::string>().c_str()));
  EXPECT_EQ(page3["jobs"].size(), 1u);
  EXPECT_TRUE(page3["next"].is_null());
  EXPECT_EQ(body_json(c.Get("/v1/jobs?state=queued"))["jobs"].size(), 0u);
  EXPECT_EQ(c.Get("/v1/jobs?state=done")->status, 400);
  EXPECT_EQ(c.Get("/v1/jobs?limit=0")->status, 400);
}

TEST(JobLifecycle, StoppingTheServerHandsARunningJobBackToTheQueue) {
  auto dir = flutterlab::testing::make_temp_dir("stop");
  flutterlab::app::ServerOptions o;
  o.data_dir = dir;
  long long id = 0;
  {
    TestServer server(o, 50);
    auto c = server.client();
    id = body_json(post_json(c, "/v1/jobs", short_case(20.0)))["id"];
    wait_for_job(c, id, [](const json& j) { return j["progress"]["fraction"] > 0.0; });
  }  // graceful stop mid-run
  {
    flutterlab::store::JobStore store(dir / "flutterlab.sqlite3");
    const auto j = store.find(id);
    ASSERT_TRUE(j);
    EXPECT_EQ(j->state, flutterlab::store::JobState::queued);
    EXPECT_EQ(j->attempts, 0);  // a graceful stop does not use up an attempt
  }
  {
    TestServer server(o, 0);
    auto c = server.client();
    EXPECT_EQ(wait_for_job(c, id, is_terminal_state)["state"], "succeeded");
  }
  std::filesystem::remove_all(dir);
}

TEST(JobLifecycle, ALabelIsStoredShownAndFiltersTheListButIsNotPartOfTheCase) {
  TestServer server;
  auto c = server.client();
  json labelled = short_case(0.5);
  labelled["label"] = "fig4 at 10 ft, try 3";
  const json a = body_json(post_json(c, "/v1/jobs", labelled));
  EXPECT_EQ(a["label"], "fig4 at 10 ft, try 3");
  const json b = body_json(post_json(c, "/v1/jobs", short_case(0.6)));
  EXPECT_TRUE(b["label"].is_null());
  const json only = body_json(c.Get("/v1/jobs?label=fig4%20at%2010%20ft%2C%20try%203"));
  ASSERT_EQ(only["jobs"].size(), 1u) << only.dump();
  EXPECT_EQ(only["jobs"][0]["id"], a["id"]);
  // The label does not change the case: the same case, unlabelled, has the same input hash.
  const json done = wait_for_job(c, a["id"], is_terminal_state);
  const auto again = post_json(c, "/v1/jobs", short_case(0.5));
  EXPECT_EQ(body_json(again)["input_hash"], done["input_hash"]);
  for (const json& bad : {json(""), json(7), json(std::string(201, 'x')), json("tab\there")}) {
    json doc = short_case(0.5);
    doc["label"] = bad;
    const auto r = post_json(c, "/v1/jobs", doc);
    EXPECT_EQ(r->status, 422) << bad;
    EXPECT_EQ(body_json(r)["field"], "label");
  }
}
