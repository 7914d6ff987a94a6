#pragma once
// Command-line options of `flutterlab serve`; the server itself is built and run by server/app/.
#include "server/app/app.hpp"
#include "server/cli/commands.hpp"

namespace flutterlab::cli {

/// Parses serve's flags (--host --port --data --web --workers --token --max-queued --quiet);
/// the token defaults to $FLUTTERLAB_TOKEN. Throws InvalidInput (field "argv") on a usage error.
app::ServerOptions parse_serve_options(const Args& args);

/// Serves with `runner` until a stop signal: the body of `flutterlab serve`, shared with the test
/// server of tests/server (which plugs in a controllable computation). Returns the exit code.
/// `command_prefix`: the arguments that lead this executable to serve_main ({"serve"} for
/// flutterlab), so that with `--executor processes` its worker processes run this same binary with
/// the same runner (args starting with --worker-process: one worker process; `--sync-worker` alone:
/// one worker process of POST /v1/run, with executor processes or slurm).
int serve_main(const Args& args, jobs::JobRunner runner, const std::vector<std::string>& command_prefix = {});

/// The argv of one worker process of `o` (executor processes).
std::vector<std::string> worker_command(const app::ServerOptions& o, const std::vector<std::string>& prefix);
/// The argv of one worker process of POST /v1/run (jobs::ProcessSyncRunner).
std::vector<std::string> sync_worker_command(const std::vector<std::string>& prefix);

}  // namespace flutterlab::cli
