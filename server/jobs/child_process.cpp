#include "server/jobs/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <fstream>

namespace flutterlab::jobs {

long start_child(const std::vector<std::string>& argv, const std::vector<int>& fds) {
  int own_score = 0;
  std::ifstream("/proc/self/oom_score_adj") >> own_score;
  const std::string score = std::to_string(std::min(1000, own_score + 500));
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::vector<int> moved(fds.size(), -1);  // filled in the child
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid != 0) return pid;  // the server (or -1)
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != parent) ::_exit(0);  // the server died before prctl took effect
  ::setpgid(0, 0);
  const int oom = ::open("/proc/self/oom_score_adj", O_WRONLY);
  if (oom >= 0) {
    if (::write(oom, score.data(), score.size()) < 0) {
    }
    ::close(oom);
  }
  const int null = ::open("/dev/null", O_RDWR);
  if (null >= 0) {
    ::dup2(null, 0);
    ::dup2(null, 1);
  }
  // Each descriptor first above every target, so that placing one cannot close another.
  for (std::size_t k = 0; k < fds.size(); ++k) moved[k] = ::fcntl(fds[k], F_DUPFD, 100);
  for (std::size_t k = 0; k < fds.size(); ++k) ::dup2(moved[k], static_cast<int>(3 + k));  // without CLOEXEC
  ::close_range(static_cast<unsigned>(3 + fds.size()), ~0U, 0);
  ::execv("/proc/self/exe", args.data());
  ::_exit(127);
}

std::string describe_exit(int wait_status) {
  if (WIFSIGNALED(wait_status)) {
    const int sig = WTERMSIG(wait_status);
    const char* name = ::strsignal(sig);
    return "was killed by signal " + std::to_string(sig) + (name ? " (" + std::string(name) + ")" : "");
  }
  if (WIFEXITED(wait_status)) return "exited with status " + std::to_string(WEXITSTATUS(wait_status));
  return "ended (wait status " + std::to_string(wait_status) + ")";
}

}  // namespace flutterlab::jobs
