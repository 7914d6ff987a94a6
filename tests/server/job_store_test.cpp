// The SQLite job record on its own: a claim goes to one worker only, even from two connections
// (two processes' worth); a worker that lost its lease cannot finish the job; recovery requeues
// jobs of dead owners and fails them once their attempts are used up; migrations are numbered.
#include "server/store/job_store.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <thread>

#include "tests/server/server_fixture.hpp"

using namespace flutterlab::store;

namespace {
NewJob job_with(const std::string& hash) {
  NewJob j;
  j.kind = "response";
  j.case_json = "{}";
  j.input_hash = hash;
  return j;
}
}  // namespace

TEST(JobStore, EachQueuedJobIsClaimedByExactlyOneWorkerAcrossConnections) {
  const auto dir = flutterlab::testing::make_temp_dir("store");
  JobStore a(dir / "db.sqlite3"), b(dir / "db.sqlite3");  // two connections to one file
  for (int i = 0; i < 60; ++i) a.insert(job_with(std::string("h").append(std::to_string(i))));
  std::mutex m;
  std::multiset<JobId> claimed;
  std::vector<std::thread> workers;
  for (int w = 0; w < 4; ++w)
    workers.emplace_back([&, w] {
      JobStore& s = w % 2 ? a : b;
      while (auto c = s.claim_next("worker-" + std::to_string(w), 30)) {
        std::lock_guard lock(m);
        claimed.insert(c->job.id);
      }
    });
  for (auto& t : workers) t.join();
  EXPECT_EQ(claimed.size(), 60u);
  for (JobId id : claimed) EXPECT_EQ(claimed.count(id), 1u) << id;
  EXPECT_EQ(a.count_by_state()["running"], 60);
  // Every numbered migration of server/store/migrations was applied (001 jobs, 002 cluster arrays).
  EXPECT_EQ(a.database().schema_version(), 4);
  std::filesystem::remove_all(dir);
}

TEST(JobStore, AWorkerWithoutTheLeaseCannotCompleteAndRecoveryRequeuesThenFails) {
  const auto dir = flutterlab::testing::make_temp_dir("lease");
  JobStore s(dir / "db.sqlite3");
  const JobId id = s.insert(job_with("x")).job->id;
  auto c = s.claim_next("dead:1:1", 30);
  ASSERT_TRUE(c);
  EXPECT_FALSE(s.complete_succeeded(id, "someone-else", "results/x.json", false, "v", std::nullopt));
  EXPECT_FALSE(s.complete_failed(id, "someone-else", {"internal", "no", ""}));
  // The owner is gone: requeued (attempt 1 of 3), then claimed and lost twice more: failed.
  const auto dead = [](const std::string&) { return false; };
  EXPECT_EQ(s.recover(dead), 1);
  EXPECT_EQ(s.find(id)->state, JobState::queued);
  for (int attempt = 2; attempt <= 3; ++attempt) {
    ASSERT_TRUE(s.claim_next("dead:1:" + std::to_string(attempt), 30));
    s.recover(dead);
  }
  const auto j = s.find(id);
  EXPECT_EQ(j->state, JobState::failed);
  EXPECT_EQ(j->attempts, 3);
  ASSERT_TRUE(j->error);
  EXPECT_EQ(j->error->kind, "system");
  EXPECT_FALSE(s.complete_succeeded(id, "dead:1:3", "results/x.json", false, "v",
                                    std::nullopt));  // a late finish is refused
  EXPECT_EQ(s.transitions_into(id, JobState::succeeded), 0);
  std::filesystem::remove_all(dir);
}

TEST(JobStore, ACompletedResultIsCachedByInputHashAndQueueLimitHolds) {
  const auto dir = flutterlab::testing::make_temp_dir("cache");
  JobStore s(dir / "db.sqlite3");
  const JobId id = s.insert(job_with("same")).job->id;
  ASSERT_TRUE(s.claim_next("w", 30));
  ASSERT_TRUE(s.complete_succeeded(id, "w", "results/sa/same.json", false, "v", std::nullopt));
  const InsertResult again = s.insert(job_with("same"));
  EXPECT_EQ(again.outcome, InsertOutcome::cached);
  EXPECT_EQ(again.job->state, JobState::succeeded);
  EXPECT_EQ(again.job->result_path, "results/sa/same.json");
  // Every later submission of the case answers with that one cached job: the table does not grow.
  for (int i = 0; i < 20; ++i) EXPECT_EQ(s.insert(job_with("same")).job->id, again.job->id);
  EXPECT_EQ(s.count_by_state()["succeeded"], 2);
  NewJob limited = job_with("other");
  limited.max_queued = 1;
  EXPECT_EQ(s.insert(limited).outcome, InsertOutcome::created);
  limited.input_hash = "third";
  EXPECT_EQ(s.insert(limited).outcome, InsertOutcome::queue_full);
  std::filesystem::remove_all(dir);
}

// An accepted job, a job's end and a recorded result must survive a power loss, not only a crash:
// the connection syncs the WAL at every commit (synchronous FULL, 2), and the advisory writes
// (progress, lease renewals) that skip the sync give it back when they end, whether they wrote
// or not.
TEST(JobStore, CommitsAreSyncedAndAdvisoryWritesGiveTheSyncBack) {
  const auto dir = flutterlab::testing::make_temp_dir("store");
  JobStore s(dir / "db.sqlite3");
  const auto synchronous = [&] {
    Statement q = s.database().prepare("PRAGMA synchronous");
    EXPECT_TRUE(q.step());
    return q.column_int(0);
  };
  EXPECT_EQ(synchronous(), 2);
  const JobId id = s.insert(job_with("h1")).job->id;
  ASSERT_TRUE(s.claim_next("me", 30));
  EXPECT_EQ(synchronous(), 2);
  bool cancel = false;
  EXPECT_TRUE(s.record_progress(id, "me", {0.5, "half", std::nullopt, std::nullopt}, 30, cancel));
  EXPECT_EQ(synchronous(), 2);
  EXPECT_FALSE(s.record_progress(id, "not me", {0.6, "x", std::nullopt, std::nullopt}, 30, cancel));
  EXPECT_EQ(synchronous(), 2);
  s.renew_leases("me", 30);
  s.renew_leases("me", 30, {id});
  EXPECT_EQ(synchronous(), 2);
  EXPECT_TRUE(s.complete_succeeded(id, "me", "results/h1.json", false, "v", std::string("00")));
  EXPECT_EQ(synchronous(), 2);
  std::filesystem::remove_all(dir);
}
