// numerics.threads (issue 16 item 4): a case run on the server's thread pool gives the same result
// document as the serial run, to the byte, and the thread count is not part of the cache key.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "engine/analysis/run_case.hpp"
#include "engine/core/version.hpp"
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
  return srv::to_json_text(srv::result_to_json(flutterlab::analysis::run_case(c, control), c));
}

}  // namespace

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
                     {{"mesh.preset", "coarse"}, {"motion.cycles", 0.25}, {"numerics.steps_per_tbar", 16},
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
