#include "server/jobs/executor.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <iostream>
#include <random>

#include "server/json/case_json.hpp"
#include "server/json/json_text.hpp"
#include "server/json/result_json.hpp"

namespace flutterlab::jobs {

namespace {
std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "localhost";
  return buf;
}
}  // namespace

const std::string& process_owner_id() {
  static const std::string id = [] {
    std::random_device rd;
    const unsigned long long nonce = (static_cast<unsigned long long>(rd()) << 32) ^ rd();
    return process_owner_prefix(::getpid()) + std::to_string(nonce);
  }();
  return id;
}

std::string process_owner_prefix(long pid) { return host_name() + ":" + std::to_string(pid) + ":"; }

bool owner_is_alive(const std::string& owner) {
  if (owner == process_owner_id()) return true;
  const auto a = owner.find(':');
  const auto b = owner.find(':', a == std::string::npos ? a : a + 1);
  if (a == std::string::npos || b == std::string::npos) return false;  // not an owner we wrote
  if (owner.substr(0, a) != host_name()) return true;                  // another host: trust its lease
  long pid = 0;
  try {
    pid = std::stol(owner.substr(a + 1, b - a - 1));
  } catch (...) {
    return false;
  }
  if (pid == ::getpid()) return false;  // an earlier process that had our pid
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

std::string run_to_result_text(const JobRunner& runner, const simulation::ValidatedCase& c,
                               const RunControl& control) {
  const simulation::RunResult r = runner(c, control);
  return server::to_json_text(server::result_to_json(r, c));
}

StorageWaitAnswer report_storage_wait(const ExecutorContext& ctx, store::JobId id,
                                      const std::string& reason) {
  std::cerr << "flutterlab: job " << id << ": the result could not be stored: " << reason << "\n";
  try {
    bool cancel = false;
    const store::ProgressUpdate u{1.0,
                                  "computed; the result could not be stored (" + reason + "), trying again",
                                  std::nullopt, std::nullopt};
    const bool mine = ctx.store->record_progress(id, ctx.owner, u, ctx.lease_seconds, cancel);
    ctx.events->notify();
    if (!mine) return StorageWaitAnswer::not_mine;
    if (cancel) return StorageWaitAnswer::canceled;
  } catch (const std::exception&) {  // the store on the same full disk: keep trying
  }
  return StorageWaitAnswer::keep_trying;
}

StorageFailed storage_given_up(const std::string& reason, double waited_seconds) {
  return StorageFailed("the result could not be stored: " + reason + " (tried for " +
                       std::to_string(std::lround(waited_seconds)) + " s)");
}

}  // namespace flutterlab::jobs
