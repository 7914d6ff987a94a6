// A hostile but fair client against a real `flutterlab serve` on loopback (label hostile): every
// class of request that once stopped, froze or fooled the service (issue 15), each request
// asserting its status, the field it names where there is one, that nothing was queued, and that
// /v1/health still answers. Raw sockets, so that what no HTTP library would send can be sent.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>

#include "tests/server/server_fixture.hpp"
#include "tests/server/server_process.hpp"

using flutterlab::testing::ServerProcess;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

int connect_to(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

struct Answer {
  int status = 0;  // 0: no answer (connection closed or timed out)
  std::string head, body;
  json problem;  // the body as JSON, or null
  double seconds = 0;
};

/// Reads one answer (a Content-Length or chunked body, or up to the close) within `timeout_s`.
Answer read_answer(int fd, double timeout_s, Clock::time_point start) {
  Answer a;
  std::string in;
  const auto end = start + std::chrono::milliseconds(static_cast<long>(timeout_s * 1000));
  char buf[65536];
  for (;;) {
    const auto head_end = in.find("\r\n\r\n");
    if (head_end != std::string::npos) {
      std::string head = in.substr(0, head_end);
      std::string lower = head;
      std::transform(lower.begin(), lower.end(), lower.begin(),
                     [](unsigned char c) { return std::tolower(c); });
      const auto cl = lower.find("content-length:");
      if (cl != std::string::npos && in.size() >= head_end + 4 + std::stoul(lower.substr(cl + 15))) break;
      if (lower.find("transfer-encoding: chunked") != std::string::npos &&
          in.find("\r\n0\r\n\r\n") != std::string::npos)
        break;
    }
    const int left =
        static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(end - Clock::now()).count());
    pollfd p{fd, POLLIN, 0};
    if (left <= 0 || ::poll(&p, 1, left) <= 0) break;
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n <= 0) break;
    in.append(buf, static_cast<std::size_t>(n));
  }
  a.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (in.rfind("HTTP/1.1 ", 0) == 0 && in.size() >= 12) a.status = std::atoi(in.substr(9, 3).c_str());
  const auto head_end = in.find("\r\n\r\n");
  if (head_end != std::string::npos) {
    a.head = in.substr(0, head_end);
    a.body = in.substr(head_end + 4);
  }
  a.problem = json::parse(a.body, nullptr, false);
  if (a.problem.is_discarded()) a.problem = nullptr;
  return a;
}

/// Sends `bytes` on a new connection, half-closes, and reads the answer.
Answer raw(int port, const std::string& bytes, double timeout_s = 10) {
  const int fd = connect_to(port);
  if (fd < 0) return {};
  const auto start = Clock::now();
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) break;  // the server may answer and close before reading all of it
    sent += static_cast<std::size_t>(n);
  }
  ::shutdown(fd, SHUT_WR);
  Answer a = read_answer(fd, timeout_s, start);
  ::close(fd);
  return a;
}

std::string request(const std::string& method, const std::string& target, const std::string& body = "",
                    const std::string& extra_headers = "", const std::string& type = "application/json") {
  std::string r =
      method + " " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n" + extra_headers;
  if (!body.empty() || method == "POST") {
    if (!type.empty()) r += "Content-Type: " + type + "\r\n";
    r += "Content-Length: " + std::to_string(body.size()) + "\r\n";
  }
  return r + "\r\n" + body;
}

std::string nested(int depth, const std::string& leaf = "0") {
  std::string s;
  for (int i = 0; i < depth; ++i) s += (i % 2 ? "[" : "{\"a\":");
  s += leaf;
  for (int i = depth - 1; i >= 0; --i) s += (i % 2 ? "]" : "}");
  return s;
}

struct Probe {
  std::string name;
  std::string bytes;
  int status;
  std::string field = "";  // the field the problem names ("" = no check)
};

class HostileClient : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = flutterlab::testing::make_temp_dir("hostile");
    server_ = std::make_unique<ServerProcess>(
        FLUTTERLAB_EXECUTABLE,
        std::vector<std::string>{"serve", "--port", "0", "--data", dir_.string(), "--no-web",
                                 "--header-timeout", "1", "--body-timeout", "1"});
  }
  void TearDown() override {
    if (tried_ > 0) std::cout << tried_ << " probes, each followed by a health check\n";
    server_.reset();
    std::filesystem::remove_all(dir_);
  }

  /// The jobs the store holds, from /v1/health (which must answer).
  long long jobs_held() {
    const Answer h = raw(server_->port(), request("GET", "/v1/health"), 5);
    EXPECT_EQ(h.status, 200) << "health stopped answering";
    if (h.status != 200 || !h.problem.is_object()) return -1;
    long long n = 0;
    for (const auto& [state, count] : h.problem["jobs"].items()) n += count.get<long long>();
    return n;
  }

  /// Each probe: its status, its field, nothing queued, the server alive and answering health.
  void run(const std::vector<Probe>& probes) {
    const long long before = jobs_held();
    for (const Probe& p : probes) {
      const Answer a = raw(server_->port(), p.bytes);
      ++tried_;
      EXPECT_EQ(a.status, p.status) << p.name << ": " << a.head.substr(0, 200) << " "
                                    << a.body.substr(0, 300);
      if (!p.field.empty() && a.problem.is_object()) {
        EXPECT_EQ(a.problem.value("field", std::string("?")), p.field)
            << p.name << ": " << a.body.substr(0, 300);
      }
      if (a.status >= 400) {
        EXPECT_TRUE(a.problem.is_object()) << p.name << " answered no problem document";
      }
      ASSERT_TRUE(server_->alive()) << p.name << " ended the server";
      EXPECT_EQ(jobs_held(), before) << p.name << " queued something";
    }
  }

  std::filesystem::path dir_;
  std::unique_ptr<ServerProcess> server_;
  int tried_ = 0;
};

const std::string fig4 = R"({"preset": "fig4", "overrides": {"flow.aero_model": "theodorsen"}})";

/// A job that runs for a while: an Euler steady run on the fine mesh that cannot reach its drop.
long long submit_long_job(int port) {
  httplib::Client c("127.0.0.1", port);
  c.set_keep_alive(false);
  const auto sub = c.Post(
      "/v1/jobs",
      R"({"kind": "steady", "mesh": {"preset": "fine"}, "numerics": {"residual_drop_orders": 15, "max_iterations": 8000}, "flow": {"mach": 0.8}})",
      "application/json");
  EXPECT_TRUE(sub && sub->status == 202) << (sub ? sub->body : "no answer");
  return sub && sub->status == 202 ? json::parse(sub->body)["id"].get<long long>() : -1;
}

/// Opens `n` event streams on job `id`; returns the connections that got 200 and counts the 429s.
std::vector<int> open_streams(int port, long long id, int n, int& refused) {
  const std::string stream = request("GET", "/v1/jobs/" + std::to_string(id) + "/events");
  std::vector<int> open;
  for (int i = 0; i < n; ++i) {
    const int fd = connect_to(port);
    ::send(fd, stream.data(), stream.size(), MSG_NOSIGNAL);
    // A stream answers 200 with chunks and stays open; past the cap, 429 with Retry-After.
    std::string head;
    char buf[4096];
    const auto end = Clock::now() + std::chrono::seconds(5);
    while (head.find("\r\n\r\n") == std::string::npos && Clock::now() < end) {
      pollfd p{fd, POLLIN, 0};
      if (::poll(&p, 1, 100) > 0) {
        const ssize_t got = ::recv(fd, buf, sizeof buf, 0);
        if (got <= 0) break;
        head.append(buf, static_cast<std::size_t>(got));
      }
    }
    if (head.rfind("HTTP/1.1 200", 0) == 0) {
      open.push_back(fd);
    } else {
      EXPECT_EQ(head.substr(0, 12), "HTTP/1.1 429") << head.substr(0, 200);
      EXPECT_NE(head.find("Retry-After"), std::string::npos);
      ++refused;
      ::close(fd);
    }
  }
  return open;
}

}  // namespace

TEST_F(HostileClient, PathsAndParametersThatAreNotUtf8AreAnsweredNotFatal) {
  std::vector<Probe> probes;
  for (const char* path : {"/%ff", "/%fe%ff", "/v1/%ff", "/v1/jobs/%ff", "/v1/jobs/1/%c3", "/%c3%28",
                           "/%ed%a0%80", "/v1/%00", "/v1/jobs/%f0%28%8c%bc/result", "/\xff\xfe"})
    probes.push_back({std::string("GET ") + path, request("GET", path), 404});
  probes.push_back({"POST scaling %ff", request("POST", "/v1/scaling/%ff", "{}"), 404});
  probes.push_back({"state=%ff", request("GET", "/v1/jobs?state=%ff"), 400, "state"});
  probes.push_back({"limit=%ff", request("GET", "/v1/jobs?limit=%ff"), 400, "limit"});
  probes.push_back({"before=%c3", request("GET", "/v1/jobs?before=%c3"), 400, "before"});
  probes.push_back({"table=%ff", request("GET", "/v1/jobs/1/result?table=%ff"), 404, "id"});
  run(probes);
}

TEST_F(HostileClient, DocumentsThatAreNotWellFormedAre400NamingWhere) {
  std::vector<Probe> probes;
  for (const char* route : {"/v1/jobs", "/v1/run", "/v1/scaling/ratios", "/v1/scaling/atmosphere"}) {
    probes.push_back({std::string(route) + " 1e5 levels", request("POST", route, nested(100000)), 400});
    probes.push_back({std::string(route) + " 65 levels", request("POST", route, nested(65)), 400});
    probes.push_back({std::string(route) + " NUL and more",
                      request("POST", route, std::string("{}\0{\"kind\":1}", 12)), 400});
    probes.push_back({std::string(route) + " two documents", request("POST", route, "{} {}"), 400});
    probes.push_back({std::string(route) + " truncated", request("POST", route, R"({"kind": "ste)"), 400});
  }
  probes.push_back({"preset twice", request("POST", "/v1/jobs", R"({"preset": "fig3", "preset": "fig4"})"),
                    400, "preset"});
  probes.push_back({"mach twice",
                    request("POST", "/v1/run", R"({"kind": "flutter", "flow": {"mach": 0.3, "mach": 0.8}})"),
                    400, "flow.mach"});
  probes.push_back({"ratio twice",
                    request("POST", "/v1/scaling/ratios", R"({"length_ratio": 0.2, "length_ratio": 0.5})"),
                    400, "length_ratio"});
  probes.push_back({"mach 1e400",
                    request("POST", "/v1/jobs", R"({"kind": "steady", "flow": {"mach": 1e400}})"), 400,
                    "flow.mach"});
  probes.push_back({"ubar -1e309",
                    request("POST", "/v1/run", R"({"kind": "flutter", "speed": {"ubar": -1e309}})"), 400,
                    "speed.ubar"});
  probes.push_back({"ratio 1e999", request("POST", "/v1/scaling/ratios", R"({"length_ratio": 1e999})"), 400,
                    "length_ratio"});
  probes.push_back(
      {"sweep 2e308",
       request("POST", "/v1/jobs", R"({"kind": "flutter_sweep", "sweep": {"mach": [0.5, 2e308]}})"), 400,
       "sweep.mach[1]"});
  probes.push_back({"invalid UTF-8 in a string", request("POST", "/v1/jobs", "{\"kind\": \"\xff\"}"), 400});
  run(probes);
}

TEST_F(HostileClient, CasesThatOnlyFailedInTheWorkerAre422AtAdmission) {
  std::vector<Probe> probes;
  for (const std::string route : {"/v1/jobs", "/v1/run"}) {
    const std::string kind = route == "/v1/run" ? "response" : "steady";
    const std::string aero = route == "/v1/run" ? R"(, "flow": {"aero_model": "theodorsen"})" : "";
    for (const auto& [mesh, field] :
         std::vector<std::pair<std::string, std::string>>{{R"({"ni": 3})", "mesh.ni"},
                                                          {R"({"ni": 15})", "mesh.ni"},
                                                          {R"({"ni": 65})", "mesh.ni"},
                                                          {R"({"nj": 2})", "mesh.nj"},
                                                          {R"({"preset": "coarse", "nj": 3})", "mesh.nj"}})
      probes.push_back({route + " mesh " + mesh,
                        request("POST", route, R"({"kind": ")" + kind + R"(", "mesh": )" + mesh + aero + "}"),
                        422, field});
    // A mass matrix that is not positive definite: r_alpha^2 < x_alpha^2.
    probes.push_back(
        {route + " mass matrix",
         request("POST", route,
                 R"({"kind": "response", "structure": {"x_alpha": 0.6, "r_alpha": 0.5})" + aero + "}"),
         422});
  }
  probes.push_back({"unknown field",
                    request("POST", "/v1/jobs", R"({"kind": "steady", "flow": {"mahc": 0.8}})"), 422,
                    "flow.mahc"});
  // Past the work budget: 400 Euler map points x 5 seeds on the paper mesh (about 2e12 node updates).
  probes.push_back({"work budget",
                    request("POST", "/v1/jobs", R"({"preset": "fig4", "overrides": {"kind": "suppression_map",
                      "map.aero_model": "euler", "map.beta_max_deg": [1,1.5,2,2.5,3,3.5,4,4.5,5,5.5,6,6.5,7,7.5,8,8.5,9,9.5,10,10.5],
                      "map.sample_period_tau": [1,1.1,1.2,1.3,1.4,1.5,1.6,1.7,1.8,1.9,2,2.1,2.2,2.3,2.4,2.5,2.6,2.7,2.8,2.9],
                      "map.seeds": 5}})"),
                    422});
  probes.push_back({"altitudes 10^5",
                    request("POST", "/v1/scaling/atmosphere",
                            [] {
                              std::string a = R"({"altitude_m": [)";
                              for (int i = 0; i < 100000; ++i)
                                a.append(i ? "," : "").append(std::to_string(i % 20000));
                              return a + "]}";
                            }()),
                    422, "altitude_m"});
  run(probes);
  const auto budget_probe =
      std::find_if(probes.begin(), probes.end(), [](const Probe& p) { return p.name == "work budget"; });
  const Answer budget = raw(server_->port(), budget_probe->bytes);
  EXPECT_NE(budget.problem.value("message", "").find("node updates"), std::string::npos)
      << budget.body.substr(0, 400);
  EXPECT_EQ(budget.problem.value("field", "").rfind("", 0), 0u);
  bool names_seeds = false;
  for (const json& e : budget.problem["errors"]) names_seeds |= e["field"] == "map.seeds";
  EXPECT_TRUE(names_seeds) << budget.body.substr(0, 600);
}

TEST_F(HostileClient, CrossSiteAndRebindingRequestsAreRefused) {
  std::vector<Probe> probes;
  probes.push_back({"form cancel",
                    request("POST", "/v1/jobs/1/cancel", "a=b", "", "application/x-www-form-urlencoded"), 415,
                    "Content-Type"});
  probes.push_back({"text/plain cancel", request("POST", "/v1/jobs/1/cancel", "{}", "", "text/plain"), 415,
                    "Content-Type"});
  probes.push_back({"no type submit", request("POST", "/v1/jobs", fig4, "", ""), 415, "Content-Type"});
  probes.push_back({"foreign origin cancel",
                    request("POST", "/v1/jobs/1/cancel", "{}", "Origin: http://evil.example\r\n"), 403,
                    "Origin"});
  probes.push_back(
      {"null origin submit", request("POST", "/v1/jobs", fig4, "Origin: null\r\n"), 403, "Origin"});
  probes.push_back({"origin on another port",
                    request("POST", "/v1/jobs", fig4, "Origin: http://127.0.0.1:1\r\n"), 403, "Origin"});
  for (const char* host :
       {"evil.example", "evil.example:8080", "127.0.0.1.evil.example", "localhost.evil", "[::2]"}) {
    std::string r = request("GET", "/v1/health");
    r.replace(r.find("Host: 127.0.0.1"), 15, std::string("Host: ") + host);
    probes.push_back({std::string("Host ") + host, r, 421, "Host"});
  }
  std::string no_host = "GET /v1/health HTTP/1.1\r\nConnection: close\r\n\r\n";
  probes.push_back({"no Host", no_host, 400, "Host"});
  run(probes);
  // The same origin and the loopback names are served.
  for (const char* host : {"localhost", "127.0.0.1", "[::1]:8080", "LOCALHOST:1"}) {
    std::string r = request("GET", "/v1/health");
    r.replace(r.find("Host: 127.0.0.1"), 15, std::string("Host: ") + host);
    EXPECT_EQ(raw(server_->port(), r).status, 200) << host;
  }
  const std::string origin = "Origin: http://127.0.0.1\r\n";
  EXPECT_EQ(raw(server_->port(), request("POST", "/v1/jobs/1/cancel", "{}", origin)).status, 404);
}

TEST_F(HostileClient, OversizedRequestsAreRefusedBeforeTheyAreRead) {
  std::vector<Probe> probes;
  probes.push_back({"1 GiB announced",
                    "POST /v1/jobs HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: "
                    "application/json\r\nContent-Length: 1073741824\r\n\r\n{",
                    413, "Content-Length"});
  probes.push_back({"1 GiB announced, 100-continue",
                    "POST /v1/jobs HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\nExpect: "
                    "100-continue\r\n"
                    "Content-Length: 1073741824\r\n\r\n",
                    413});
  probes.push_back({"Content-Length not a number",
                    "POST /v1/jobs HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: "
                    "application/json\r\nContent-Length: 1e9\r\n\r\n",
                    400, "Content-Length"});
  std::string over(1 << 20, ' ');
  over += "{}";
  probes.push_back({"1 MiB + 2", request("POST", "/v1/jobs", over), 413, "Content-Length"});
  std::string chunked =
      "POST /v1/jobs HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\nTransfer-Encoding: "
      "chunked\r\n\r\n";
  const std::string chunk(64 * 1024, ' ');
  char size[32];
  std::snprintf(size, sizeof size, "%zx\r\n", chunk.size());
  for (int i = 0; i < 48; ++i) chunked += size + chunk + "\r\n";  // 3 MiB
  chunked += "0\r\n\r\n";
  probes.push_back({"3 MiB chunked", chunked, 413});
  std::string many = "GET /v1/health HTTP/1.1\r\nHost: 127.0.0.1\r\n";
  for (int i = 0; i < 200; ++i) many += "X-H" + std::to_string(i) + ": v\r\n";
  probes.push_back({"200 headers", many + "\r\n", 431});
  probes.push_back(
      {"one 16 KiB header",
       "GET /v1/health HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Big: " + std::string(16384, 'a') + "\r\n\r\n", 431});
  std::string huge_headers = "GET /v1/health HTTP/1.1\r\nHost: 127.0.0.1\r\n";
  for (int i = 0; i < 80; ++i)
    huge_headers += "X-" + std::to_string(i) + ": " + std::string(1000, 'b') + "\r\n";
  probes.push_back({"80 KiB of headers", huge_headers + "\r\n", 431});
  probes.push_back({"9 KiB request line", request("GET", "/v1/jobs?x=" + std::string(9000, 'a')), 414});
  probes.push_back({"garbage request line", "\x16\x03\x01\x02\x00\x01\x00\x01\xfc\x03\x03\r\n\r\n", 400});
  probes.push_back({"HTTP/2 preface", "PRI * HTTP/2.0\r\n\r\nSM\r\n\r\n", 400});
  probes.push_back({"header line of control bytes",
                    "GET /v1/health HTTP/1.1\r\nHost: 127.0.0.1\r\n\x01\x02: \x7f\r\n\r\n", 200});
  probes.push_back({"empty request", "\r\n\r\n", 400});
  probes.push_back({"unknown method", "BREW /v1/health HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n", 400});
  run(probes);
  const auto start = Clock::now();
  raw(server_->port(), probes[0].bytes);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 1.0)
      << "a 413 must not wait for the body";
}

TEST_F(HostileClient, SlowClientsAreClosedAndCannotStarveHealth) {
  // Every cap at once: the 8 event streams open on a running job, and 40 connections of which
  // half send nothing and half send their headers a byte every 100 ms.
  const long long job = submit_long_job(server_->port());
  int refused = 0;
  std::vector<int> streams = open_streams(server_->port(), job, 9, refused);
  EXPECT_EQ(streams.size(), 8u);
  EXPECT_EQ(refused, 1);
  std::vector<int> idle, slow;
  for (int i = 0; i < 20; ++i) idle.push_back(connect_to(server_->port()));
  for (int i = 0; i < 20; ++i) slow.push_back(connect_to(server_->port()));
  const std::string line = "GET /v1/health HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: ";
  std::vector<double> health_ms;
  const auto start = Clock::now();
  std::size_t at = 0;
  while (Clock::now() - start < std::chrono::milliseconds(3000)) {
    for (int fd : slow) ::send(fd, line.data() + (at % line.size()), 1, MSG_NOSIGNAL);
    ++at;
    const Answer h = raw(server_->port(), request("GET", "/v1/health"), 5);
    EXPECT_EQ(h.status, 200);
    health_ms.push_back(h.seconds * 1000);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  // By now (header timeout 1 s) every slow connection was closed by the server.
  int closed = 0;
  for (int fd : slow) {
    char byte;
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 500) > 0 && ::recv(fd, &byte, 1, MSG_DONTWAIT) <= 0) ++closed;
  }
  for (int fd : idle) ::close(fd);
  for (int fd : slow) ::close(fd);
  for (int fd : streams) ::close(fd);
  httplib::Client("127.0.0.1", server_->port())
      .Post(("/v1/jobs/" + std::to_string(job) + "/cancel").c_str(), "{}", "application/json");
  EXPECT_EQ(closed, 20);
  std::sort(health_ms.begin(), health_ms.end());
  const double p99 = health_ms[static_cast<std::size_t>(0.99 * static_cast<double>(health_ms.size() - 1))];
  std::cout << "health under 40 slow connections and 8 event streams: " << health_ms.size()
            << " requests, median " << health_ms[health_ms.size() / 2] << " ms, p99 " << p99 << " ms\n";
  EXPECT_LT(p99, 1000.0);
  EXPECT_TRUE(server_->alive());
}

TEST_F(HostileClient, TheEventStreamCapHoldsAndHealthAnswersWhileItIsReached) {
  const long long id = submit_long_job(server_->port());
  ASSERT_GT(id, 0);
  auto c = httplib::Client("127.0.0.1", server_->port());
  int refused = 0;
  std::vector<int> open = open_streams(server_->port(), id, 40, refused);
  EXPECT_EQ(open.size(), 8u);
  EXPECT_EQ(refused, 32);
  std::vector<double> health_ms;
  for (int i = 0; i < 50; ++i) {
    const Answer h = raw(server_->port(), request("GET", "/v1/health"), 5);
    EXPECT_EQ(h.status, 200);
    if (i == 0) {
      EXPECT_EQ(h.problem["connections"]["event_streams"], 8) << h.body;
    }
    health_ms.push_back(h.seconds * 1000);
  }
  std::sort(health_ms.begin(), health_ms.end());
  std::cout << "health with 8 streams open: median " << health_ms[25] << " ms, p99 " << health_ms[49]
            << " ms\n";
  EXPECT_LT(health_ms[49], 1000.0);
  for (int fd : open) ::close(fd);
  c.Post(("/v1/jobs/" + std::to_string(id) + "/cancel").c_str(), "{}", "application/json");
  // Closed streams give their slots back.
  const auto end = Clock::now() + std::chrono::seconds(5);
  json h;
  do {
    h = raw(server_->port(), request("GET", "/v1/health")).problem;
  } while (h["connections"]["event_streams"] != 0 && Clock::now() < end);
  EXPECT_EQ(h["connections"]["event_streams"], 0);
}

namespace {
long rss_kb(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.substr(6).c_str());
  return 0;
}
}  // namespace

TEST_F(HostileClient, LargeAnswersStayBoundedAndTheMemoryWithThem) {
  const long before_kb = rss_kb(server_->pid());
  // The largest answers a request may ask for: 1,000 altitudes; past that, 422 before any work.
  std::string alts = R"({"altitude_m": [)";
  for (int i = 0; i < 1000; ++i) alts.append(i ? "," : "").append(std::to_string(i * 20));
  alts += "]}";
  for (int i = 0; i < 10; ++i) {
    const Answer a = raw(server_->port(), request("POST", "/v1/scaling/atmosphere", alts));
    EXPECT_EQ(a.status, 200) << a.body.substr(0, 200);
    EXPECT_LT(a.body.size(), 2u << 20);
  }
  std::string too_many = R"({"altitude_m": [)";
  for (int i = 0; i < 100000; ++i) too_many.append(i ? "," : "").append(std::to_string(i % 20000));
  too_many += "]}";
  for (int i = 0; i < 5; ++i)
    EXPECT_EQ(raw(server_->port(), request("POST", "/v1/scaling/atmosphere", too_many)).status, 422);
  const long after_kb = rss_kb(server_->pid());
  std::cout << "RSS before the large-answer probes " << before_kb / 1024 << " MB, after " << after_kb / 1024
            << " MB\n";
  EXPECT_LT(after_kb, 64 * 1024);  // measured 18 MB (10 MB at start); 550 MB before the bounds and the trim
}

TEST_F(HostileClient, ARunThatBlowsUpFailsOrStopsWithFiniteNumbersNeverSucceedsWithNulls) {
  // forgetting_factor 0.5 made fig4 (Theodorsen) 'succeed' with alpha 11,431 deg and null power.
  auto c = httplib::Client("127.0.0.1", server_->port());
  c.set_read_timeout(30, 0);
  const auto r = c.Post(
      "/v1/run",
      R"({"preset": "fig4", "overrides": {"flow.aero_model": "theodorsen", "controller.forgetting_factor": 0.5}})",
      "application/json");
  ASSERT_TRUE(r);
  if (r->status == 200) {
    const json doc = json::parse(r->body);
    // Every number of the histories is a number; the loop stopped at its stop angle, saying so.
    for (const auto& [name, column] : doc["history"].items())
      for (const json& x : column) ASSERT_TRUE(x.is_number()) << name << " has " << x.dump();
    double peak = 0;
    for (const json& x : doc["history"]["alpha_deg"]) peak = std::max(peak, std::abs(x.get<double>()));
    EXPECT_LT(peak, 30.0) << "a closed loop stops at its stop angle";
    EXPECT_EQ(doc["summary"]["suppressed"], false);
    const bool stopped = doc["summary"].value("stopped_by_amplitude", false) ||
                         doc["summary"].value("stopped_by_divergence", false);
    EXPECT_TRUE(stopped) << doc["summary"].dump();
  } else {
    EXPECT_EQ(r->status, 422) << r->body;
  }
}
