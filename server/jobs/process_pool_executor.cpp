#include "server/jobs/process_pool_executor.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <iostream>

#include "server/jobs/child_process.hpp"

namespace flutterlab::jobs {

namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

ProcessPoolExecutor::ProcessPoolExecutor(ExecutorContext context, int workers,
                                         std::vector<std::string> worker_command, double cancel_grace_seconds)
    : ctx_(std::move(context)),
      command_(std::move(worker_command)),
      children_(static_cast<std::size_t>(std::max(1, workers))),
      cancel_grace_seconds_(cancel_grace_seconds) {}

ProcessPoolExecutor::~ProcessPoolExecutor() { stop(); }

void ProcessPoolExecutor::start() {
  std::lock_guard lock(mutex_);
  if (started_) return;
  started_ = true;
  stopping_ = false;
  // A byte down the wake pipe of a child that has just died must not end the server (EPIPE instead).
  ::signal(SIGPIPE, SIG_IGN);
  const int recovered = ctx_.store->recover(owner_is_alive);
  if (recovered > 0) std::cerr << "flutterlab: requeued " << recovered << " job(s) of a previous run\n";
  for (Child& c : children_) spawn(c);
  monitor_ = std::thread([this] { monitor_loop(); });
}

void ProcessPoolExecutor::spawn(Child& c) {
  int wake[2];
  if (::pipe2(wake, O_CLOEXEC) != 0) {
    std::cerr << "flutterlab: cannot start a worker process: " << std::strerror(errno) << "\n";
    c.restart_at = Clock::now() + std::chrono::seconds(1);
    return;
  }
  ::fcntl(wake[1], F_SETFL, O_NONBLOCK);  // a child that does not read never blocks the server
  c.pid = start_child(command_, {wake[0]});
  const int fork_error = errno;
  ::close(wake[0]);
  c.wake_fd = wake[1];
  c.started = Clock::now();
  if (c.pid < 0) {
    std::cerr << "flutterlab: cannot start a worker process: " << std::strerror(fork_error) << "\n";
    c.restart_at = Clock::now() + std::chrono::seconds(1);
    close_wake(c);
  }
}

void ProcessPoolExecutor::reap(Child& c, int wait_status) {
  const std::string how = describe_exit(wait_status);
  int recovered = 0;
  try {
    recovered = ctx_.store->recover_lost_owner(process_owner_prefix(c.pid), how);
  } catch (const std::exception& e) {  // its lease runs out instead, and recover() takes the job
    std::cerr << "flutterlab: worker process " << c.pid << ": its jobs not recovered: " << e.what() << "\n";
  }
  std::cerr << "flutterlab: worker process " << c.pid << " " << how << " (" << recovered
            << " running job(s) recovered); starting another\n";
  ctx_.events->notify();
  // A child that ended without a job, soon after it started (a broken binary, an unreadable
  // store), is not restarted in a tight loop: 0.25, 0.5, 1, ... 30 s after each such death. One
  // that a job's fault ended is replaced at once.
  const bool quick = recovered == 0 && Clock::now() - c.started < std::chrono::seconds(10);
  c.quick_deaths = quick ? c.quick_deaths + 1 : 0;
  const double delay = c.quick_deaths == 0 ? 0.0 : std::min(30.0, 0.25 * std::pow(2.0, c.quick_deaths - 1));
  c.restart_at =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(delay));
  c.pid = -1;
  close_wake(c);
}

void ProcessPoolExecutor::close_wake(Child& c) {
  if (c.wake_fd >= 0) ::close(c.wake_fd);
  c.wake_fd = -1;
}

void ProcessPoolExecutor::job_queued() {
  std::lock_guard lock(mutex_);
  for (const Child& c : children_)
    if (c.wake_fd >= 0 && ::write(c.wake_fd, "q", 1) < 0) {
      // full: the child has bytes to read already; gone: the monitor replaces it
    }
}

void ProcessPoolExecutor::monitor_loop() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    for (Child& c : children_) {
      if (c.pid > 0) {
        int status = 0;
        if (::waitpid(static_cast<pid_t>(c.pid), &status, WNOHANG) == c.pid) reap(c, status);
      }
      if (c.pid < 0 && Clock::now() >= c.restart_at) spawn(c);
    }
    if (Clock::now() >= next_cancel_check_) {
      next_cancel_check_ = Clock::now() + std::chrono::seconds(1);
      enforce_cancels();
    }
    wake_.wait_for(lock, std::chrono::milliseconds(100), [&] { return stopping_; });
  }
}

void ProcessPoolExecutor::enforce_cancels() {
  std::vector<std::pair<store::JobId, std::string>> asked;
  try {
    asked = ctx_.store->running_cancel_requested();
  } catch (const std::exception&) {
    return;  // the next check
  }
  std::map<store::JobId, Clock::time_point> still;
  for (const auto& [id, owner] : asked) {
    const auto seen = cancel_seen_.try_emplace(id, Clock::now()).first->second;
    still.emplace(id, seen);
    if (Clock::now() - seen < std::chrono::duration<double>(cancel_grace_seconds_)) continue;
    for (Child& c : children_)
      if (c.pid > 0 && owner.rfind(process_owner_prefix(c.pid), 0) == 0) {
        std::cerr << "flutterlab: job " << id << " was canceled " << std::lround(cancel_grace_seconds_)
                  << " s ago and worker process " << c.pid << " has not stopped it: killing the worker\n";
        ::kill(static_cast<pid_t>(c.pid), SIGKILL);  // reaped by the loop: the job ends canceled
      }
  }
  cancel_seen_ = std::move(still);
}

void ProcessPoolExecutor::stop() {
  std::lock_guard stop_lock(stop_mutex_);
  {
    std::lock_guard lock(mutex_);
    if (!started_) return;
    stopping_ = true;
  }
  wake_.notify_all();
  if (monitor_.joinable()) monitor_.join();
  std::lock_guard lock(mutex_);
  // SIGTERM: each child hands its running job back to the queue and exits; one that has not
  // within 30 s is killed, and its job recovered as a lost one.
  for (Child& c : children_)
    if (c.pid > 0) ::kill(static_cast<pid_t>(c.pid), SIGTERM);
  const auto deadline = Clock::now() + std::chrono::seconds(30);
  for (Child& c : children_) {
    while (c.pid > 0) {
      int status = 0;
      const pid_t r = ::waitpid(static_cast<pid_t>(c.pid), &status, WNOHANG);
      if (r == c.pid || r < 0) {
        if (r == c.pid && !(WIFEXITED(status) && WEXITSTATUS(status) == 0)) try {
            ctx_.store->recover_lost_owner(process_owner_prefix(c.pid), describe_exit(status) + " at a stop");
          } catch (const std::exception&) {  // recovered at the next start
          }
        c.pid = -1;
        close_wake(c);
        break;
      }
      if (Clock::now() > deadline) ::kill(static_cast<pid_t>(c.pid), SIGKILL);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  started_ = false;
}

ExecutorStatus ProcessPoolExecutor::status() const {
  std::vector<std::string> prefixes;
  const std::vector<long> pids = worker_pids();
  for (long pid : pids) prefixes.push_back(process_owner_prefix(pid));
  int busy = 0;
  try {
    busy = ctx_.store->running_under(prefixes);
  } catch (const std::exception&) {
  }
  return {"processes", static_cast<int>(children_.size()), busy, static_cast<int>(pids.size())};
}

std::vector<long> ProcessPoolExecutor::worker_pids() const {
  std::lock_guard lock(mutex_);
  std::vector<long> pids;
  for (const Child& c : children_)
    if (c.pid > 0) pids.push_back(c.pid);
  return pids;
}

}  // namespace flutterlab::jobs
