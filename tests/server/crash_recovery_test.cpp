// The server as a separate process, killed with SIGKILL while jobs are queued and running, then
// restarted on the same data folder: every job finishes, and finishes once. Also: the real
// `flutterlab serve` binary starts, answers and stops cleanly on SIGTERM.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>

#include "server/jobs/result_files.hpp"
#include "server/store/job_store.hpp"
#include "tests/server/server_fixture.hpp"
#include "tests/server/server_process.hpp"

extern char** environ;

using flutterlab::testing::body_json;
using flutterlab::testing::is_terminal_state;
using flutterlab::testing::post_json;
using flutterlab::testing::short_case;
using flutterlab::testing::wait_for_job;
using nlohmann::json;

using flutterlab::testing::ServerProcess;

// With either executor: the worker threads of the server (local), or its worker processes (the
// default), which the server's death reaches as a stop.
class CrashRecovery : public ::testing::TestWithParam<std::string> {};

TEST_P(CrashRecovery, AfterKillNineEveryQueuedAndRunningJobFinishesExactlyOnce) {
  const auto dir = flutterlab::testing::make_temp_dir("crash");
  const std::vector<std::string> args = {"--port", "0",        "--data",     dir.string(), "--workers",
                                         "1",      "--no-web", "--executor", GetParam()};
  std::vector<long long> ids;
  // 1. Six jobs of 31 steps x 20 ms on one worker; kill -9 while the first runs, the rest queued.
  {
    ServerProcess a(FLUTTERLAB_TEST_SERVER, args);
    auto c = a.client();
    for (int i = 0; i < 6; ++i)
      ids.push_back(body_json(post_json(c, "/v1/jobs", short_case(3.0, 1.0 + 0.1 * i)))["id"]);
    const json running =
        wait_for_job(c, ids[0], [](const json& j) { return j["progress"]["fraction"] > 0.2; });
    ASSERT_EQ(running["state"], "running");
    a.kill_hard();
  }
  // 2. Restart, let it get into the third job, kill -9 again.
  {
    ServerProcess b(FLUTTERLAB_TEST_SERVER, args);
    auto c = b.client();
    const json j0 = body_json(c.Get(("/v1/jobs/" + std::to_string(ids[0])).c_str()));
    EXPECT_TRUE(j0["state"] == "queued" || j0["state"] == "running") << j0["state"];  // requeued, not lost
    const json third = wait_for_job(c, ids[2], [](const json& j) { return j["progress"]["fraction"] > 0.2; });
    ASSERT_EQ(third["state"], "running");
    b.kill_hard();
  }
  // 3. Restart and let everything finish; then stop gracefully.
  {
    ServerProcess c3(FLUTTERLAB_TEST_SERVER, args);
    auto c = c3.client();
    for (long long id : ids)
      EXPECT_EQ(wait_for_job(c, id, is_terminal_state, 30.0)["state"], "succeeded") << id;
    EXPECT_EQ(c3.terminate(), 0);
  }
  // 4. The record: one success per job, the interrupted ones ran again, one result each.
  flutterlab::store::JobStore store(dir / "flutterlab.sqlite3");
  using flutterlab::store::JobState;
  for (long long id : ids) {
    SCOPED_TRACE(id);
    const auto j = store.find(id);
    ASSERT_TRUE(j);
    EXPECT_EQ(j->state, JobState::succeeded);
    EXPECT_EQ(store.transitions_into(id, JobState::succeeded), 1);
    ASSERT_TRUE(j->result_path);
    const json result = json::parse(flutterlab::jobs::read_file(dir / *j->result_path));
    EXPECT_EQ(result["history"]["tbar"].size(), 31u);
  }
  // Killed once while running: a worker thread dies with the server, its attempt used up; a worker
  // process is stopped by the server's death and hands the job back without using one.
  const int interrupted = GetParam() == "local" ? 2 : 1;
  EXPECT_EQ(store.find(ids[0])->attempts, interrupted);
  EXPECT_EQ(store.find(ids[2])->attempts, interrupted);
  EXPECT_EQ(store.find(ids[5])->attempts, 1);
  EXPECT_GE(store.transitions_into(ids[0], JobState::queued), 2);  // submitted, then requeued
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
}

INSTANTIATE_TEST_SUITE_P(Executors, CrashRecovery, ::testing::Values("local", "processes"));

TEST(CrashRecoveryBinary, TheRealBinaryServesAndStopsCleanlyOnSigterm) {
  const auto dir = flutterlab::testing::make_temp_dir("binary");
  ServerProcess p(FLUTTERLAB_EXECUTABLE, {"serve", "--port", "0", "--data", dir.string(), "--no-web"});
  auto c = p.client();
  auto health = c.Get("/v1/health");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  EXPECT_EQ(body_json(health)["status"], "ok");
  EXPECT_EQ(body_json(health)["executor"]["name"], "processes");  // the default
  // A job runs in a worker process of the real binary (`flutterlab serve --worker-process ...`).
  const long long id = body_json(post_json(c, "/v1/jobs", short_case(2.0, 1.5)))["id"];
  EXPECT_EQ(wait_for_job(c, id, is_terminal_state, 30.0)["state"], "succeeded");
  EXPECT_EQ(p.terminate(), 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "flutterlab.sqlite3"));
  std::filesystem::remove_all(dir);
}
