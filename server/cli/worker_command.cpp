// flutterlab worker: runs queued jobs of a data folder without serving HTTP, next to a
// `flutterlab serve` on the same folder (SQLite WAL, leases) or alone to drain a queue.
#include <iostream>
#include <nlohmann/json.hpp>

#include "engine/core/errors.hpp"
#include "server/app/serve.hpp"
#include "server/cli/commands.hpp"
#include "server/json/result_json.hpp"

namespace flutterlab::cli {

int worker_command(const Args& args) {
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") {
      std::cout << "usage: flutterlab worker [--data DIR] [--workers N]\n"
                   "  runs the queued jobs of a data folder without serving HTTP (beside a server on the "
                   "same folder)\n";
      return 0;
    }
  app::block_stop_signals();
  try {
    app::WorkOptions o;
    for (std::size_t i = 0; i < args.size(); ++i) {
      if (args[i] == "--data" && i + 1 < args.size())
        o.data_dir = args[++i];
      else if (args[i] == "--workers" && i + 1 < args.size())
        o.workers = std::max(1, std::stoi(args[++i]));
      else
        throw InvalidInput("argv", "usage: flutterlab worker [--data DIR] [--workers N]; got " + args[i]);
    }
    return app::work(o, app::engine_runner());
  } catch (const InvalidInput& e) {
    std::cerr << server::input_error_json(e, 400).dump() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << nlohmann::json{{"status", 500}, {"title", "worker failed"}, {"message", e.what()}}.dump()
              << "\n";
    return 1;
  }
}

}  // namespace flutterlab::cli
