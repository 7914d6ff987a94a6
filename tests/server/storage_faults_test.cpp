// The worker pool when storage fails: a result that cannot be written (a full disk) is tried again
// and stored once the disk takes it, the job saying meanwhile why it waits; when the time is up the
// job fails with error kind storage saying how long it tried; a server stopping meanwhile hands the
// job back to the queue; a job another worker took meanwhile is let go. A running job of this
// process that no worker runs (its end was not recorded) keeps its lease only until it runs out,
// and then runs again; a result file written but never recorded is taken then, not computed again,
// when it is this case's whole result, and never when it is anything else.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>

#include "engine/case/validate.hpp"
#include "server/jobs/case_hash.hpp"
#include "server/jobs/local_pool_executor.hpp"
#include "server/json/case_json.hpp"
#include "tests/server/server_fixture.hpp"

using flutterlab::jobs::ExecutorContext;
using flutterlab::jobs::LocalPoolExecutor;
using flutterlab::jobs::StoredFile;
using flutterlab::store::JobId;
using flutterlab::store::JobRecord;
using flutterlab::store::JobState;
using flutterlab::store::JobStore;

namespace {

/// A store, events and a pool of one worker running the fake engine, with `write` as its disk.
struct Pool {
  explicit Pool(ExecutorContext::WriteResult write, double retry_seconds = 600.0, double lease_seconds = 30.0)
      : dir(flutterlab::testing::make_temp_dir("storage")), store(dir / "db.sqlite3") {
    ExecutorContext ctx{
        &store,
        &events,
        dir,
        [runs = runs](const flutterlab::simulation::ValidatedCase& c, const flutterlab::RunControl& control) {
          ++*runs;
          return flutterlab::testing::fake_run(c.value(), control, 1);
        },
        flutterlab::jobs::process_owner_id(),
        lease_seconds};
    ctx.write_result = std::move(write);
    ctx.storage_retry_seconds = retry_seconds;
    executor = std::make_unique<LocalPoolExecutor>(ctx, 1);
  }
  ~Pool() {
    executor->stop();
    std::filesystem::remove_all(dir);
  }
  static flutterlab::simulation::ValidatedCase case_of(double alpha_deg) {
    return flutterlab::server::case_from_json(flutterlab::testing::short_case(1.0, alpha_deg));
  }
  /// The result document the fake engine gives the case at `alpha_deg`, as a worker writes it.
  static std::string result_text(double alpha_deg) {
    const auto runner = [](const flutterlab::simulation::ValidatedCase& c,
                           const flutterlab::RunControl& control) {
      return flutterlab::testing::fake_run(c.value(), control, 0);
    };
    return flutterlab::jobs::run_to_result_text(runner, case_of(alpha_deg), flutterlab::RunControl{});
  }
  JobId submit(double alpha_deg = 1.0) {
    const auto c = case_of(alpha_deg);
    flutterlab::store::NewJob j;
    j.kind = "response";
    j.case_json = flutterlab::server::canonical_case_text(c);
    j.input_hash = flutterlab::jobs::input_hash_of(c);
    return store.insert(j).job->id;
  }
  /// Polls the job until `done` or 30 s; returns the last record.
  template <class Pred>
  JobRecord wait(JobId id, Pred done) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    JobRecord j = *store.find(id);
    while (!done(j) && std::chrono::steady_clock::now() < end) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      j = *store.find(id);
    }
    return j;
  }

  std::shared_ptr<std::atomic<int>> runs = std::make_shared<std::atomic<int>>(0);  // engine runs
  std::filesystem::path dir;
  JobStore store;
  flutterlab::jobs::JobEvents events;
  std::unique_ptr<LocalPoolExecutor> executor;
};

/// A disk that refuses the first `failures` writes (then every one, with failures < 0).
ExecutorContext::WriteResult full_disk(std::shared_ptr<std::atomic<int>> calls, int failures) {
  return [calls, failures](const std::filesystem::path& d, const std::string& h, const std::string& t) {
    const int n = ++*calls;
    if (failures < 0 || n <= failures) throw std::runtime_error("No space left on device");
    return flutterlab::jobs::write_result(d, h, t);
  };
}

bool ended(const JobRecord& j) {
  return j.state == JobState::succeeded || j.state == JobState::failed || j.state == JobState::canceled;
}

}  // namespace

TEST(StorageFaults, AResultTheDiskRefusesAtFirstIsStoredOnceItTakesIt) {
  auto calls = std::make_shared<std::atomic<int>>(0);
  Pool pool(full_disk(calls, 2));
  const JobId id = pool.submit();
  pool.executor->start();
  const JobRecord waiting = pool.wait(id, [](const JobRecord& j) {
    return j.stage.find("could not be stored") != std::string::npos || ended(j);
  });
  EXPECT_NE(waiting.stage.find("No space left on device"), std::string::npos) << waiting.stage;
  EXPECT_EQ(waiting.state, JobState::running);
  const JobRecord done = pool.wait(id, ended);
  ASSERT_EQ(done.state, JobState::succeeded) << (done.error ? done.error->message : "");
  EXPECT_EQ(calls->load(), 3);  // two refused, the third stored
  ASSERT_TRUE(done.result_path);
  EXPECT_FALSE(flutterlab::jobs::read_file(pool.dir / *done.result_path).empty());
}

TEST(StorageFaults, AResultTheDiskNeverTakesFailsItsJobSayingHowLongItTried) {
  auto calls = std::make_shared<std::atomic<int>>(0);
  Pool pool(full_disk(calls, -1), 2.5);
  const JobId id = pool.submit();
  pool.executor->start();
  const JobRecord done = pool.wait(id, ended);
  ASSERT_EQ(done.state, JobState::failed);
  ASSERT_TRUE(done.error);
  EXPECT_EQ(done.error->kind, "storage");
  EXPECT_NE(done.error->message.find("No space left on device"), std::string::npos) << done.error->message;
  EXPECT_NE(done.error->message.find("tried for 3 s"), std::string::npos) << done.error->message;  // 1 + 2 s
  EXPECT_EQ(calls->load(), 3);
}

TEST(StorageFaults, AServerStoppingWhileTheDiskIsFullHandsTheJobBackToTheQueue) {
  auto calls = std::make_shared<std::atomic<int>>(0);
  Pool pool(full_disk(calls, -1));
  const JobId id = pool.submit();
  pool.executor->start();
  pool.wait(id, [&](const JobRecord&) { return calls->load() > 0; });
  pool.executor->stop();
  const JobRecord j = *pool.store.find(id);
  EXPECT_EQ(j.state, JobState::queued);  // to be run again, not failed
  EXPECT_FALSE(j.error);
}

// A job left running under this process's owner that no worker runs (as when the store did not
// take a job's end): before, every lease of the owner was renewed, and it stayed running for ever.
TEST(StorageFaults, ARunningJobNoWorkerRunsIsRequeuedWhenItsLeaseRunsOutAndRunsAgain) {
  Pool pool(flutterlab::jobs::write_result, 600.0, 1.0);
  const JobId id = pool.submit();
  ASSERT_TRUE(pool.store.claim_next(flutterlab::jobs::process_owner_id(), 1.0));  // running, nobody's
  pool.executor->start();
  const JobRecord done = pool.wait(id, ended);
  EXPECT_EQ(done.state, JobState::succeeded);
  EXPECT_EQ(done.attempts, 2);
}

// The store took a job's file but not its row (a full database disk, or the process stopped
// between the two): the job runs again when its lease runs out, and takes the file.
TEST(StorageFaults, AResultWrittenButNeverRecordedIsTakenNotComputedAgain) {
  Pool pool(flutterlab::jobs::write_result);
  const std::string hash = flutterlab::jobs::input_hash_of(Pool::case_of(1.0));
  const std::string text = Pool::result_text(1.0);
  const StoredFile written = flutterlab::jobs::write_result(pool.dir, hash, text);
  const JobId id = pool.submit(1.0);
  pool.executor->start();
  const JobRecord done = pool.wait(id, ended);
  ASSERT_EQ(done.state, JobState::succeeded) << (done.error ? done.error->message : "");
  EXPECT_EQ(pool.runs->load(), 0);
  ASSERT_TRUE(done.result_path);
  EXPECT_EQ(*done.result_path, written.relative_path);
  const auto entry = pool.store.result_entry(hash);
  ASSERT_TRUE(entry);
  EXPECT_EQ(entry->sha256, written.sha256);  // recorded now, so checked on every read
  EXPECT_EQ(flutterlab::jobs::read_result(pool.dir, *done.result_path, entry->sha256), text);
}

// Anything else at the result's path is no result of this case: computed again and overwritten.
TEST(StorageFaults, AWrittenFileThatIsNotThisCasesWholeResultIsComputedAgain) {
  const std::string good = Pool::result_text(1.0);
  nlohmann::json other_engine = nlohmann::json::parse(good);
  other_engine["engine_version"] = "0.0.0-another";
  nlohmann::json no_summary = nlohmann::json::parse(good);
  no_summary.erase("summary");
  const std::vector<std::pair<std::string, std::string>> files = {
      {"empty", ""},
      {"cut short", good.substr(0, good.size() / 2)},
      {"not a document", "[1, 2, 3]"},
      {"another case's result", Pool::result_text(2.0)},
      {"another engine's result", other_engine.dump()},
      {"no summary", no_summary.dump()},
      {"a case that is not valid",
       [&] {
         nlohmann::json j = nlohmann::json::parse(good);
         j["case"]["structure"]["mu"] = -1.0;
         return j.dump();
       }()},
  };
  for (const auto& [what, text] : files) {
    SCOPED_TRACE(what);
    Pool pool(flutterlab::jobs::write_result);
    const std::string hash = flutterlab::jobs::input_hash_of(Pool::case_of(1.0));
    flutterlab::jobs::write_file_atomically(pool.dir / flutterlab::jobs::result_relative_path(hash), text);
    EXPECT_FALSE(flutterlab::jobs::find_unrecorded_result(pool.dir, hash));
    const JobId id = pool.submit(1.0);
    pool.executor->start();
    const JobRecord done = pool.wait(id, ended);
    ASSERT_EQ(done.state, JobState::succeeded) << (done.error ? done.error->message : "");
    EXPECT_EQ(pool.runs->load(), 1);
    EXPECT_EQ(flutterlab::jobs::read_file(pool.dir / *done.result_path), good);
  }
}

// A recorded result found altered is dropped from the cache and set aside, so it is never taken
// as a result written but not recorded.
TEST(StorageFaults, AnAlteredResultIsSetAsideAndComputedAgain) {
  Pool pool(flutterlab::jobs::write_result);
  const std::string hash = flutterlab::jobs::input_hash_of(Pool::case_of(1.0));
  pool.executor->start();
  const JobRecord first = pool.wait(pool.submit(1.0), ended);
  ASSERT_EQ(first.state, JobState::succeeded);
  const std::filesystem::path file = pool.dir / *first.result_path;
  nlohmann::json altered = nlohmann::json::parse(flutterlab::jobs::read_file(file));
  altered["notes"].push_back("edited by hand");  // still this case's document, but not as written
  std::filesystem::remove(file);
  flutterlab::jobs::write_file_atomically(file, altered.dump());
  EXPECT_FALSE(flutterlab::jobs::find_intact_result(pool.store, pool.dir, hash));
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(file) += ".damaged"));
  EXPECT_FALSE(flutterlab::jobs::find_unrecorded_result(pool.dir, hash));
  const JobRecord again = pool.wait(pool.submit(1.0), ended);
  ASSERT_EQ(again.state, JobState::succeeded);
  EXPECT_EQ(pool.runs->load(), 2);
  EXPECT_EQ(flutterlab::jobs::read_file(file), Pool::result_text(1.0));
}

// A job whose lease ran out while its result waited for the disk, and that another worker took:
// this one stops trying and leaves the job to it.
TEST(StorageFaults, AJobAnotherWorkerTookWhileItsResultWaitedIsLetGo) {
  auto calls = std::make_shared<std::atomic<int>>(0);
  Pool pool(full_disk(calls, -1));
  const JobId id = pool.submit();
  pool.executor->start();
  pool.wait(id, [&](const JobRecord& j) { return j.stage.find("could not be stored") != std::string::npos; });
  ASSERT_EQ(pool.store.recover([](const std::string&) { return false; }), 1);  // as if its lease ran out
  const auto other = pool.store.claim_next("elsewhere:1:1", 600.0);
  ASSERT_TRUE(other);
  ASSERT_EQ(other->job.id, id);
  const int at_take = calls->load();
  std::this_thread::sleep_for(std::chrono::milliseconds(4500));  // retries at 1, 2, 4 s would come
  EXPECT_LE(calls->load(), at_take + 1);  // the write under way when it was taken, at most
  const JobRecord j = *pool.store.find(id);
  EXPECT_EQ(j.state, JobState::running);
  EXPECT_EQ(j.lease_owner.value_or(""), "elsewhere:1:1");
  EXPECT_EQ(pool.executor->status().busy, 0);
}
