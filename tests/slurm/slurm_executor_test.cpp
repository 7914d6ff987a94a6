// The Slurm executor against a real Slurm on this machine (tests/slurm/with-local-slurm.sh starts
// munged, slurmctld and slurmd and stops them by PID): a Theodorsen flutter sweep submitted through
// the REST API runs as a job array, equals the same sweep run in-process, a cancel cancels the array,
// a restarted server finds its array again, and points already computed are not submitted again.
#include <gtest/gtest.h>
#include <httplib.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <regex>
#include <thread>

#include "engine/runs/run_case.hpp"
#include "server/json/case_json.hpp"
#include "server/json/result_json.hpp"
#include "server/slurm/process.hpp"
#include "tests/server/server_fixture.hpp"

using nlohmann::json;
using namespace flutterlab;
using flutterlab::testing::body_json;
using flutterlab::testing::is_terminal_state;
using flutterlab::testing::make_temp_dir;
using flutterlab::testing::post_json;
using flutterlab::testing::TestServer;
using flutterlab::testing::wait_for_job;

namespace {

json sweep_case(std::vector<double> machs) {
  return {{"kind", "flutter_sweep"},
          {"flow", {{"aero_model", "theodorsen"}}},
          {"structure", {{"mu", 60.0}}},
          {"sweep", {{"mach", machs}}}};
}

/// A flutterlab that waits before it runs: slow points, so a test can act while the array runs.
std::filesystem::path slow_flutterlab(const std::filesystem::path& dir, double seconds) {
  const auto path = dir / "slow-flutterlab.sh";
  std::ofstream(path) << "#!/bin/sh\nsleep " << seconds << "\nexec '" << FLUTTERLAB_EXECUTABLE
                      << "' \"$@\"\n";
  std::filesystem::permissions(path, std::filesystem::perms::owner_all, std::filesystem::perm_options::add);
  return path;
}

app::ServerOptions slurm_options(const std::filesystem::path& data, const std::filesystem::path& shared,
                                 const std::filesystem::path& binary, int parallel = 0) {
  app::ServerOptions o;
  o.data_dir = data;
  o.executor = "slurm";
  o.slurm.shared_dir = shared;
  o.slurm.flutterlab_binary = binary;
  o.slurm.max_parallel = parallel;
  o.slurm.partition = "debug";
  return o;
}

long long submit(httplib::Client& c, const json& doc) {
  const auto r = post_json(c, "/v1/jobs", doc);
  EXPECT_TRUE(r && r->status == 202) << (r ? r->body : "no answer");
  return body_json(r).at("id").get<long long>();
}

/// The array job id in the job's stage text ("slurm array N: ...").
long array_id_of(const json& job) {
  std::smatch m;
  const std::string stage =
      job.contains("progress") && job["progress"].is_object() ? job["progress"].value("stage", "") : "";
  static const std::regex re(R"(slurm array (\d+))");
  return std::regex_search(stage, m, re) ? std::stol(m[1].str()) : 0;
}

std::string scontrol_state(long array, int task) {
  const auto r =
      server::run_process({"scontrol", "show", "job", std::to_string(array) + "_" + std::to_string(task)});
  std::smatch m;
  static const std::regex re(R"(JobState=(\S+))");
  return std::regex_search(r.out, m, re) ? m[1].str() : "";
}

}  // namespace

TEST(SlurmExecutor, SweepRunsAsAnArrayAndEqualsTheLocalRun) {
  ASSERT_NE(std::getenv("SLURM_CONF"), nullptr) << "run under tests/slurm/with-local-slurm.sh";
  const auto shared = make_temp_dir("slurm-shared");
  const auto data = make_temp_dir("slurm-data");
  const json doc = sweep_case({0.3, 0.5, 0.7});
  json slurm_result;
  long array = 0;
  {
    TestServer server(slurm_options(data, shared, slow_flutterlab(shared, 2.0)));
    auto c = server.client();
    const long long id = submit(c, doc);
    // While it runs, the job names its array and Slurm lists its tasks.
    const json running = wait_for_job(
        c, id, [](const json& j) { return array_id_of(j) != 0 || is_terminal_state(j); }, 60);
    array = array_id_of(running);
    ASSERT_NE(array, 0) << running.dump();
    const auto q = server::run_process({"squeue", "--json", "--jobs=" + std::to_string(array)});
    EXPECT_EQ(q.exit_code, 0) << q.err;
    EXPECT_NE(q.out.find("\"array_job_id\": " + std::to_string(array)), std::string::npos)
        << q.out.substr(0, 400);
    const json done = wait_for_job(c, id, is_terminal_state, 120);
    ASSERT_EQ(done.value("state", ""), "succeeded") << done.dump();
    EXPECT_DOUBLE_EQ(done.at("progress").value("fraction", 0.0), 1.0);
    slurm_result = body_json(c.Get(("/v1/jobs/" + std::to_string(id) + "/result").c_str()));
  }
  for (int task = 0; task < 3; ++task) EXPECT_EQ(scontrol_state(array, task), "COMPLETED") << task;

  // The same sweep in-process (the local executor's computation).
  const simulation::Case c = server::case_from_json(doc);
  const json local = server::result_to_json(runs::run_case(simulation::ValidatedCase::validate(c)), c);
  ASSERT_TRUE(slurm_result.contains("tables")) << slurm_result.dump().substr(0, 400);
  EXPECT_EQ(slurm_result.at("tables"), local.at("tables"));
  EXPECT_EQ(slurm_result.at("summary"), local.at("summary"));
  std::filesystem::remove_all(shared);
  std::filesystem::remove_all(data);
}

TEST(SlurmExecutor, SuppressionMapRunsOneTaskPerRunAndEqualsTheLocalMap) {
  const auto shared = make_temp_dir("slurm-shared");
  const auto data = make_temp_dir("slurm-data");
  const json doc = {{"preset", "fig4"},
                    {"overrides",
                     {{"kind", "suppression_map"},
                      {"map.beta_max_deg", {2.0, 4.0}},
                      {"map.sample_period_tau", {1.2566370614359172}}}}};
  json slurm_result;
  {
    TestServer server(slurm_options(data, shared, FLUTTERLAB_EXECUTABLE));
    auto c = server.client();
    const long long id = submit(c, doc);
    const json done = wait_for_job(c, id, is_terminal_state, 120);
    ASSERT_EQ(done.value("state", ""), "succeeded") << done.dump();
    slurm_result = body_json(c.Get(("/v1/jobs/" + std::to_string(id) + "/result").c_str()));
    int tasks = 0;
    for (const auto& e : std::filesystem::directory_iterator(shared))
      if (e.is_directory())
        for (const auto& p : std::filesystem::directory_iterator(e.path() / "points"))
          tasks += p.is_regular_file();
    EXPECT_EQ(tasks, 2);  // one Slurm task per grid point (map.seeds = 1)
  }
  const simulation::Case c = server::case_from_json(doc);
  const json local = server::result_to_json(runs::run_case(simulation::ValidatedCase::validate(c)), c);
  EXPECT_EQ(slurm_result.at("tables"), local.at("tables"));
  EXPECT_EQ(slurm_result.at("summary"), local.at("summary"));
  std::filesystem::remove_all(shared);
  std::filesystem::remove_all(data);
}

TEST(SlurmExecutor, CancelCancelsTheArray) {
  const auto shared = make_temp_dir("slurm-shared");
  const auto data = make_temp_dir("slurm-data");
  TestServer server(slurm_options(data, shared, slow_flutterlab(shared, 30.0), /*parallel=*/1));
  auto c = server.client();
  const long long id = submit(c, sweep_case({0.31, 0.41, 0.51, 0.61}));
  const json running = wait_for_job(
      c, id, [](const json& j) { return array_id_of(j) != 0 || is_terminal_state(j); }, 60);
  const long array = array_id_of(running);
  ASSERT_NE(array, 0) << running.dump();
  const auto r = c.Post(("/v1/jobs/" + std::to_string(id) + "/cancel").c_str(), "", "application/json");
  ASSERT_TRUE(r);
  const json done = wait_for_job(c, id, is_terminal_state, 60);
  EXPECT_EQ(done.value("state", ""), "canceled") << done.dump();
  // Slurm has no task of the array left running or pending.
  for (int i = 0; i < 50; ++i) {
    const auto q =
        server::run_process({"squeue", "-h", "-j", std::to_string(array), "-t", "PENDING,RUNNING"});
    if (q.out.empty()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  const auto q = server::run_process({"squeue", "-h", "-j", std::to_string(array), "-t", "PENDING,RUNNING"});
  EXPECT_EQ(q.out, "") << "tasks still alive after cancel";
  EXPECT_EQ(scontrol_state(array, 0), "CANCELLED");
  std::filesystem::remove_all(shared);
  std::filesystem::remove_all(data);
}

TEST(SlurmExecutor, RestartedServerFollowsItsArrayAndCachedPointsAreNotResubmitted) {
  const auto shared = make_temp_dir("slurm-shared");
  const auto data = make_temp_dir("slurm-data");
  const auto binary = slow_flutterlab(shared, 3.0);
  long long id = 0;
  {
    TestServer server(slurm_options(data, shared, binary));
    auto c = server.client();
    id = submit(c, sweep_case({0.32, 0.52}));
    const json running = wait_for_job(
        c, id, [](const json& j) { return array_id_of(j) != 0; }, 60);
    ASSERT_NE(array_id_of(running), 0);
  }  // the server stops while the array runs
  {
    TestServer server(slurm_options(data, shared, binary));
    auto c = server.client();
    const json done = wait_for_job(c, id, is_terminal_state, 120);
    EXPECT_EQ(done.value("state", ""), "succeeded") << done.dump();
    // One array, not two: the job ran once.
    EXPECT_EQ(
        std::distance(std::filesystem::directory_iterator(shared), std::filesystem::directory_iterator{}), 2)
        << "expected the one array folder and the wrapper script";
    // A sweep sharing one Mach with the first: only the new point goes to Slurm.
    const long long id2 = submit(c, sweep_case({0.52, 0.62}));
    const json done2 = wait_for_job(c, id2, is_terminal_state, 120);
    ASSERT_EQ(done2.value("state", ""), "succeeded") << done2.dump();
    int points_submitted = 0;
    for (const auto& e : std::filesystem::directory_iterator(shared))
      if (e.is_directory() && e.path().filename().string().rfind("job-" + std::to_string(id2) + "-", 0) == 0)
        for (const auto& p : std::filesystem::directory_iterator(e.path() / "points"))
          points_submitted += p.is_regular_file();
    EXPECT_EQ(points_submitted, 1);
  }
  std::filesystem::remove_all(shared);
  std::filesystem::remove_all(data);
}

// A disk that refuses the gathered result at first: the job stays followed, says why it waits, and
// is stored at a later poll (the tasks' results wait on the shared disk), not failed.
TEST(SlurmExecutor, AResultTheDiskRefusesAtFirstIsStoredAtALaterPoll) {
  ASSERT_NE(std::getenv("SLURM_CONF"), nullptr) << "run under tests/slurm/with-local-slurm.sh";
  const auto shared = make_temp_dir("slurm-shared");
  const auto data = make_temp_dir("slurm-data");
  auto calls = std::make_shared<std::atomic<int>>(0);
  app::ServerOptions o = slurm_options(data, shared, FLUTTERLAB_EXECUTABLE);
  o.write_result = [calls](const std::filesystem::path& d, const std::string& h, const std::string& t) {
    if (++*calls <= 2) throw std::runtime_error("No space left on device");
    return jobs::write_result(d, h, t);
  };
  {
    TestServer server(o);
    auto c = server.client();
    const long long id = submit(c, sweep_case({0.4}));
    const json waiting = wait_for_job(
        c, id,
        [](const json& j) {
          return is_terminal_state(j) ||
                 j.at("progress").value("stage", "").find("could not be stored") != std::string::npos;
        },
        120);
    EXPECT_EQ(waiting.value("state", ""), "running") << waiting.dump();
    EXPECT_NE(waiting.at("progress").value("stage", "").find("No space left on device"), std::string::npos)
        << waiting.dump();
    const json done = wait_for_job(c, id, is_terminal_state, 120);
    EXPECT_EQ(done.value("state", ""), "succeeded") << done.dump();
    EXPECT_GE(calls->load(), 3);
    EXPECT_EQ(c.Get(("/v1/jobs/" + std::to_string(id) + "/result").c_str())->status, 200);
  }
  std::filesystem::remove_all(shared);
  std::filesystem::remove_all(data);
}

namespace {
/// Holds the write lock of the SQLite store at `db` for `seconds` from another process (Python's
/// sqlite3, BEGIN IMMEDIATE), as a second writer or a stalled disk would; returns once it is held.
void hold_write_lock(const std::filesystem::path& db, double seconds) {
  const auto marker = db.parent_path() / "lock-held";
  const std::string script =
      "import sqlite3, sys, time, pathlib\n"
      "c = sqlite3.connect(sys.argv[1], timeout=30, isolation_level=None)\n"
      "c.execute('BEGIN IMMEDIATE')\n"
      "pathlib.Path(sys.argv[2]).touch()\n"
      "time.sleep(float(sys.argv[3]))\n"
      "c.execute('ROLLBACK')\n";
  const auto script_path = db.parent_path() / "hold_lock.py";
  std::ofstream(script_path) << script;
  const std::string command = "python3 '" + script_path.string() + "' '" + db.string() + "' '" +
                              marker.string() + "' " + std::to_string(seconds) + " &";
  ASSERT_EQ(std::system(command.c_str()), 0);
  for (int k = 0; k < 500 && !std::filesystem::exists(marker); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(std::filesystem::exists(marker)) << "the lock was not taken";
}
}  // namespace

// The store refuses a row while the executor gathers (its database locked past the 5-s busy
// timeout, as by a stalled disk): the gather is tried again at a later poll and the job succeeds,
// where before it failed with kind internal.
TEST(SlurmExecutor, ARowTheStoreRefusesWhileItGathersIsStoredAtALaterPoll) {
  ASSERT_NE(std::getenv("SLURM_CONF"), nullptr) << "run under tests/slurm/with-local-slurm.sh";
  const auto shared = make_temp_dir("slurm-shared");
  const auto data = make_temp_dir("slurm-data");
  auto calls = std::make_shared<std::atomic<int>>(0);
  app::ServerOptions o = slurm_options(data, shared, FLUTTERLAB_EXECUTABLE);
  o.write_result = [calls, db = data / "flutterlab.sqlite3"](const std::filesystem::path& d,
                                                             const std::string& h, const std::string& t) {
    const jobs::StoredFile f = jobs::write_result(d, h, t);
    if (++*calls == 1) hold_write_lock(db, 7.0);  // the row of this file waits past the busy timeout
    return f;
  };
  {
    TestServer server(o);
    auto c = server.client();
    const long long id = submit(c, sweep_case({0.45}));
    const json done = wait_for_job(c, id, is_terminal_state, 180);
    EXPECT_EQ(done.value("state", ""), "succeeded") << done.dump();
    EXPECT_GE(calls->load(), 3);  // the point's file again at the later poll, then the job's
    EXPECT_EQ(c.Get(("/v1/jobs/" + std::to_string(id) + "/result").c_str())->status, 200);
  }
  std::filesystem::remove_all(shared);
  std::filesystem::remove_all(data);
}
