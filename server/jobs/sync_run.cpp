#include "server/jobs/sync_run.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <thread>

#include "engine/core/errors.hpp"
#include "server/jobs/child_process.hpp"
#include "server/json/case_json.hpp"

namespace flutterlab::jobs {
using nlohmann::json;

namespace {
using Clock = std::chrono::steady_clock;

// A frame on a pipe: its length as 8 bytes in host order, then its bytes.
std::string frame(const std::string& payload) {
  const std::uint64_t n = payload.size();
  std::string f(reinterpret_cast<const char*>(&n), sizeof n);
  return f + payload;
}

enum class Wait { done, ended, timed_out };

/// Waits for `fd` to be ready for `events` until `deadline`.
Wait wait_ready(int fd, short events, Clock::time_point deadline) {
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) return Wait::timed_out;
    pollfd p{fd, events, 0};
    const int r = ::poll(&p, 1, static_cast<int>(std::min<long long>(left, 1000)));
    if (r < 0 && errno != EINTR) return Wait::ended;
    if (r > 0) return (p.revents & events) ? Wait::done : Wait::ended;  // POLLHUP/POLLERR alone: gone
  }
}

/// The whole of `bytes` down `fd` by `deadline` (on a blocking `fd` the write itself waits).
Wait send_until(int fd, const std::string& bytes, Clock::time_point deadline) {
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t w = ::write(fd, bytes.data() + sent, bytes.size() - sent);
    if (w > 0) {
      sent += static_cast<std::size_t>(w);
      continue;
    }
    if (w < 0 && errno != EAGAIN && errno != EINTR) return Wait::ended;
    if (const Wait r = wait_ready(fd, POLLOUT, deadline); r != Wait::done) return r;
  }
  return Wait::done;
}

/// Exactly `n` bytes from `fd` by `deadline` (on a blocking `fd` the read itself waits).
Wait receive_until(int fd, char* data, std::size_t n, Clock::time_point deadline) {
  while (n > 0) {
    const ssize_t r = ::read(fd, data, n);
    if (r > 0) {
      data += r;
      n -= static_cast<std::size_t>(r);
      continue;
    }
    if (r == 0 || (errno != EAGAIN && errno != EINTR)) return Wait::ended;
    if (const Wait w = wait_ready(fd, POLLIN, deadline); w != Wait::done) return w;
  }
  return Wait::done;
}

/// One frame from `fd` by `deadline` (the child's blocking side passes no_deadline).
Wait receive_frame(int fd, std::string& payload, Clock::time_point deadline) {
  std::uint64_t n = 0;
  Wait w = receive_until(fd, reinterpret_cast<char*>(&n), sizeof n, deadline);
  if (w == Wait::done && (n == 0 || n > (std::uint64_t{1} << 34))) return Wait::ended;  // not one of ours
  if (w != Wait::done) return w;
  payload.resize(n);
  return receive_until(fd, payload.data(), n, deadline);
}

constexpr Clock::time_point no_deadline = Clock::time_point::max();

/// The answer of a worker process: 'R' and the result document, or 'E' and the error as JSON.
std::string error_answer(const json& e) { return "E" + e.dump(); }

[[noreturn]] void rethrow_answer(const std::string& answer) {
  const json e = json::parse(answer.substr(1));
  const std::string kind = e.value("kind", "");
  if (kind == "input") {
    std::vector<InputError> errors;
    for (const json& x : e.at("errors")) errors.push_back({x.value("field", ""), x.value("message", "")});
    throw InvalidInput(std::move(errors));
  }
  if (kind == "diverged") throw DivergenceError(e.value("message", ""));
  throw std::runtime_error("the synchronous run's worker process: " + e.value("message", ""));
}
}  // namespace

InvalidInput sync_run_too_long(double wall_seconds) {
  return InvalidInput("timeline.tbar_end", "the run took longer than the synchronous limit of " +
                                               std::to_string(static_cast<int>(std::lround(wall_seconds))) +
                                               " s; submit it to POST /v1/jobs");
}

std::string run_sync_here(const JobRunner& runner, const simulation::ValidatedCase& c, double wall_seconds) {
  std::atomic<bool> cancel{false};
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(wall_seconds));
  RunControl control;
  control.cancel = &cancel;
  control.on_progress = [&](const Progress&) {
    if (Clock::now() > deadline) cancel = true;
  };
  try {
    return run_to_result_text(runner, c, control);
  } catch (const Cancelled&) {
    throw sync_run_too_long(wall_seconds);
  }
}

ProcessSyncRunner::ProcessSyncRunner(std::vector<std::string> worker_command, double grace_seconds)
    : command_(std::move(worker_command)), grace_seconds_(grace_seconds) {
  ::signal(SIGPIPE, SIG_IGN);  // a write to a worker that died must not end the server (EPIPE instead)
}

ProcessSyncRunner::~ProcessSyncRunner() {
  std::lock_guard lock(mutex_);
  for (Child& c : idle_) end(c, false);  // the end of its request pipe stops it
  idle_.clear();
}

ProcessSyncRunner::Child ProcessSyncRunner::take() {
  {
    std::lock_guard lock(mutex_);
    while (!idle_.empty()) {
      Child c = idle_.back();
      idle_.pop_back();
      int status = 0;
      if (::waitpid(static_cast<pid_t>(c.pid), &status, WNOHANG) == 0) return c;
      c.pid = -1;  // ended while idle (reaped just now)
      end(c, false);
    }
  }
  int request[2], answer[2];
  if (::pipe2(request, O_CLOEXEC) != 0)
    throw SyncRunFault(std::string("could not be started: ") + std::strerror(errno));
  if (::pipe2(answer, O_CLOEXEC) != 0) {
    const int e = errno;
    ::close(request[0]);
    ::close(request[1]);
    throw SyncRunFault(std::string("could not be started: ") + std::strerror(e));
  }
  const long pid = start_child(command_, {request[0], answer[1]});
  const int fork_error = errno;
  ::close(request[0]);
  ::close(answer[1]);
  Child c{pid, request[1], answer[0]};
  if (pid < 0) {
    end(c, false);
    throw SyncRunFault(std::string("could not be started: ") + std::strerror(fork_error));
  }
  ::fcntl(c.to, F_SETFL, O_NONBLOCK);
  ::fcntl(c.from, F_SETFL, O_NONBLOCK);
  return c;
}

int ProcessSyncRunner::end(Child& c, bool kill_first) {
  if (c.to >= 0) ::close(c.to);  // its request pipe's end: an idle worker stops
  if (c.from >= 0) ::close(c.from);
  c.to = c.from = -1;
  if (c.pid <= 0) return 0;
  if (kill_first) ::kill(static_cast<pid_t>(c.pid), SIGKILL);
  // A worker whose pipe ended exits at once; one that does not within 2 s is killed.
  const auto until = Clock::now() + std::chrono::seconds(2);
  int status = 0;
  while (::waitpid(static_cast<pid_t>(c.pid), &status, WNOHANG) == 0) {
    if (Clock::now() > until) {
      ::kill(static_cast<pid_t>(c.pid), SIGKILL);
      ::waitpid(static_cast<pid_t>(c.pid), &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  c.pid = -1;
  return status;
}

std::string ProcessSyncRunner::run(const simulation::ValidatedCase& c, double wall_seconds) {
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(wall_seconds + grace_seconds_));
  char wall[32];
  std::snprintf(wall, sizeof wall, "%.17g\n", wall_seconds);
  const std::string request = frame(wall + server::canonical_case_text(*c));
  for (int attempt = 1;; ++attempt) {
    Child child = take();
    Wait w = send_until(child.to, request, deadline);
    if (w == Wait::ended && attempt == 1) {  // an idle process that had just ended: another takes it
      end(child, false);
      continue;
    }
    std::string answer;
    if (w == Wait::done) w = receive_frame(child.from, answer, deadline);
    if (w == Wait::timed_out) {  // a run that does not stop at its bound
      end(child, true);
      throw sync_run_too_long(wall_seconds);
    }
    if (w == Wait::ended) throw SyncRunFault(describe_exit(end(child, false)));
    {
      std::lock_guard lock(mutex_);
      idle_.push_back(child);
    }
    if (answer[0] == 'R') return answer.substr(1);
    rethrow_answer(answer);
  }
}

std::vector<long> ProcessSyncRunner::idle_pids() const {
  std::lock_guard lock(mutex_);
  std::vector<long> pids;
  for (const Child& c : idle_) pids.push_back(c.pid);
  return pids;
}

int sync_worker_main(int in, int out, const JobRunner& runner) {
  // serve_main blocked the stop signals for a watcher thread this process does not have: the
  // server's SIGTERM (or PR_SET_PDEATHSIG's) is to end it.
  sigset_t stops;
  sigemptyset(&stops);
  sigaddset(&stops, SIGTERM);
  sigaddset(&stops, SIGINT);
  pthread_sigmask(SIG_UNBLOCK, &stops, nullptr);
  std::string request;
  while (receive_frame(in, request, no_deadline) == Wait::done) {
    std::string answer;
    try {
      const auto nl = request.find('\n');
      const double wall = std::stod(request.substr(0, nl));
      const simulation::ValidatedCase c = server::case_from_json(json::parse(request.substr(nl + 1)));
      const std::string result = run_sync_here(runner, c, wall);
      answer.reserve(result.size() + 1);
      answer.push_back('R');
      answer.append(result);
    } catch (const InvalidInput& e) {
      json errors = json::array();
      for (const InputError& x : e.errors()) errors.push_back({{"field", x.field}, {"message", x.message}});
      answer = error_answer({{"kind", "input"}, {"errors", errors}});
    } catch (const DivergenceError& e) {
      answer = error_answer({{"kind", "diverged"}, {"message", e.what()}});
    } catch (const std::exception& e) {
      answer = error_answer({{"kind", "internal"}, {"message", e.what()}});
    }
    if (send_until(out, frame(answer), no_deadline) != Wait::done) return 0;
  }
  return 0;  // the server closed the pipe, or is gone
}

}  // namespace flutterlab::jobs
