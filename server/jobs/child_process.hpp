#pragma once
// Children of the server that run the engine (the worker processes of `--executor processes` and
// of POST /v1/run): how one is started, and what its wait status says.
#include <string>
#include <vector>

namespace flutterlab::jobs {

/// fork + exec of the server's own binary as it was loaded (/proc/self/exe: the same engine
/// version as the server's cache keys even when the file was replaced by an upgrade since), with
/// `argv` (argv[0] only its name). stdin and stdout on /dev/null (the server's stdout carries its
/// listening line), stderr shared; `fds[k]` as descriptor 3 + k and no other open (the listening
/// socket and the connections stay the server's); an out-of-memory score 500 above the server's, so
/// the kernel ends a child first; a process group of its own, so a Ctrl-C at the terminal reaches
/// the server alone; SIGTERM once the server is gone. Only async-signal-safe calls between fork and
/// exec. Returns the pid, or -1 with errno set.
long start_child(const std::vector<std::string>& argv, const std::vector<int>& fds);

/// What a wait status says happened to a process: "was killed by signal 11 (Segmentation fault)",
/// "exited with status 3".
std::string describe_exit(int wait_status);

}  // namespace flutterlab::jobs
