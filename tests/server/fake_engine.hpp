#pragma once
// A controllable stand-in for runs::run_case, for the service tests only: a damped pitch
// oscillation alpha(tbar) = alpha0 exp(-0.05 tbar) cos(2 pi tbar), ten steps per tbar, each step
// taking `step_ms` of wall time (FLUTTERLAB_FAKE_STEP_MS in a child process). It reports progress
// and honours the cancel flag every step, as the real engine does. Deterministic, so the cache and
// exactly-once checks can compare results. FLUTTERLAB_FAKE_FAULTS="13:segv,14:abort" makes a case
// whose initial.alpha_deg is 13 end its process with that fault at its third step (segv, abort,
// kill, exit: the faults of an engine that the worker processes of `--executor processes` contain;
// hang: stuck for ever without looking at the cancel flag).
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <sstream>
#include <string>
#include <thread>

#include "engine/case/case.hpp"
#include "engine/core/progress.hpp"
#include "engine/simulation/run_result.hpp"

namespace flutterlab::testing {

inline int fake_step_ms_from_env(int fallback) {
  const char* v = std::getenv("FLUTTERLAB_FAKE_STEP_MS");
  return v ? std::atoi(v) : fallback;
}

/// The fault FLUTTERLAB_FAKE_FAULTS names for a case at `alpha_deg`, carried out (never returns) or none.
inline void fake_fault(double alpha_deg) {
  const char* v = std::getenv("FLUTTERLAB_FAKE_FAULTS");
  if (!v) return;
  std::stringstream list(v);
  std::string item;
  while (std::getline(list, item, ',')) {
    const auto colon = item.find(':');
    if (colon == std::string::npos || std::atof(item.substr(0, colon).c_str()) != alpha_deg) continue;
    const std::string kind = item.substr(colon + 1);
    if (kind == "segv") std::raise(SIGSEGV);
    if (kind == "abort") std::abort();
    if (kind == "kill") std::raise(SIGKILL);
    if (kind == "exit") std::_Exit(3);
    if (kind == "hang")  // stuck where the cancel flag is not looked at
      for (;;) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

inline simulation::RunResult fake_run(const simulation::Case& c, const RunControl& control, int step_ms) {
  simulation::RunResult r;
  r.kind = c.kind;
  simulation::TimeHistory h;
  const int steps = std::max(1, static_cast<int>(std::lround(c.timeline.tbar_end * 10)));
  const double alpha0 = c.initial.alpha_deg == 0.0 ? 1.0 : c.initial.alpha_deg;
  for (int i = 0; i <= steps; ++i) {
    control.check_cancelled();
    const double tbar = c.timeline.tbar_end * i / steps;
    const double alpha = alpha0 * std::exp(-0.05 * tbar) * std::cos(2 * M_PI * tbar);
    for (auto* col :
         {&h.xi, &h.beta_deg, &h.beta_cmd_deg, &h.cl, &h.cm, &h.ch, &h.sensor, &h.power_coefficient})
      col->push_back(0.0);
    h.tbar.push_back(tbar);
    h.alpha_deg.push_back(alpha);
    control.report({static_cast<double>(i) / steps, "fake", tbar, i});
    if (i == 2) fake_fault(c.initial.alpha_deg);
    if (step_ms > 0 && i < steps) std::this_thread::sleep_for(std::chrono::milliseconds(step_ms));
  }
  r.history = std::move(h);
  r.set("growth_rate_per_tbar", -0.05);
  r.set("frequency_ratio", 1.0);
  r.notes.push_back("fake engine for the service tests");
  return r;
}

}  // namespace flutterlab::testing
