// Storage faults against a real `flutterlab serve` (label hostile): a full disk (a small tmpfs, or
// a file-size limit where mounting is not allowed), a truncated and a deleted result file, an empty
// or damaged database file, and SIGKILL at random moments during real Theodorsen jobs. Each fails
// one job or is refused with its reason; none stops the service or serves wrong data.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/resource.h>

#include <fstream>
#include <random>

#include "server/jobs/result_files.hpp"
#include "server/store/job_store.hpp"
#include "tests/server/server_fixture.hpp"
#include "tests/server/server_process.hpp"

using flutterlab::testing::is_terminal_state;
using flutterlab::testing::ServerProcess;
using flutterlab::testing::wait_for_job;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

json theodorsen_response(double tbar_end, double alpha_deg = 1.0) {
  return {{"kind", "response"},
          {"flow", {{"aero_model", "theodorsen"}, {"mach", 0.3}}},
          {"speed", {{"ubar", 2.0}}},
          {"initial", {{"alpha_deg", alpha_deg}}},
          {"timeline", {{"tbar_end", tbar_end}}}};
}

/// The server of these tests: a result the disk refuses is tried again for 2 s (1 s, then 2 s apart).
std::vector<std::string> serve_args(const fs::path& data) {
  return {"serve",     "--port",      "0",
          "--data",    data.string(), "--no-web",
          "--workers", "1",           "--storage-retry-seconds",
          "2"};
}

long long submit(httplib::Client& c, const json& doc, int expect = 202) {
  const auto r = c.Post("/v1/jobs", doc.dump(), "application/json");
  EXPECT_TRUE(r);
  if (!r) return -1;
  EXPECT_EQ(r->status, expect) << r->body.substr(0, 300);
  return json::parse(r->body).value("id", -1LL);
}

json finished(httplib::Client& c, long long id, double timeout_s = 60) {
  return wait_for_job(c, id, is_terminal_state, timeout_s);
}

std::vector<fs::path> temporaries(const fs::path& data) {
  std::vector<fs::path> out;
  std::error_code ec;
  if (!fs::exists(data / "results")) return out;
  for (const auto& e : fs::recursive_directory_iterator(data / "results", ec))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) out.push_back(e.path());
  return out;
}

/// The result file a succeeded job points to.
fs::path result_file(const fs::path& data, const json& job) {
  return data / flutterlab::jobs::result_relative_path(job.at("input_hash").get<std::string>());
}

/// A folder on a tmpfs of `bytes`, unmounted on destruction; or, where mounting is not allowed,
/// a plain folder with the server's file size limited to `bytes` (EFBIG instead of ENOSPC).
class SmallDisk {
 public:
  explicit SmallDisk(std::size_t bytes) : dir_(flutterlab::testing::make_temp_dir("small-disk")) {
    mounted_ = ::mount("tmpfs", dir_.c_str(), "tmpfs", 0, ("size=" + std::to_string(bytes)).c_str()) == 0;
    limit_ = bytes;
  }
  ~SmallDisk() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
    fs::remove_all(dir_);
  }
  /// Starts the server; without a tmpfs its file size is limited while it is spawned.
  std::unique_ptr<ServerProcess> serve(const fs::path& data) {
    if (mounted_) return std::make_unique<ServerProcess>(FLUTTERLAB_EXECUTABLE, serve_args(data));
    rlimit old{};
    ::getrlimit(RLIMIT_FSIZE, &old);
    rlimit small = old;
    small.rlim_cur = limit_;
    auto old_handler = ::signal(SIGXFSZ, SIG_IGN);  // inherited: a write past the limit fails instead
    ::setrlimit(RLIMIT_FSIZE, &small);
    auto p = std::make_unique<ServerProcess>(FLUTTERLAB_EXECUTABLE, serve_args(data));
    ::setrlimit(RLIMIT_FSIZE, &old);
    ::signal(SIGXFSZ, old_handler);
    return p;
  }
  const fs::path& dir() const { return dir_; }
  bool mounted() const { return mounted_; }

 private:
  fs::path dir_;
  bool mounted_ = false;
  std::size_t limit_ = 0;
};

}  // namespace

TEST(FaultInjection, AFullDiskFailsTheJobThatCannotBeStoredAndNothingElse) {
  SmallDisk disk(3 << 20);
  std::cout << (disk.mounted() ? "a 3 MiB tmpfs" : "a 3 MiB file size limit (no tmpfs here)") << "\n";
  const fs::path data = disk.dir() / "data";
  auto server = disk.serve(data);
  auto c = server->client();
  // 1. A small result fits.
  const long long small = submit(c, theodorsen_response(5.0));
  const json first = finished(c, small);
  ASSERT_EQ(first["state"], "succeeded") << first.dump();
  const std::string first_result = c.Get(("/v1/jobs/" + std::to_string(small) + "/result").c_str())->body;
  // 2. Results too large for what is left: each fails with the reason, leaving no temporary file.
  int storage_failures = 0;
  for (int i = 0; i < 4; ++i) {
    const long long big = submit(c, theodorsen_response(300.0 + i));
    const json j = finished(c, big, 120);
    if (j["state"] == "failed") {
      EXPECT_EQ(j["error"]["kind"], "storage") << j.dump();
      EXPECT_NE(j["error"]["message"].get<std::string>().find("could not be stored"), std::string::npos);
      EXPECT_NE(j["error"]["message"].get<std::string>().find("tried for"), std::string::npos);
      ++storage_failures;
    }
    EXPECT_TRUE(temporaries(data).empty()) << temporaries(data).front();
    ASSERT_TRUE(server->alive());
    EXPECT_EQ(c.Get("/v1/health")->status, 200);
  }
  EXPECT_GE(storage_failures, 3);
  // 3. The earlier result is still served whole.
  const auto again = c.Get(("/v1/jobs/" + std::to_string(small) + "/result").c_str());
  EXPECT_EQ(again->status, 200);
  EXPECT_EQ(again->body, first_result);
  // 4. Fill the disk to the last byte: the database cannot be written either. Submissions may be
  //    refused, jobs may wait; the server answers and does not stop.
  if (disk.mounted()) {
    std::ofstream filler(disk.dir() / "filler", std::ios::binary);
    const std::string block(4096, 'x');
    while (filler.write(block.data(), block.size())) {
    }
  }
  for (int i = 0; i < 5; ++i) {
    const auto r = c.Post("/v1/jobs", theodorsen_response(1.0 + i).dump(), "application/json");
    ASSERT_TRUE(r) << "no answer with the disk full";
    EXPECT_TRUE(r->status == 202 || r->status == 500 || r->status == 503) << r->status << " " << r->body;
    EXPECT_EQ(c.Get("/v1/health")->status, 200);
  }
  std::this_thread::sleep_for(std::chrono::seconds(2));
  ASSERT_TRUE(server->alive()) << "the full disk ended the process";
  // 5. Space again: the service goes on.
  fs::remove(disk.dir() / "filler");
  const long long after = submit(c, theodorsen_response(2.0, 3.0));
  EXPECT_EQ(finished(c, after, 30)["state"], "succeeded");
  EXPECT_EQ(server->terminate(), 0);
}

TEST(FaultInjection, ATruncatedOrDeletedResultIsNeverServedAndIsComputedAgain) {
  const fs::path data = flutterlab::testing::make_temp_dir("damaged") / "data";
  ServerProcess server(FLUTTERLAB_EXECUTABLE, serve_args(data));
  auto c = server.client();
  for (const std::string damage : {"truncate", "delete", "flip"}) {
    const json doc = theodorsen_response(4.0, damage == "truncate" ? 1.5 : damage == "delete" ? 2.5 : 3.5);
    const long long id = submit(c, doc);
    const json job = finished(c, id);
    ASSERT_EQ(job["state"], "succeeded");
    const long long cached = submit(c, doc, 200);  // a cached resubmission shares the file
    const fs::path file = result_file(data, job);
    const auto size = fs::file_size(file);
    if (damage == "truncate") fs::resize_file(file, size / 2);
    if (damage == "delete") fs::remove(file);
    if (damage == "flip") {
      // One byte changed (to another digit than the one there, so the file always changes).
      std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
      f.seekg(static_cast<std::streamoff>(size / 2));
      const char was = static_cast<char>(f.get());
      f.seekp(static_cast<std::streamoff>(size / 2));
      f.put(was == '7' ? '8' : '7');
    }
    const auto r = c.Get(("/v1/jobs/" + std::to_string(id) + "/result").c_str());
    EXPECT_EQ(r->status, 409) << damage << ": " << r->body.substr(0, 200);
    for (long long j : {id, cached}) {
      const json now = json::parse(c.Get(("/v1/jobs/" + std::to_string(j)).c_str())->body);
      EXPECT_EQ(now["state"], "failed") << damage;
      EXPECT_EQ(now["error"]["kind"], "storage") << damage;
      EXPECT_EQ(c.Get(("/v1/jobs/" + std::to_string(j) + "/result").c_str())->status, 409);
    }
    // The case is computed again, not answered from the damaged cache.
    const long long redo = submit(c, doc, 202);
    const json done = finished(c, redo);
    EXPECT_EQ(done["state"], "succeeded") << done.dump();
    EXPECT_FALSE(done["cached"].get<bool>());
    const auto fresh = c.Get(("/v1/jobs/" + std::to_string(redo) + "/result").c_str());
    EXPECT_EQ(fresh->status, 200);
    EXPECT_TRUE(json::accept(fresh->body));
  }
  EXPECT_EQ(server.terminate(), 0);
  fs::remove_all(data.parent_path());
}

TEST(FaultInjection, AnEmptyOrDamagedDatabaseIsRefusedAtStartAndANewFolderStartsFresh) {
  const fs::path root = flutterlab::testing::make_temp_dir("dbfile");
  auto serve_output = [&](const fs::path& data, int& rc) {
    const std::string cmd = "timeout 10 " + std::string(FLUTTERLAB_EXECUTABLE) +
                            " serve --port 0 --no-web --data " + data.string() + " 2>&1 </dev/null";
    FILE* p = ::popen(cmd.c_str(), "r");
    std::string out;
    char buf[512];
    while (std::fgets(buf, sizeof buf, p)) {
      out += buf;
      if (out.find("\"port\"") != std::string::npos) break;  // it started: stop it
    }
    if (out.find("\"port\"") != std::string::npos)
      std::system(("pkill -f -- '--data " + data.string() + "'").c_str());
    rc = WEXITSTATUS(::pclose(p));
    return out;
  };
  int rc = 0;
  for (const std::string kind : {"empty", "garbage", "foreign"}) {
    const fs::path data = root / kind;
    fs::create_directories(data);
    const fs::path db = data / "flutterlab.sqlite3";
    if (kind == "empty") std::ofstream(db).close();
    if (kind == "garbage") std::ofstream(db) << std::string(8192, 'z');
    if (kind == "foreign")
      std::system(("sqlite3 " + db.string() +
                   " 'CREATE TABLE t(x)' 2>/dev/null || "
                   "printf 'SQLite format 3\\0' > " +
                   db.string())
                      .c_str());
    const std::string out = serve_output(data, rc);
    EXPECT_NE(rc, 0) << kind << ": " << out;
    if (kind != "empty") {
      EXPECT_NE(out.find("cannot be used"), std::string::npos) << kind << ": " << out;
    }
    EXPECT_NE(out.find(db.string()), std::string::npos) << kind << ": the message names the file: " << out;
    if (kind == "empty") {
      EXPECT_NE(out.find("empty"), std::string::npos) << out;
      EXPECT_EQ(fs::file_size(db), 0u) << "the refused file is left as it was";
    }
  }
  // A new folder starts with a new store.
  {
    ServerProcess fresh(FLUTTERLAB_EXECUTABLE, serve_args(root / "new"));
    EXPECT_EQ(fresh.client().Get("/v1/health")->status, 200);
    EXPECT_EQ(fresh.terminate(), 0);
  }
  EXPECT_GT(fs::file_size(root / "new" / "flutterlab.sqlite3"), 0u);
  fs::remove_all(root);
}

TEST(FaultInjection, SigkillAtRandomMomentsDuringTwentyRealJobsEndsEachExactlyOnce) {
  const fs::path data = flutterlab::testing::make_temp_dir("kill") / "data";
  std::mt19937 rng(20261218);
  std::vector<long long> ids;
  std::vector<json> docs;
  {
    ServerProcess s(FLUTTERLAB_EXECUTABLE, serve_args(data));
    auto c = s.client();
    for (int i = 0; i < 20; ++i) {
      docs.push_back(theodorsen_response(60.0 + i, 1.0 + 0.1 * i));
      ids.push_back(submit(c, docs.back()));
    }
    s.kill_hard();
  }
  for (int round = 0; round < 6; ++round) {
    ServerProcess s(FLUTTERLAB_EXECUTABLE, serve_args(data));
    std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(20, 400)(rng)));
    s.kill_hard();
  }
  ServerProcess s(FLUTTERLAB_EXECUTABLE, serve_args(data));
  auto c = s.client();
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const json j = finished(c, ids[i], 120);
    ASSERT_TRUE(is_terminal_state(j)) << j.dump();
    if (j["state"] == "failed")
      EXPECT_EQ(j["error"]["kind"], "system") << j.dump();  // killed in every attempt
    else
      EXPECT_EQ(j["state"], "succeeded");
  }
  EXPECT_EQ(s.terminate(), 0);
  flutterlab::store::JobStore store(data / "flutterlab.sqlite3");
  int succeeded = 0;
  for (long long id : ids) {
    const int ends = store.transitions_into(id, flutterlab::store::JobState::succeeded) +
                     store.transitions_into(id, flutterlab::store::JobState::failed) +
                     store.transitions_into(id, flutterlab::store::JobState::canceled);
    EXPECT_EQ(ends, 1) << "job " << id;
    if (store.find(id)->state == flutterlab::store::JobState::succeeded) {
      ++succeeded;
      // Its result is whole: the file's SHA-256 is the one recorded.
      const auto entry = store.result_entry(store.find(id)->input_hash);
      ASSERT_TRUE(entry && entry->sha256);
      EXPECT_NO_THROW(flutterlab::jobs::read_result(data, entry->path, entry->sha256));
    }
  }
  std::cout << succeeded << " of 20 succeeded after 7 kills\n";
  EXPECT_GE(succeeded, 17);
  fs::remove_all(data.parent_path());
}
