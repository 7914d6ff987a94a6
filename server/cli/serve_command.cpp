// flutterlab serve: the REST API, the job queue and the web pages (issue 6).
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>

#include "engine/core/errors.hpp"
#include "server/app/serve.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/serve_options.hpp"
#include "server/jobs/sync_run.hpp"
#include "server/json/result_json.hpp"

namespace flutterlab::cli {

namespace {
int parse_int(const std::string& flag, const std::string& v, int lo, int hi) {
  std::size_t used = 0;
  int x = 0;
  try {
    x = std::stoi(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v.size() || v.empty() || x < lo || x > hi)
    throw InvalidInput("argv",
                       flag + " must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
  return x;
}
}  // namespace

app::ServerOptions parse_serve_options(const Args& args) {
  app::ServerOptions o;
  o.executor = "processes";  // a fault of the engine ends a worker process, never the server
  if (const char* t = std::getenv("FLUTTERLAB_TOKEN")) o.token = t;
  if (std::filesystem::is_directory("web")) o.web_dir = "web";
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw InvalidInput("argv", a + " needs a value");
      return args[++i];
    };
    if (a == "--host")
      o.host = value();
    else if (a == "--port")
      o.port = parse_int(a, value(), 0, 65535);
    else if (a == "--data")
      o.data_dir = value();
    else if (a == "--web")
      o.web_dir = value();
    else if (a == "--no-web")
      o.web_dir.clear();
    else if (a == "--workers")
      o.workers = parse_int(a, value(), 1, 64);
    else if (a == "--token")
      o.token = value();
    else if (a == "--max-queued")
      o.limits.max_queued = static_cast<std::size_t>(parse_int(a, value(), 1, 1000000));
    else if (a == "--storage-retry-seconds")
      o.storage_retry_seconds = parse_int(a, value(), 0, 86400);
    else if (a == "--stall-seconds")
      o.stall_seconds = parse_int(a, value(), 0, 604800);
    else if (a == "--sync-wall-seconds")
      o.limits.sync_wall_seconds = parse_int(a, value(), 1, 300);
    else if (a == "--cancel-grace-seconds")
      o.cancel_grace_seconds = parse_int(a, value(), 1, 86400);
    else if (a == "--http-threads")
      o.http_threads = parse_int(a, value(), 2, 256);
    else if (a == "--access-log")
      o.access_log = true;
    else if (a == "--public-host")
      o.public_hosts.push_back(value());
    else if (a == "--header-timeout")
      o.header_timeout_seconds = parse_int(a, value(), 1, 3600);
    else if (a == "--body-timeout")
      o.body_timeout_seconds = parse_int(a, value(), 1, 3600);
    else if (a == "--max-event-streams")
      o.max_event_streams = parse_int(a, value(), 1, 1024);
    else if (a == "--executor") {
      o.executor = value();
      if (o.executor != "local" && o.executor != "processes" && o.executor != "slurm")
        throw InvalidInput("argv", "--executor is local, processes or slurm");
    } else if (a == "--partition")
      o.slurm.partition = value();
    else if (a == "--account")
      o.slurm.account = value();
    else if (a == "--shared-dir")
      o.slurm.shared_dir = value();
    else if (a == "--array-parallel")
      o.slurm.max_parallel = parse_int(a, value(), 0, 100000);
    else if (a == "--time-limit")
      o.slurm.time_limit = value();
    else if (a == "--flutterlab-binary")
      o.slurm.flutterlab_binary = value();
    else
      throw InvalidInput("argv", "unknown option " + a);
  }
  if (o.executor == "slurm") {
    if (o.slurm.shared_dir.empty())
      throw InvalidInput("argv", "--executor slurm needs --shared-dir DIR (a folder every node sees)");
    std::filesystem::create_directories(o.slurm.shared_dir);
    o.slurm.shared_dir = std::filesystem::absolute(o.slurm.shared_dir);
    if (o.slurm.flutterlab_binary.empty())
      o.slurm.flutterlab_binary = std::filesystem::read_symlink("/proc/self/exe");
    // Array tasks share the server's identified models (euler_rom) when they see its data folder.
    o.slurm.models_dir = std::filesystem::absolute(o.data_dir);
  }
  if (!o.web_dir.empty() && !std::filesystem::is_directory(o.web_dir))
    throw InvalidInput("argv", "--web " + o.web_dir.string() + " is not a folder");
  return o;
}

namespace {
/// One worker process of `--executor processes`: `--worker-process --data D --core-share N
/// --lease-seconds L --storage-retry-seconds S --stall-seconds T --wake-fd 3`, as the server writes it
/// (worker_command).
int worker_process_main(const Args& args, jobs::JobRunner runner) {
  app::WorkOptions o;
  for (std::size_t i = 1; i + 1 < args.size(); i += 2) {
    const std::string& a = args[i];
    const std::string& v = args[i + 1];
    if (a == "--data")
      o.data_dir = v;
    else if (a == "--core-share")
      o.core_share = parse_int(a, v, 1, 64);
    else if (a == "--lease-seconds")
      o.lease_seconds = parse_int(a, v, 1, 86400);
    else if (a == "--storage-retry-seconds")
      o.storage_retry_seconds = parse_int(a, v, 0, 86400);
    else if (a == "--stall-seconds")
      o.stall_seconds = parse_int(a, v, 0, 604800);
    else if (a == "--wake-fd")
      o.wake_fd = parse_int(a, v, 0, 1 << 20);
    else
      throw InvalidInput("argv", "unknown worker-process option " + a);
  }
  return app::work(o, std::move(runner));
}
}  // namespace

namespace {
/// The server's binary and the words before its `serve` options (argv[0] only a name: the child
/// execs /proc/self/exe).
std::vector<std::string> own_command(const std::vector<std::string>& prefix) {
  std::vector<std::string> argv{std::filesystem::read_symlink("/proc/self/exe").string()};
  argv.insert(argv.end(), prefix.begin(), prefix.end());
  return argv;
}
}  // namespace

std::vector<std::string> sync_worker_command(const std::vector<std::string>& prefix) {
  std::vector<std::string> argv = own_command(prefix);
  argv.push_back("--sync-worker");
  return argv;
}

std::vector<std::string> worker_command(const app::ServerOptions& o, const std::vector<std::string>& prefix) {
  std::vector<std::string> argv = own_command(prefix);
  const std::vector<std::string> rest{"--worker-process",
                                      "--data",
                                      std::filesystem::absolute(o.data_dir).string(),
                                      "--core-share",
                                      std::to_string(o.workers),
                                      "--lease-seconds",
                                      std::to_string(std::lround(o.lease_seconds)),
                                      "--storage-retry-seconds",
                                      std::to_string(std::lround(o.storage_retry_seconds)),
                                      "--stall-seconds",
                                      std::to_string(std::lround(o.stall_seconds)),
                                      "--wake-fd",
                                      "3"};
  argv.insert(argv.end(), rest.begin(), rest.end());
  return argv;
}

int serve_main(const Args& args, jobs::JobRunner runner, const std::vector<std::string>& command_prefix) {
  app::block_stop_signals();  // before any thread starts, so only the watcher receives them
  try {
    if (!args.empty() && args[0] == "--worker-process") return worker_process_main(args, std::move(runner));
    if (args.size() == 1 && args[0] == "--sync-worker") return jobs::sync_worker_main(3, 4, runner);
    app::ServerOptions o = parse_serve_options(args);
    if (o.executor == "processes") o.worker_command = worker_command(o, command_prefix);
    if (o.executor != "local") o.sync_worker_command = sync_worker_command(command_prefix);
    return app::serve(o, std::move(runner));
  } catch (const InvalidInput& e) {
    std::cerr << server::input_error_json(e, 400).dump() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << nlohmann::json{{"status", 500}, {"title", "cannot serve"}, {"message", e.what()}}.dump()
              << "\n";
    return 1;
  }
}

int serve_command(const Args& args) {
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") {
      std::cout
          << "usage: flutterlab serve [--host H] [--port P] [--data DIR] [--web DIR | --no-web] [--workers "
             "N]\n"
             "                        [--token T] [--public-host NAME]... [--max-queued N] [--http-threads "
             "N]\n"
             "                        [--max-event-streams N] [--header-timeout S] [--body-timeout S] "
             "[--access-log]\n"
             "                        [--storage-retry-seconds S] [--cancel-grace-seconds S] "
             "[--stall-seconds S]\n"
             "                        [--sync-wall-seconds S]\n"
             "                        [--executor processes|local|slurm --shared-dir D [--partition P]\n"
             "                         [--account A] [--array-parallel K] [--time-limit T]\n"
             "                         [--flutterlab-binary PATH]]\n"
             "  the REST API (/v1), the job queue and the web pages; defaults: 127.0.0.1:8080, data in "
             "./var,\n"
             "  1 worker, 16 HTTP threads, 8 event streams, 5 s for the headers, 10 s for the body,\n"
             "  600 s of trying again to store a result the disk refuses. Executor processes (the "
             "default):\n"
             "  each worker a process of its own, so a crash of a job ends that worker, never the "
             "server;\n"
             "  a worker that has not stopped a canceled job within 10 s is killed, one whose engine "
             "has\n"
             "  reported no progress for 1800 s fails its job and is replaced (0: never); POST /v1/run "
             "runs in a\n"
             "  worker process too, stopped at 10 s of wall time (--sync-wall-seconds). local: worker "
             "threads,\n"
             "  and POST /v1/run in the request's thread.\n"
             "  Limits and what is refused: docs/api.md\n";
      return 0;
    }
  return serve_main(args, app::engine_runner(), {"serve"});
}

}  // namespace flutterlab::cli
