// numerics.threads (issue 16 item 4): a case run on the server's thread pool gives the same result
// document as the serial run, to the byte, and the thread count is not part of the cache key. The
// same for the independent runs spread over RunControl::tasks (the reduced-order identification),
// and for_tasks' contract.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "engine/core/parallel_tasks.hpp"
#include "engine/core/version.hpp"
#include "engine/runs/run_case.hpp"
#include "server/jobs/case_hash.hpp"
#include "server/json/case_json.hpp"
#include "server/json/json_text.hpp"
#include "server/json/result_json.hpp"
#include "server/parallel/row_thread_pool.hpp"

namespace srv = flutterlab::server;
using flutterlab::RunControl;
using flutterlab::simulation::Case;
using nlohmann::json;

namespace {

// The result document of `doc` run with numerics.threads = threads, on a pool of that many threads
// (splitting every loop, down to one node per chunk, each chunk on its own thread).
std::string result_text(json doc, int threads) {
  doc["overrides"]["numerics.threads"] = threads;
  const Case c = srv::case_from_json(doc);
  EXPECT_EQ(c.numerics.threads, threads);
  srv::RowThreadPool pool(threads, 1, false);
  RunControl control;
  control.parallel = &pool;
  return srv::to_json_text(srv::result_to_json(
      flutterlab::runs::run_case(flutterlab::simulation::ValidatedCase::validate(c), control), c));
}

// The result document of `doc` with its independent runs on a tasks pool of `threads` threads (each
// lane on its own thread), the grid loops serial.
std::string result_text_on_tasks(const json& doc, int threads) {
  const Case c = srv::case_from_json(doc);
  srv::RowThreadPool pool(threads, 1, false);
  RunControl control;
  control.tasks = &pool;
  return srv::to_json_text(srv::result_to_json(
      flutterlab::runs::run_case(flutterlab::simulation::ValidatedCase::validate(c), control), c));
}

// A full-Euler flutter search of the coarse 64A006 from Ubar 3 with trials of `tbar` (16 steps per tbar).
json coarse_flutter_search(double tbar) {
  return {{"preset", "open_loop_64a006"},
          {"overrides",
           {{"kind", "flutter"},
            {"flow.aero_model", "euler"},
            {"mesh.preset", "coarse"},
            {"speed.ubar", 3.0},
            {"timeline.tbar_end", tbar},
            {"numerics.steps_per_tbar", 16}}}};
}

}  // namespace

TEST(Threads, TheReducedOrderIdentificationGivesTheSameModelOnTwoAndFourTaskThreadsAsOnOne) {
  // Short pulse responses (8 chords): the runs, not the model's quality, are under test.
  const json doc = {
      {"preset", "open_loop_64a006"},
      {"overrides",
       {{"kind", "aero_rom"}, {"mesh.preset", "coarse"}, {"rom.chords", 8}, {"rom.inner_drop_orders", 2}}}};
  const std::string one = result_text_on_tasks(doc, 1);
  ASSERT_NE(one.find("rom_state_space"), std::string::npos);
  EXPECT_EQ(result_text_on_tasks(doc, 2), one);
  EXPECT_EQ(result_text_on_tasks(doc, 4), one);
}

TEST(Threads, AFullEulerFlutterSweepGivesTheSameResultDocumentWithItsPointsSideBySide) {
  const json doc = {{"preset", "open_loop_64a006"},
                    {"overrides",
                     {{"kind", "flutter_sweep"},
                      {"sweep.mach", {0.6, 0.7}},
                      {"flow.aero_model", "euler"},
                      {"mesh.preset", "coarse"},
                      {"timeline.tbar_end", 4},
                      {"numerics.steps_per_tbar", 16}}}};
  const std::string one = result_text_on_tasks(doc, 1);
  ASSERT_NE(one.find("\"flutter_sweep\""), std::string::npos);
  EXPECT_EQ(result_text_on_tasks(doc, 2), one);
}

// A full-Euler flutter search runs its trials in rounds of two, side by side on two task threads:
// the same trials and the same result document as one after another.
TEST(Threads, AFullEulerFlutterSearchGivesTheSameResultDocumentWithItsTrialsSideBySide) {
  const json doc = coarse_flutter_search(4.0);
  const std::string one = result_text_on_tasks(doc, 1);
  ASSERT_NE(one.find("\"trials\""), std::string::npos);
  ASSERT_NE(one.find("\"flutter_found\":true"), std::string::npos);
  EXPECT_EQ(result_text_on_tasks(doc, 2), one);
}

// The progress of a flutter search with its trials side by side only grows, names the trials and
// their speeds, and ends at 1.
TEST(Threads, AFlutterSearchWithItsTrialsSideBySideReportsGrowingProgress) {
  const json doc = coarse_flutter_search(2.0);
  const Case c = srv::case_from_json(doc);
  srv::RowThreadPool pool(2, 1, false);
  std::mutex m;
  std::vector<flutterlab::Progress> seen;
  RunControl control;
  control.tasks = &pool;
  control.on_progress = [&](const flutterlab::Progress& p) {
    const std::lock_guard<std::mutex> lock(m);
    seen.push_back(p);
  };
  flutterlab::runs::run_case(flutterlab::simulation::ValidatedCase::validate(c), control);
  ASSERT_FALSE(seen.empty());
  bool named = false;
  for (std::size_t i = 0; i < seen.size(); ++i) {
    if (i > 0) {
      EXPECT_GE(seen[i].fraction, seen[i - 1].fraction - 1e-12) << seen[i].stage;
    }
    named = named || seen[i].stage.find(" of at most 12 (Ubar ") != std::string::npos;
  }
  EXPECT_TRUE(named);
  EXPECT_EQ(seen.back().fraction, 1.0);
}

TEST(Threads, AFullEulerSuppressionMapGivesTheSameResultDocumentWithItsRunsSideBySide) {
  // Three runs: the first alone (it solves the shared steady start), then two side by side.
  const json doc = {{"preset", "fig4"},
                    {"overrides",
                     {{"kind", "suppression_map"},
                      {"map.aero_model", "euler"},
                      {"mesh.preset", "coarse"},
                      {"map.beta_max_deg", {1.0, 2.0, 3.0}},
                      {"map.sample_period_tau", {1.2566370614359172}},
                      {"map.seeds", 1},
                      {"timeline.tbar_end", 16}}}};
  const std::string one = result_text_on_tasks(doc, 1);
  ASSERT_NE(one.find("suppression_map"), std::string::npos);
  EXPECT_EQ(result_text_on_tasks(doc, 2), one);
}

TEST(Threads, ForTasksRunsEveryTaskOnceLaneZeroInTheCallerAndRethrowsTheFirstFailure) {
  srv::RowThreadPool pool(3, 1, false);
  constexpr int n = 40;
  std::vector<std::atomic<int>> runs(n);
  std::vector<int> lane_of(n, -1);
  std::atomic<bool> lane0_elsewhere{false};
  const std::thread::id caller = std::this_thread::get_id();
  auto task = [&](int i, int lane) {
    runs[static_cast<std::size_t>(i)].fetch_add(1);
    lane_of[static_cast<std::size_t>(i)] = lane;
    if (lane == 0 && std::this_thread::get_id() != caller) lane0_elsewhere = true;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
    if (i == 31 || i == 17) throw std::runtime_error("task " + std::to_string(i));
  };
  try {
    flutterlab::for_tasks(&pool, n, 8, task);
    ADD_FAILURE() << "the failures were not rethrown";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "task 17");  // the lowest-numbered failure, after every task ran
  }
  int lanes_seen = 0;
  for (int lane = 0; lane < 3; ++lane) lanes_seen += std::count(lane_of.begin(), lane_of.end(), lane) > 0;
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(runs[static_cast<std::size_t>(i)].load(), 1) << "task " << i;
    EXPECT_GE(lane_of[static_cast<std::size_t>(i)], 0);
    EXPECT_LT(lane_of[static_cast<std::size_t>(i)], 3) << "at most the pool's threads";
  }
  EXPECT_GE(lanes_seen, 2) << "the tasks were spread";
  EXPECT_FALSE(lane0_elsewhere) << "lane 0 runs in the caller";
  // A cap of one lane, or no pool: in order, in the caller.
  std::vector<int> order;
  flutterlab::for_tasks(&pool, 5, 1, [&](int i, int lane) {
    EXPECT_EQ(lane, 0);
    EXPECT_EQ(std::this_thread::get_id(), caller);
    order.push_back(i);
  });
  flutterlab::for_tasks(nullptr, 3, 8, [&](int i, int) { order.push_back(i); });
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3, 4, 0, 1, 2}));
  EXPECT_EQ(srv::tasks_for_run(0, 1, 2), 2);  // automatic: the cores one worker leaves the run
  EXPECT_EQ(srv::tasks_for_run(0, 2, 2), 1);
  EXPECT_EQ(srv::tasks_for_run(1, 1, 8), 1);  // one thread asked
  EXPECT_EQ(srv::tasks_for_run(6, 1, 4), 4);  // never more than the cores
}

TEST(Threads, ASteadyEulerCaseGivesTheSameResultDocumentOnTwoThreadsAsOnOne) {
  const json doc = {{"preset", "naca0012_m080_a125"},
                    {"overrides", {{"mesh.preset", "coarse"}, {"numerics.max_iterations", 60}}}};
  const std::string one = result_text(doc, 1);
  EXPECT_EQ(result_text(doc, 2), one);
  EXPECT_EQ(result_text(doc, 3), one);
  EXPECT_EQ(json::parse(one)["case"]["numerics"]["threads"], 0);  // the result does not depend on it
}

TEST(Threads, ADualTimeForcedMotionGivesTheSameResultDocumentOnTwoThreadsAsOnOne) {
  const json doc = {{"preset", "agard_ct5"},
                    {"overrides",
                     {{"mesh.preset", "coarse"},
                      {"motion.cycles", 0.25},
                      {"numerics.steps_per_tbar", 16},
                      {"numerics.subiterations", 8}}}};
  const std::string one = result_text(doc, 1);
  ASSERT_NE(one.find("\"history\""), std::string::npos);
  EXPECT_EQ(result_text(doc, 2), one);
}

TEST(Threads, TheCacheKeyIgnoresTheThreadCount) {
  Case serial, two = serial, automatic = serial;
  serial.numerics.threads = 1;
  two.numerics.threads = 2;
  automatic.numerics.threads = 0;
  // The job keeps what was asked (it runs with it) ...
  EXPECT_NE(srv::canonical_case_text(serial), srv::canonical_case_text(two));
  // ... but the key is the same, and leaves the field out.
  EXPECT_EQ(srv::cache_key_case_text(serial), srv::cache_key_case_text(two));
  EXPECT_EQ(srv::cache_key_case_text(serial), srv::cache_key_case_text(automatic));
  EXPECT_FALSE(json::parse(srv::cache_key_case_text(two))["numerics"].contains("threads"));
  using flutterlab::jobs::case_input_hash;
  EXPECT_EQ(case_input_hash(srv::cache_key_case_text(two), flutterlab::engine_version),
            case_input_hash(srv::cache_key_case_text(serial), flutterlab::engine_version));
  // Any other field still changes it.
  Case other = two;
  other.numerics.multigrid_levels = 3;
  EXPECT_NE(srv::cache_key_case_text(other), srv::cache_key_case_text(two));
}

TEST(Threads, TheFieldIsDocumentedWithItsDefaultUnitAndRange) {
  const json fields = srv::case_fields_json();
  bool found = false;
  for (const json& f : fields)
    if (f.value("path", "") == "numerics.threads") {
      found = true;
      EXPECT_EQ(f["default"], 0);
      EXPECT_EQ(f["unit"], "threads");
      EXPECT_EQ(f["minimum"], 0);
      EXPECT_EQ(f["maximum"], 32);
    }
  EXPECT_TRUE(found);
  EXPECT_THROW(srv::case_from_json(json{{"numerics", {{"threads", 33}}}}), flutterlab::InvalidInput);
  EXPECT_THROW(srv::case_from_json(json{{"numerics", {{"threads", -1}}}}), flutterlab::InvalidInput);
}
