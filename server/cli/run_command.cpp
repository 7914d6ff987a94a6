// flutterlab run / case / fields / presets: the command-line face of the engine.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "common/number_text.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/version.hpp"
#include "engine/runs/run_case.hpp"
#include "server/cli/case_args.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/vtk_output.hpp"
#include "server/jobs/stored_models.hpp"
#include "server/json/case_json.hpp"
#include "server/json/result_json.hpp"
#include "server/parallel/row_thread_pool.hpp"

namespace flutterlab::cli {
using nlohmann::json;

namespace {

bool terminal(int fd) { return ::isatty(fd) == 1; }

/// On a terminal a sentence per field ("flow.mach: must be at most 0.95"); else the problem as JSON.
int report_input_error(const InvalidInput& e) {
  if (terminal(STDERR_FILENO)) {
    for (const InputError& x : e.errors())
      std::cerr << "error: " << (x.field.empty() ? "" : x.field + ": ") << x.message << "\n";
    if (e.errors().empty()) std::cerr << "error: " << e.what() << "\n";
  } else {
    std::cerr << server::input_error_json(e).dump() << "\n";
  }
  return 2;
}

int report_failure(const std::string& kind, const std::string& message) {
  if (terminal(STDERR_FILENO))
    std::cerr << "error: the run " << kind << ": " << message << "\n";
  else
    std::cerr << json{{"status", 500}, {"title", kind}, {"message", message}}.dump() << "\n";
  return 1;
}

bool wants_help(const Args& args) {
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") return true;
  return false;
}

bool wants_json(const Args& args) {
  for (const std::string& a : args)
    if (a == "--json") return true;
  return !terminal(STDOUT_FILENO);
}

const char* case_usage =
    "  CASE.json          a case document (or {\"preset\": NAME, \"overrides\": {...}})\n"
    "  --preset NAME      a named case ('flutterlab presets' lists them)\n"
    "  --set PATH=VALUE   a field on top, e.g. --set flow.mach=0.8 --set speed.ubar=2.5\n"
    "                     ('flutterlab fields' lists every field with its unit, default and range)\n";

/// Pads `s` to `n` characters.
std::string pad(const std::string& s, std::size_t n) {
  return s.size() >= n ? s : s + std::string(n - s.size(), ' ');
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path);  // readers never see half a file
}

/// Progress on stderr, at most about twice a second: a bar with the stage on a terminal, JSON lines
/// otherwise.
ProgressCallback stderr_progress() {
  auto last = std::make_shared<std::chrono::steady_clock::time_point>();
  const bool bar = terminal(STDERR_FILENO);
  return [last, bar](const Progress& p) {
    const auto now = std::chrono::steady_clock::now();
    if (p.fraction < 1.0 && now - *last < std::chrono::milliseconds(bar ? 100 : 500)) return;
    *last = now;
    if (bar) {
      const int filled = static_cast<int>(std::lround(30 * std::clamp(p.fraction, 0.0, 1.0)));
      std::cerr << "\r[" << std::string(filled, '#') << std::string(30 - filled, ' ') << "] " << std::setw(3)
                << std::lround(100 * p.fraction) << " % " << pad(p.stage, 24);
      if (std::isfinite(p.tbar)) std::cerr << " tbar " << fixed_text(p.tbar, 2);
      std::cerr << "   " << (p.fraction >= 1.0 ? "\n" : "") << std::flush;
      return;
    }
    json j = {{"progress", p.fraction}, {"stage", p.stage}};
    if (std::isfinite(p.tbar)) j["tbar"] = p.tbar;
    if (p.iteration >= 0) j["iteration"] = p.iteration;
    std::cerr << j.dump() << "\n";
  };
}

}  // namespace

int run_command(const Args& args) {
  if (wants_help(args)) {
    std::cout
        << "usage: flutterlab run (CASE.json | --preset NAME) [--set PATH=VALUE]... [--out DIR]\n"
           "                      [--format json|csv] [--quiet] [--data DIR]\n"
           "  runs one case and prints its result (JSON, or the histories as CSV)\n"
        << case_usage
        << "  --out DIR          also write result.json, history.csv, each table as CSV, flow.vtk, and "
           "flow.pvd\n"
           "                     with a .vts per flow snapshot (output.field_snapshots_tbar) there\n"
           "  --quiet            no progress on stderr (a bar on a terminal, JSON lines otherwise)\n"
           "  --data DIR         reuse and keep identified models (flow.aero_model euler_rom) in the store "
           "of\n"
           "                     data folder DIR (the server's --data folder shares them with its jobs)\n";
    return 0;
  }
  try {
    const CaseArgs a = parse_case_args(args);
    const simulation::ValidatedCase c = resolve_case(a);
    RunControl control;
    if (!a.quiet) control.on_progress = stderr_progress();
    // --data DIR: identified models (flow.aero_model euler_rom) are taken from and kept in that
    // folder's store, the server's own when it is the server's data folder.
    std::optional<store::JobStore> store;
    std::optional<jobs::StoredModels> models;
    if (a.data_dir) {
      std::filesystem::create_directories(*a.data_dir);
      store.emplace(std::filesystem::path(*a.data_dir) / "flutterlab.sqlite3");
      models.emplace(*store, *a.data_dir);
      control.models = &*models;
    }
    // The run has the machine to itself: numerics.threads, or every core it may run on (its grid
    // loops split while that pays: an adaptive pool).
    server::RowThreadPool rows(server::threads_for_run(c->numerics.threads, 1), default_min_nodes_per_chunk,
                               true, server::adaptive_rows(c->numerics.threads));
    control.parallel = &rows;
    server::RowThreadPool tasks(server::tasks_for_run(c->numerics.threads, 1), 1);
    control.tasks = &tasks;
    const simulation::RunResult r = runs::run_case(c, control);
    const json result = server::result_to_json(r, c);
    if (a.out_dir) {
      const std::filesystem::path dir(*a.out_dir);
      std::filesystem::create_directories(dir);
      write_file(dir / "result.json", result.dump(1) + "\n");
      if (r.history) write_file(dir / "history.csv", server::history_to_csv(*r.history));
      for (const simulation::ResultTable& t : r.tables)
        write_file(dir / (t.name + ".csv"), server::table_to_csv(t));
      if (r.field)
        write_file(dir / "flow.vtk",
                   flow_field_to_vtk(*r.field, "flutterlab " + std::string(engine_version)));
      // ParaView's animation: a .vts per snapshot (output.field_snapshots_tbar), or the final field of
      // a steady or forced run, and flow.pvd listing them against tbar.
      std::vector<std::pair<double, std::string>> series;
      auto write_step = [&](double tbar, const simulation::FlowField& f) {
        char name[32];
        std::snprintf(name, sizeof name, "flow_%03zu.vts", series.size());
        write_file(dir / name, flow_field_to_vts(f));
        series.emplace_back(tbar, name);
      };
      for (const simulation::FieldSnapshot& s : r.snapshots) write_step(s.tbar, s.field);
      if (series.empty() && r.field) write_step(r.history ? r.history->tbar.back() : 0.0, *r.field);
      if (!series.empty()) write_file(dir / "flow.pvd", pvd_collection(series));
    }
    if (a.format == "csv") {
      if (r.history)
        std::cout << server::history_to_csv(*r.history);
      else if (!r.tables.empty())
        std::cout << server::table_to_csv(r.tables.front());
    } else {
      std::cout << result.dump() << "\n";
    }
    return 0;
  } catch (const InvalidInput& e) {
    return report_input_error(e);
  } catch (const DivergenceError& e) {
    return report_failure("diverged", e.what());
  } catch (const std::exception& e) {
    return report_failure("failed", e.what());
  }
}

int case_command(const Args& args) {
  if (wants_help(args)) {
    std::cout << "usage: flutterlab case (CASE.json | --preset NAME) [--set PATH=VALUE]...\n"
                 "  prints the canonical case (every field, defaults filled) and runs nothing\n"
              << case_usage;
    return 0;
  }
  try {
    const simulation::ValidatedCase c = resolve_case(parse_case_args(args));
    std::cout << server::case_to_json(c).dump(2) << "\n";
    return 0;
  } catch (const InvalidInput& e) {
    return report_input_error(e);
  }
}

int fields_command(const Args& args) {
  if (wants_help(args)) {
    std::cout << "usage: flutterlab fields [--json]\n  every case field with its unit, default and range "
                 "(a table on a terminal, JSON with --json or when piped)\n";
    return 0;
  }
  const json fields = server::case_fields_json();
  if (wants_json(args)) {
    std::cout << fields.dump(2) << "\n";
    return 0;
  }
  std::cout << pad("field", 40) << pad("unit", 10) << pad("default", 22) << "range / choices\n";
  for (const json& f : fields) {
    std::string range;
    if (f.contains("choices")) {
      for (const json& c : f["choices"]) range += (range.empty() ? "" : " | ") + c.get<std::string>();
    } else {
      const bool lo = f.contains("minimum") || f.contains("exclusive_minimum");
      const bool hi = f.contains("maximum") || f.contains("exclusive_maximum");
      // Appended piece by piece: GCC 12 warned (-Wrestrict, wrongly) of overlapping copies in
      // "[" + f["minimum"].dump().
      const bool closed_lo = f.contains("minimum"), closed_hi = f.contains("maximum");
      if (lo) {
        range += closed_lo ? '[' : '(';
        range += f[closed_lo ? "minimum" : "exclusive_minimum"].dump();
      } else if (hi) {
        range += "(-inf";
      }
      if (hi) {
        range += ", ";
        range += f[closed_hi ? "maximum" : "exclusive_maximum"].dump();
        range += closed_hi ? ']' : ')';
      } else if (lo) {
        range += ", inf)";
      }
    }
    std::string def = f["default"].is_string() ? f["default"].get<std::string>() : f["default"].dump();
    if (def.size() > 20) def = def.substr(0, 17) + "...";
    std::cout << pad(f["path"].get<std::string>(), 40) << pad(f["unit"].get<std::string>(), 10)
              << pad(def, 22) << range << "\n    " << f["description"].get<std::string>() << "\n";
  }
  return 0;
}

int presets_command(const Args& args) {
  if (wants_help(args)) {
    std::cout
        << "usage: flutterlab presets [--json]\n  the named cases (a table on a terminal, JSON with --json "
           "or when piped); run one with 'flutterlab run --preset NAME'\n";
    return 0;
  }
  const json presets = server::presets_json();
  if (wants_json(args)) {
    std::cout << presets.dump(2) << "\n";
    return 0;
  }
  for (const json& p : presets) {
    const json& c = p["case"];
    std::cout << pad(p["name"].get<std::string>(), 22) << pad(c["kind"].get<std::string>(), 16)
              << c["airfoil"]["name"].get<std::string>() << ", M " << c["flow"]["mach"].dump() << ", "
              << c["flow"]["aero_model"].get<std::string>() << "\n    " << p["description"].get<std::string>()
              << "\n";
  }
  return 0;
}

}  // namespace flutterlab::cli
