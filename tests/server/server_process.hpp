#pragma once
// A server binary as a child process (flutterlab serve, or the test server with the fake engine):
// started with its arguments, its port read from the first line it prints, stopped with SIGTERM or
// killed with SIGKILL. Used by the crash-recovery, hostile-client and fault-injection tests.
#include <fcntl.h>
#include <httplib.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace flutterlab::testing {

/// The pids whose parent is `parent` and that have not exited (a server's worker processes).
inline std::set<pid_t> children_of(pid_t parent) {
  std::set<pid_t> pids;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(e.path() / "stat");
    const std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    const auto close = text.rfind(')');  // "pid (comm) state ppid ..."
    if (close == std::string::npos) continue;
    char state = 0;
    long ppid = 0;
    if (std::sscanf(text.c_str() + close + 1, " %c %ld", &state, &ppid) == 2 && ppid == parent &&
        state != 'Z')
      pids.insert(static_cast<pid_t>(std::stol(name)));
  }
  return pids;
}

/// True while `pid` exists and has not exited.
inline bool process_exists(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  const std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const auto close = text.rfind(')');
  return close != std::string::npos && text.size() > close + 2 && text[close + 2] != 'Z';
}

/// A server child process; reads the port from its first line on stdout.
class ServerProcess {
 public:
  ServerProcess(const std::string& binary, std::vector<std::string> args, const std::string& step_ms = "20") {
    int out[2];
    if (pipe(out) != 0) throw std::runtime_error("pipe");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, out[0]);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
    std::vector<std::string> env_strings;
    for (char** e = environ; *e; ++e) env_strings.emplace_back(*e);
    env_strings.push_back("FLUTTERLAB_FAKE_STEP_MS=" + step_ms);
    std::vector<char*> envp;
    for (auto& s : env_strings) envp.push_back(s.data());
    envp.push_back(nullptr);
    args.insert(args.begin(), binary);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, binary.c_str(), &actions, nullptr, argv.data(), envp.data()) != 0)
      throw std::runtime_error("cannot start " + binary);
    posix_spawn_file_actions_destroy(&actions);
    close(out[1]);
    FILE* f = fdopen(out[0], "r");
    char line[512] = {};
    if (!std::fgets(line, sizeof line, f)) throw std::runtime_error("the server printed nothing");
    std::fclose(f);
    port_ = nlohmann::json::parse(line).at("port");
  }
  ~ServerProcess() {
    if (pid_ > 0) kill_hard();
  }
  int port() const { return port_; }
  pid_t pid() const { return pid_; }
  /// True while the process has not exited.
  bool alive() const { return pid_ > 0 && waitpid(pid_, nullptr, WNOHANG) == 0; }
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", port_);
    c.set_keep_alive(false);
    c.set_read_timeout(10, 0);
    return c;
  }
  /// SIGKILL, and then until its worker processes (which its death stops) have exited too, so
  /// that nothing writes in its data folder any more (10 s at most).
  void kill_hard() {
    const std::set<pid_t> workers = children_of(pid_);
    ::kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    for (pid_t w : workers)
      while (process_exists(w) && std::chrono::steady_clock::now() < end)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  /// SIGTERM; returns the exit status (or -1 when it did not exit normally).
  int terminate() {
    ::kill(pid_, SIGTERM);
    int status = 0;
    for (int i = 0; i < 1500; ++i) {  // 15 s at most, then SIGKILL: a hung stop fails, never hangs
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    kill_hard();
    return -1;
  }

 private:
  pid_t pid_ = -1;
  int port_ = 0;
};

}  // namespace flutterlab::testing
