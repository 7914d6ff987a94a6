// `serve --executor processes`: jobs run in worker processes of the server's own, so a fault that
// ends a process (a crash, an abort, SIGKILL as from the out-of-memory killer, an exit) ends only
// that worker. Every class of fault, carried out by the fake engine (FLUTTERLAB_FAKE_FAULTS): the
// job goes back to the queue, fails with kind system naming the fault once its attempts are used
// up, and the other jobs and the server go on, with a new worker in place of the lost one. A worker
// killed under a job hands it to another, which finishes it; cancel reaches a worker process; a
// stopped or killed server leaves no worker behind.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "server/store/job_store.hpp"
#include "tests/server/server_fixture.hpp"
#include "tests/server/server_process.hpp"

using flutterlab::testing::body_json;
using flutterlab::testing::children_of;
using flutterlab::testing::is_terminal_state;
using flutterlab::testing::post_json;
using flutterlab::testing::ServerProcess;
using flutterlab::testing::short_case;
using flutterlab::testing::wait_for_job;
using nlohmann::json;

namespace {

/// Waits up to `seconds` for `done()`.
template <class Pred>
bool eventually(Pred done, double seconds = 10.0) {
  const auto end =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(seconds * 1000));
  while (std::chrono::steady_clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return done();
}

/// A test server with two worker processes on a fresh data folder; `faults` as FLUTTERLAB_FAKE_FAULTS.
struct ProcessServer {
  explicit ProcessServer(const std::string& faults = "", const std::string& binary = FLUTTERLAB_TEST_SERVER,
                         const std::vector<std::string>& more = {})
      : dir(flutterlab::testing::make_temp_dir("processes")) {
    ::setenv("FLUTTERLAB_FAKE_FAULTS", faults.c_str(), 1);
    std::vector<std::string> args{"--port", "0",        "--data",     dir.string(), "--workers",
                                  "2",      "--no-web", "--executor", "processes"};
    args.insert(args.end(), more.begin(), more.end());
    server = std::make_unique<ServerProcess>(binary, args);
    ::unsetenv("FLUTTERLAB_FAKE_FAULTS");
  }
  ~ProcessServer() {
    server.reset();  // kill_hard: the server, then until its workers have exited
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  long long submit(double alpha_deg, double tbar_end = 1.0) {
    auto c = server->client();
    return body_json(post_json(c, "/v1/jobs", short_case(tbar_end, alpha_deg)))["id"];
  }
  json job(long long id) {
    auto c = server->client();
    return body_json(c.Get(("/v1/jobs/" + std::to_string(id)).c_str()));
  }
  /// Job `id` once it has run past `fraction` of its steps (or its last state after 20 s).
  json once_past(long long id, double fraction) {
    auto c = server->client();
    return wait_for_job(c, id, [&](const json& j) { return j["progress"]["fraction"] > fraction; });
  }
  /// POST /v1/jobs/{id}/cancel: the status.
  int cancel(long long id) {
    auto c = server->client();
    const auto r = c.Post(("/v1/jobs/" + std::to_string(id) + "/cancel").c_str(), "", "application/json");
    return r ? r->status : -1;
  }
  /// The pid of the worker process that holds job `id` (its lease owner "host:pid:nonce"), or 0.
  pid_t worker_of(long long id) {
    flutterlab::store::JobStore store(dir / "flutterlab.sqlite3");
    const auto j = store.find(id);
    if (!j || !j->lease_owner) return 0;
    const std::string& o = *j->lease_owner;
    const auto a = o.find(':'), b = o.find(':', a + 1);
    return static_cast<pid_t>(std::stol(o.substr(a + 1, b - a - 1)));
  }
  std::filesystem::path dir;
  std::unique_ptr<ServerProcess> server;
};

}  // namespace

TEST(ProcessPool, AJobWhoseFaultEndsItsWorkerFailsNamingItAndTheRestGoOn) {
  const std::vector<std::pair<std::string, std::string>> faults = {
      {"segv", "signal 11 (Segmentation fault)"},
      {"abort", "signal 6 (Aborted)"},
      {"kill", "signal 9 (Killed)"},
      {"exit", "exited with status 3"},
  };
  ProcessServer s("13:segv,14:abort,15:kill,16:exit");
  ASSERT_EQ(children_of(s.server->pid()).size(), 2u);
  std::vector<long long> poisoned, healthy;
  for (int k = 0; k < 4; ++k) {
    poisoned.push_back(s.submit(13.0 + k));
    healthy.push_back(s.submit(1.0 + 0.1 * k));
  }
  for (int k = 0; k < 4; ++k) {
    SCOPED_TRACE(faults[k].first);
    auto c = s.server->client();
    const json j = wait_for_job(c, poisoned[k], is_terminal_state, 60.0);
    ASSERT_EQ(j["state"], "failed") << j.dump();
    EXPECT_EQ(j["error"]["kind"], "system");
    const std::string message = j["error"]["message"];
    EXPECT_NE(message.find(faults[k].second), std::string::npos) << message;
    EXPECT_NE(message.find("attempt 3 of 3"), std::string::npos) << message;
    EXPECT_EQ(j["attempts"], 3);
  }
  for (long long id : healthy) {
    auto c = s.server->client();
    EXPECT_EQ(wait_for_job(c, id, is_terminal_state, 30.0)["state"], "succeeded") << id;
  }
  // The server answers, and two workers run again in place of the twelve that were lost.
  auto c = s.server->client();
  const json health = body_json(c.Get("/v1/health"));
  EXPECT_EQ(health["status"], "ok");
  EXPECT_EQ(health["executor"]["name"], "processes");
  EXPECT_TRUE(eventually([&] { return children_of(s.server->pid()).size() == 2; }));
  EXPECT_TRUE(eventually([&] { return body_json(c.Get("/v1/health"))["executor"]["alive"] == 2; }));
  EXPECT_EQ(body_json(c.Get("/v1/health"))["executor"]["busy"], 0);
  EXPECT_TRUE(s.server->alive());
}

// Out of memory, the kernel ends the process with the highest score: a worker, not the server.
TEST(ProcessPool, WorkersAreTheKernelsFirstChoiceOutOfMemory) {
  ProcessServer s;
  const auto score = [](pid_t pid) {
    std::ifstream f("/proc/" + std::to_string(pid) + "/oom_score_adj");
    int v = -1000;
    f >> v;
    return v;
  };
  const std::set<pid_t> workers = children_of(s.server->pid());
  ASSERT_EQ(workers.size(), 2u);
  for (pid_t w : workers)  // set between fork and exec: wait for the child to get there
    EXPECT_TRUE(eventually([&] { return score(w) >= score(s.server->pid()) + 500; }))
        << w << ": " << score(w);
}

// A Ctrl-C at the terminal goes to the foreground process group: the server's alone, so that it
// stops its workers in order (their jobs handed back) instead of racing them.
TEST(ProcessPool, WorkersAreOutsideTheServersProcessGroup) {
  ProcessServer s;
  const std::set<pid_t> workers = children_of(s.server->pid());
  ASSERT_EQ(workers.size(), 2u);
  for (pid_t w : workers)  // set between fork and exec
    EXPECT_TRUE(eventually([&] { return ::getpgid(w) == w; })) << w;
  EXPECT_NE(::getpgid(*workers.begin()), ::getpgid(s.server->pid()));
}

TEST(ProcessPool, AWorkerKilledUnderAJobHandsItToAnotherThatFinishesIt) {
  ProcessServer s;
  const long long id = s.submit(1.0, 4.0);  // 40 steps of 20 ms
  auto c = s.server->client();
  ASSERT_EQ(s.once_past(id, 0.1)["state"], "running");
  const pid_t first = s.worker_of(id);
  ASSERT_GT(first, 0);
  ASSERT_EQ(::kill(first, SIGKILL), 0);
  const json done = wait_for_job(c, id, is_terminal_state, 30.0);
  EXPECT_EQ(done["state"], "succeeded") << done.dump();
  EXPECT_EQ(done["attempts"], 2);
  flutterlab::store::JobStore store(s.dir / "flutterlab.sqlite3");
  EXPECT_EQ(store.transitions_into(id, flutterlab::store::JobState::succeeded), 1);
  EXPECT_FALSE(children_of(s.server->pid()).count(first));
}

TEST(ProcessPool, ACancelReachesTheWorkerProcess) {
  ProcessServer s;
  const long long id = s.submit(1.0, 20.0);  // 200 steps of 20 ms
  auto c = s.server->client();
  ASSERT_EQ(s.once_past(id, 0.05)["state"], "running");
  const pid_t worker = s.worker_of(id);
  EXPECT_EQ(s.cancel(id), 202);
  const json j = wait_for_job(c, id, is_terminal_state, 10.0);
  EXPECT_EQ(j["state"], "canceled");
  EXPECT_LT(j["progress"]["fraction"].get<double>(), 0.9);  // stopped, not run to its end
  EXPECT_TRUE(children_of(s.server->pid()).count(worker));  // by the engine's flag: the worker lives on
}

// An engine stuck where it does not look at the cancel flag: the worker is killed once the grace
// (here 1 s) is over, the job ends canceled, and a new worker runs the next job.
TEST(ProcessPool, ACanceledJobWhoseEngineDoesNotStopHasItsWorkerKilled) {
  ProcessServer s("17:hang", FLUTTERLAB_TEST_SERVER, {"--cancel-grace-seconds", "1"});
  const long long id = s.submit(17.0, 20.0);
  auto c = s.server->client();
  ASSERT_EQ(wait_for_job(c, id, [](const json& j) { return j["state"] == "running"; })["state"], "running");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // stuck by now (its third step)
  const pid_t worker = s.worker_of(id);
  const auto asked = std::chrono::steady_clock::now();
  EXPECT_EQ(s.cancel(id), 202);
  const json j = wait_for_job(c, id, is_terminal_state, 10.0);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - asked).count();
  EXPECT_EQ(j["state"], "canceled") << j.dump();
  EXPECT_GE(took, 0.9);  // the grace first
  EXPECT_LT(took, 5.0);
  EXPECT_FALSE(children_of(s.server->pid()).count(worker));
  const long long next = s.submit(1.0);
  EXPECT_EQ(wait_for_job(c, next, is_terminal_state, 20.0)["state"], "succeeded");
}

TEST(ProcessPool, AStoppedOrKilledServerLeavesNoWorkerAndItsJobQueued) {
  for (const bool hard : {false, true}) {
    SCOPED_TRACE(hard ? "SIGKILL" : "SIGTERM");
    ProcessServer s;
    const long long id = s.submit(1.0, 20.0);
    ASSERT_EQ(s.once_past(id, 0.05)["state"], "running");
    const std::set<pid_t> workers = children_of(s.server->pid());
    ASSERT_EQ(workers.size(), 2u);
    if (hard)
      s.server->kill_hard();
    else
      EXPECT_EQ(s.server->terminate(), 0);
    for (pid_t w : workers)
      EXPECT_TRUE(eventually([&] { return !flutterlab::testing::process_exists(w); })) << w;
    flutterlab::store::JobStore store(s.dir / "flutterlab.sqlite3");
    EXPECT_TRUE(eventually([&] { return store.find(id)->state == flutterlab::store::JobState::queued; }));
    EXPECT_EQ(store.find(id)->attempts, 0);  // handed back, no attempt used up
  }
}

// The server's binary replaced or removed while it runs (an upgrade): a worker started after that
// still runs the server's own program, so its engine version matches the server's cache keys.
TEST(ProcessPool, AWorkerStartedAfterTheBinaryWasRemovedRunsTheServersOwn) {
  const auto bin_dir = flutterlab::testing::make_temp_dir("binary");
  const std::filesystem::path copy = bin_dir / "flutterlab_test_server";
  std::filesystem::copy_file(FLUTTERLAB_TEST_SERVER, copy);
  std::filesystem::permissions(copy, std::filesystem::perms::owner_all);
  ProcessServer s("", copy.string());
  std::filesystem::remove_all(bin_dir);
  const std::set<pid_t> before = children_of(s.server->pid());
  ASSERT_EQ(before.size(), 2u);
  for (pid_t w : before) ::kill(w, SIGKILL);
  EXPECT_TRUE(eventually([&] {
    const std::set<pid_t> now = children_of(s.server->pid());
    return now.size() == 2 && *now.begin() != *before.begin() && *now.rbegin() != *before.rbegin();
  }));
  const long long id = s.submit(1.0);
  auto c = s.server->client();
  EXPECT_EQ(wait_for_job(c, id, is_terminal_state, 20.0)["state"], "succeeded");
}

// POST /v1/run in a worker process of its own (executor processes): a fault of the engine under a
// synchronous run ends that process and answers that request 500 naming the fault, and the server
// and the next run go on; a run that does not stop at its wall-clock bound is ended from outside.
namespace {
json run_sync(ProcessServer& s, const json& doc, int* status = nullptr) {
  auto c = s.server->client();
  const auto r = post_json(c, "/v1/run", doc);
  if (status) *status = r ? r->status : -1;
  return r ? json::parse(r->body, nullptr, false) : json();
}

/// The children of the server that are not its job workers: the worker processes of POST /v1/run.
std::set<pid_t> sync_workers(ProcessServer& s, const std::set<pid_t>& job_workers) {
  std::set<pid_t> out;
  for (pid_t p : children_of(s.server->pid()))
    if (!job_workers.count(p)) out.insert(p);
  return out;
}
}  // namespace

TEST(SyncRunProcess, AFaultOfTheEngineEndsItsWorkerProcessAndThatRequestNotTheServer) {
  const std::vector<std::pair<std::string, std::string>> faults = {
      {"segv", "was killed by signal 11 (Segmentation fault)"},
      {"abort", "was killed by signal 6 (Aborted)"},
      {"kill", "was killed by signal 9 (Killed)"},
      {"exit", "exited with status 3"},
  };
  ProcessServer s("13:segv,14:abort,15:kill,16:exit");
  int status = 0;
  const json healthy = run_sync(s, short_case(1.0, 1.0), &status);
  ASSERT_EQ(status, 200) << healthy.dump();
  for (int k = 0; k < 4; ++k) {
    SCOPED_TRACE(faults[k].first);
    const json problem = run_sync(s, short_case(1.0, 13.0 + k), &status);
    EXPECT_EQ(status, 500) << problem.dump();
    const std::string detail = problem.value("detail", "");
    EXPECT_NE(detail.find(faults[k].second), std::string::npos) << detail;
    EXPECT_NE(detail.find("the server goes on"), std::string::npos) << detail;
    // The next run, in a new worker process, answers as the first did.
    EXPECT_EQ(run_sync(s, short_case(1.0, 1.0), &status), healthy);
    EXPECT_EQ(status, 200);
  }
  EXPECT_TRUE(s.server->alive());
  auto c = s.server->client();
  EXPECT_EQ(body_json(c.Get("/v1/health"))["status"], "ok");
}

TEST(SyncRunProcess, ARunThatDoesNotStopAtItsBoundIsEndedFromOutside) {
  ProcessServer s("17:hang", FLUTTERLAB_TEST_SERVER, {"--sync-wall-seconds", "1"});
  const std::set<pid_t> job_workers = children_of(s.server->pid());
  int status = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const json problem = run_sync(s, short_case(1.0, 17.0), &status);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(status, 422) << problem.dump();
  EXPECT_EQ(problem["errors"][0]["field"], "timeline.tbar_end") << problem.dump();
  EXPECT_GE(took, 1.0);
  EXPECT_LT(took, 8.0);  // the bound, the 2-s grace, and a loaded machine's slack
  EXPECT_TRUE(eventually([&] { return sync_workers(s, job_workers).empty(); }));  // killed and reaped
  EXPECT_EQ(run_sync(s, short_case(1.0, 1.0), &status)["kind"], "response");
  EXPECT_EQ(status, 200);
  EXPECT_TRUE(s.server->alive());
}

// The engine's own stop at the bound (the cancel flag) comes back across the pipe as the same
// input error, and the worker process lives on for the next run.
TEST(SyncRunProcess, ARunPastItsBoundStopsItselfAndItsWorkerProcessStays) {
  ProcessServer s("", FLUTTERLAB_TEST_SERVER, {"--sync-wall-seconds", "1"});
  const std::set<pid_t> job_workers = children_of(s.server->pid());
  int status = 0;
  const json problem = run_sync(s, short_case(60.0, 1.0), &status);  // 600 fake steps of 20 ms
  EXPECT_EQ(status, 422) << problem.dump();
  EXPECT_EQ(problem["errors"][0]["field"], "timeline.tbar_end") << problem.dump();
  const std::string message = problem["errors"][0]["message"];
  EXPECT_NE(message.find("synchronous limit of 1 s"), std::string::npos) << message;
  const std::set<pid_t> first = sync_workers(s, job_workers);
  EXPECT_EQ(first.size(), 1u);
  EXPECT_EQ(run_sync(s, short_case(1.0, 1.0), &status)["kind"], "response");
  EXPECT_EQ(sync_workers(s, job_workers), first);  // the same process took the next run
}

// What a worker process answers is the document the server's own thread gives (executor local),
// to the byte, for each kind POST /v1/run takes.
TEST(SyncRunProcess, AnAnswerIsTheSameDocumentAsTheServersOwnThreadGives) {
  ProcessServer processes;
  ProcessServer local("", FLUTTERLAB_TEST_SERVER, {"--executor", "local"});
  for (const std::string kind : {"response", "flutter", "closed_loop"}) {
    SCOPED_TRACE(kind);
    json doc = short_case(1.5, 0.7);
    doc["kind"] = kind;
    auto a = processes.server->client();
    auto b = local.server->client();
    const auto ra = post_json(a, "/v1/run", doc);
    const auto rb = post_json(b, "/v1/run", doc);
    ASSERT_TRUE(ra && rb);
    EXPECT_EQ(ra->status, 200) << ra->body.substr(0, 300);
    EXPECT_EQ(ra->status, rb->status);
    EXPECT_EQ(ra->body, rb->body);
    EXPECT_EQ(ra->get_header_value("Content-Type"), rb->get_header_value("Content-Type"));
  }
}

TEST(SyncRunProcess, AStoppedOrKilledServerLeavesNoWorkerProcessOfItsRuns) {
  for (const bool hard : {false, true}) {
    SCOPED_TRACE(hard ? "SIGKILL" : "SIGTERM");
    ProcessServer s;
    const std::set<pid_t> job_workers = children_of(s.server->pid());
    int status = 0;
    run_sync(s, short_case(1.0, 1.0), &status);
    ASSERT_EQ(status, 200);
    const std::set<pid_t> sync = sync_workers(s, job_workers);
    ASSERT_EQ(sync.size(), 1u);
    if (hard)
      s.server->kill_hard();
    else
      EXPECT_EQ(s.server->terminate(), 0);
    for (pid_t w : sync)
      EXPECT_TRUE(eventually([&] { return !flutterlab::testing::process_exists(w); })) << w;
  }
}

// A job whose engine is stuck where it neither reports progress nor looks at the cancel flag, and
// that nobody cancels: past --stall-seconds of silence its worker process fails it (kind system,
// not tried again: a stuck engine is stuck again) and ends, and the pool starts another. A job that
// runs longer than that but reports keeps going.
TEST(ProcessPool, AJobWhoseEngineIsSilentPastTheStallLimitFailsAndItsWorkerIsReplaced) {
  ProcessServer s("17:hang", FLUTTERLAB_TEST_SERVER, {"--stall-seconds", "1"});
  const long long stuck = s.submit(17.0);
  const long long reporting = s.submit(1.0, 25.0);  // 250 steps of 20 ms: 5 s, reporting every step
  auto c = s.server->client();
  const json j = wait_for_job(c, stuck, is_terminal_state, 30.0);
  ASSERT_EQ(j["state"], "failed") << j.dump();
  EXPECT_EQ(j["error"]["kind"], "system");
  const std::string message = j["error"]["message"];
  EXPECT_NE(message.find("no progress for 1 s"), std::string::npos) << message;
  EXPECT_EQ(j["attempts"], 1);
  EXPECT_EQ(wait_for_job(c, reporting, is_terminal_state, 30.0)["state"], "succeeded");
  EXPECT_EQ(wait_for_job(c, s.submit(1.2), is_terminal_state, 20.0)["state"], "succeeded");
  EXPECT_TRUE(eventually([&] { return body_json(c.Get("/v1/health"))["executor"]["alive"] == 2; }));
  EXPECT_TRUE(s.server->alive());
}
