#include "server/app/serve.hpp"

#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <condition_variable>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>

#include "engine/runs/run_case.hpp"
#include "server/jobs/local_pool_executor.hpp"
#include "server/store/job_store.hpp"

namespace flutterlab::app {

void block_stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGINT);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
}

StopSignalWatcher::StopSignalWatcher(std::function<void()> on_stop) {
  thread_ = std::thread([this, on_stop = std::move(on_stop)] {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGTERM);
    sigaddset(&set, SIGINT);
    int sig = 0;
    sigwait(&set, &sig);
    if (!finished_) on_stop();
  });
}

void StopSignalWatcher::finish() {
  if (!thread_.joinable()) return;
  finished_ = true;
  pthread_kill(thread_.native_handle(), SIGTERM);  // wakes sigwait if it is still waiting
  thread_.join();
}

StopSignalWatcher::~StopSignalWatcher() { finish(); }

jobs::JobRunner engine_runner() {
  return [](const simulation::ValidatedCase& c, const RunControl& control) {
    return runs::run_case(c, control);
  };
}

int serve(const ServerOptions& options, jobs::JobRunner runner) {
  App app(options, std::move(runner));  // store, migrations, executor, routes
  const int port = app.bind();          // listening; the executor recovers and starts
  std::cout << nlohmann::json{{"listening", "http://" + options.host + ":" + std::to_string(port)},
                              {"port", port},
                              {"data", options.data_dir.string()},
                              {"workers", options.workers}}
                   .dump()
            << std::endl;
  StopSignalWatcher watcher([&app] { app.stop(); });
  app.listen();  // until SIGTERM/SIGINT: stop() ends listen after in-flight requests
  app.stop();    // idempotent: the executor hands running jobs back to the queue
  watcher.finish();
  std::cerr << "flutterlab: stopped\n";
  return 0;
}

int work(const WorkOptions& o, jobs::JobRunner runner) {
  std::filesystem::create_directories(o.data_dir);
  store::JobStore store(o.data_dir / "flutterlab.sqlite3");
  jobs::JobEvents events;
  jobs::ExecutorContext ctx{&store,         &events, o.data_dir, std::move(runner), jobs::process_owner_id(),
                            o.lease_seconds};
  ctx.storage_retry_seconds = o.storage_retry_seconds;
  ctx.stall_seconds = o.stall_seconds;
  jobs::LocalPoolExecutor executor(std::move(ctx), o.workers, o.core_share);
  executor.start();
  std::cout << nlohmann::json{{"worker", jobs::process_owner_id()},
                              {"data", o.data_dir.string()},
                              {"workers", o.workers}}
                   .dump()
            << std::endl;
  std::mutex m;
  std::condition_variable cv;
  bool stop = false;
  const auto stop_now = [&] {
    std::lock_guard lock(m);
    stop = true;
    cv.notify_all();
  };
  StopSignalWatcher watcher(stop_now);
  std::thread wake;
  if (o.wake_fd >= 0)
    wake = std::thread([&] {
      for (;;) {
        {
          std::lock_guard lock(m);
          if (stop) return;
        }
        pollfd p{o.wake_fd, POLLIN, 0};
        if (::poll(&p, 1, 200) <= 0) continue;
        char bytes[64];
        const ssize_t n = ::read(o.wake_fd, bytes, sizeof bytes);
        if (n > 0)
          executor.job_queued();
        else if (n == 0 || errno != EINTR) {
          std::cerr << "flutterlab: worker: the server is gone; stopping\n";
          stop_now();
          return;
        }
      }
    });
  {
    std::unique_lock lock(m);
    cv.wait(lock, [&] { return stop; });
  }
  if (wake.joinable()) wake.join();
  executor.stop();
  watcher.finish();
  return 0;
}

}  // namespace flutterlab::app
