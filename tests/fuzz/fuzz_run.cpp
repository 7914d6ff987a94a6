// Fuzz target: the synchronous runs. POST /v1/run runs the engine inside the server process (a
// crash there would end the server, not a worker process), so every case it takes is fuzzed through
// the engine: bytes -> parse_strict_json -> case_from_json -> check_sync_run (what the route
// admits) -> runs::run_case -> result_to_json -> dump(), as the route goes. The wall time of one
// input is bounded by the engine's own cancel flag (2 s; the route's is 10 s). What may come out:
// InvalidInput (refused, or the route's 422), Cancelled (past the wall time), DivergenceError (the
// route's 422). Anything else (another exception, a result that cannot be written, a sanitizer
// report, a crash or an abort) is a finding.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "engine/core/errors.hpp"
#include "engine/runs/run_case.hpp"
#include "server/jobs/job_service.hpp"
#include "server/json/case_json.hpp"
#include "server/json/json_text.hpp"
#include "server/json/result_json.hpp"
#include "tests/fuzz/fuzz_common.hpp"

using flutterlab::Cancelled;
using flutterlab::DivergenceError;
using flutterlab::InvalidInput;
using flutterlab::fuzz::finding;
namespace server = flutterlab::server;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const flutterlab::jobs::ServiceLimits limits;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::string answer;
  try {
    try {
      const flutterlab::simulation::ValidatedCase c = server::case_from_json(server::parse_strict_json(text));
      flutterlab::jobs::check_sync_run(c, limits);
      std::atomic<bool> cancel{false};
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
      flutterlab::RunControl control;
      control.cancel = &cancel;
      control.on_progress = [&](const flutterlab::Progress&) {
        if (std::chrono::steady_clock::now() > deadline) cancel = true;
      };
      const flutterlab::simulation::RunResult r = flutterlab::runs::run_case(c, control);
      try {
        answer = server::result_to_json(r, c).dump();  // what send_json does
      } catch (...) {
        finding("the result cannot be written: " + flutterlab::fuzz::current_exception_text());
      }
    } catch (const InvalidInput&) {
      return 0;
    } catch (const Cancelled&) {
      return 0;
    } catch (const DivergenceError&) {
      return 0;
    }
  } catch (...) {
    finding("unexpected exception from a synchronous run: " + flutterlab::fuzz::current_exception_text());
  }
  return 0;
}
