// flutterlab: the one executable. `flutterlab <command> [args]`; `flutterlab help` lists them.
#include <iostream>
#include <string>
#include <vector>

#include "engine/core/version.hpp"
#include "server/cli/commands.hpp"

namespace {
struct Command {
  const char* name;
  int (*run)(const flutterlab::cli::Args&);
  const char* help;
};

const Command commands[] = {
    {"run", flutterlab::cli::run_command,
     "run CASE.json | --preset NAME [--set path=value]... [--out DIR] [--format json|csv] [--quiet]"},
    {"case", flutterlab::cli::case_command,
     "case CASE.json | --preset NAME [--set path=value]...: print the canonical case"},
    {"fields", flutterlab::cli::fields_command, "fields: every case field with its unit, default and range"},
    {"presets", flutterlab::cli::presets_command, "presets: the named cases"},
    {"scale", flutterlab::cli::scale_command, "scale ...: aeroelastic scaling, JSON in and out"},
    {"serve", flutterlab::cli::serve_command,
     "serve [--host H] [--port P] [--data DIR] [--web DIR] [--workers N] [--token T] [--executor "
     "processes|local|slurm "
     "--shared-dir D [--partition P] [--account A] [--array-parallel K] [--time-limit T]]: the REST API and "
     "web pages"},
    {"worker", flutterlab::cli::worker_command,
     "worker [--data DIR] [--workers N]: run queued jobs of a data folder without HTTP"},
};

int usage(std::ostream& out) {
  out << "flutterlab " << flutterlab::engine_version << "\nusage:\n";
  for (const Command& c : commands) out << "  flutterlab " << c.help << "\n";
  return 2;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage(std::cerr);
  const std::string name = argv[1];
  if (name == "help" || name == "--help" || name == "-h") {
    usage(std::cout);
    return 0;
  }
  if (name == "--version" || name == "version") {
    std::cout << flutterlab::engine_version << "\n";
    return 0;
  }
  const flutterlab::cli::Args args(argv + 2, argv + argc);
  for (const Command& c : commands)
    if (name == c.name) return c.run(args);
  std::cerr << "unknown command '" << name << "'\n";
  return usage(std::cerr);
}
