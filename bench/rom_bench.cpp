// Issue 17's speed table: the reduced-order model against full Euler, measured in one run.
//   bench_rom_bench [--mesh paper] [--runs N] [--euler] [--sweep]
// identification with its runs on one thread and on two (RunControl::tasks; the same model), a
// flutter point with the stored model, fig4 with euler_rom, a suppression map of 8 points x 50
// learning seeds with euler_rom; with --euler also fig4 and the 64A006 flutter point with full
// Euler (its trials one by one, then two side by side on two threads); with --sweep a flutter sweep over 10
// Mach numbers with euler_rom, identifications included, on two task threads. Medians of --runs runs (wall
// clock) where a run is short.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/case/presets.hpp"
#include "engine/runs/run_case.hpp"
#include "engine/simulation/aero_rom_run.hpp"
#include "engine/simulation/model_store.hpp"
#include "server/parallel/row_thread_pool.hpp"

using namespace flutterlab;
using Clock = std::chrono::steady_clock;

namespace {
template <class F>
double median_seconds(int runs, const F& f) {
  std::vector<double> t;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = Clock::now();
    f();
    t.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
  std::string mesh = "paper";
  int runs = 5;
  bool euler = false, sweep = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--mesh" && i + 1 < argc)
      mesh = argv[++i];
    else if (a == "--runs" && i + 1 < argc)
      runs = std::stoi(argv[++i]);
    else if (a == "--euler")
      euler = true;
    else if (a == "--sweep")
      sweep = true;
  }
  server::RowThreadPool two_threads(2, 1);
  simulation::MemoryModelStore store;
  RunControl control;
  control.models = &store;
  simulation::Case flutter = simulation::find_preset("open_loop_64a006")->value;
  flutter.kind = simulation::CaseKind::flutter;
  flutter.mesh.preset = mesh;
  flutter.flow.aero_model = simulation::AeroModel::euler_rom;
  std::printf("64A006, M 0.85, %s mesh; wall clock, medians of %d runs where marked\n", mesh.c_str(), runs);
  simulation::RunResult serial;
  simulation::MemoryModelStore serial_store;
  RunControl serial_control;
  serial_control.models = &serial_store;
  const double t_id1 = median_seconds(
      1, [&] { serial = runs::run_case(simulation::ValidatedCase::validate(flutter), serial_control); });
  std::printf("%-52s %9.3f s   (order %.0f, Ubar %.6f)\n",
              "flutter with euler_rom, identification on 1 thread", t_id1, serial.number("rom_order"),
              serial.number("flutter_ubar"));
  simulation::RunResult first;
  control.tasks = &two_threads;
  const double t_id = median_seconds(
      1, [&] { first = runs::run_case(simulation::ValidatedCase::validate(flutter), control); });
  std::printf("%-52s %9.3f s   (order %.0f, Ubar %.6f, %s; %.2fx)\n", "the same, its runs on 2 threads", t_id,
              first.number("rom_order"), first.number("flutter_ubar"),
              first.number("flutter_ubar") == serial.number("flutter_ubar") ? "the same bits" : "DIFFERENT",
              t_id1 / t_id);
  simulation::RunResult stored;
  const double t_flutter = median_seconds(
      runs, [&] { stored = runs::run_case(simulation::ValidatedCase::validate(flutter), control); });
  std::printf("%-52s %9.4f s   (median; Ubar %.4f, reused %s)\n", "flutter with the stored model", t_flutter,
              stored.number("flutter_ubar"), stored.number("rom_reused") == 1.0 ? "yes" : "no");
  simulation::Case fig4 = simulation::find_preset("fig4")->value;
  fig4.mesh.preset = mesh;
  fig4.flow.aero_model = simulation::AeroModel::euler_rom;
  simulation::RunResult loop;
  const double t_fig4 = median_seconds(
      runs, [&] { loop = runs::run_case(simulation::ValidatedCase::validate(fig4), control); });
  std::printf("%-52s %9.4f s   (median; suppressed %s, tbar_half %.2f)\n", "fig4 with euler_rom", t_fig4,
              loop.number("suppressed") == 1.0 ? "yes" : "no", loop.number("tbar_half"));
  simulation::Case map = fig4;
  map.kind = simulation::CaseKind::suppression_map;
  map.map.aero_model = simulation::AeroModel::euler_rom;
  map.map.beta_max_deg = {1.0, 2.0, 3.0, 4.0};
  map.map.sample_period_tau = {1.2566370614359172, 2.5132741228718345};
  map.map.seeds = 50;
  simulation::RunResult m;
  const double t_map =
      median_seconds(1, [&] { m = runs::run_case(simulation::ValidatedCase::validate(map), control); });
  std::printf("%-52s %9.3f s   (%.0f of 8 points suppressed)\n",
              "suppression map 8 points x 50 seeds, euler_rom", t_map, m.number("points_suppressed"));
  if (sweep) {
    simulation::Case sw = flutter;
    sw.kind = simulation::CaseKind::flutter_sweep;
    sw.sweep.mach = {0.5, 0.6, 0.7, 0.75, 0.8, 0.82, 0.84, 0.86, 0.88, 0.9};
    simulation::MemoryModelStore sweep_store;
    RunControl sweep_control;
    sweep_control.models = &sweep_store;
    sweep_control.tasks = &two_threads;
    simulation::RunResult r;
    const double t_sweep = median_seconds(
        1, [&] { r = runs::run_case(simulation::ValidatedCase::validate(sw), sweep_control); });
    std::printf("%-52s %9.3f s   (%d models identified)\n", "flutter sweep, 10 Mach, euler_rom, 2 threads",
                t_sweep, sweep_store.puts());
  }
  if (euler) {
    fig4.flow.aero_model = simulation::AeroModel::euler;
    const double t_e4 =
        median_seconds(1, [&] { loop = runs::run_case(simulation::ValidatedCase::validate(fig4)); });
    std::printf("%-52s %9.3f s   (suppressed %s, tbar_half %.2f)\n", "fig4 with full Euler", t_e4,
                loop.number("suppressed") == 1.0 ? "yes" : "no", loop.number("tbar_half"));
    flutter.flow.aero_model = simulation::AeroModel::euler;
    flutter.speed.ubar = 3.0;
    flutter.timeline.tbar_end = 6.0;
    const double t_ef =
        median_seconds(1, [&] { stored = runs::run_case(simulation::ValidatedCase::validate(flutter)); });
    std::printf("%-52s %9.3f s   (Ubar %.6f, %.0f trials)\n", "flutter with full Euler, trials one by one",
                t_ef, stored.number("flutter_ubar"), static_cast<double>(stored.tables.front().rows.size()));
    RunControl two;
    two.tasks = &two_threads;
    simulation::RunResult side;
    const double t_ef2 =
        median_seconds(1, [&] { side = runs::run_case(simulation::ValidatedCase::validate(flutter), two); });
    std::printf("%-52s %9.3f s   (Ubar %.6f, %s; %.2fx)\n", "the same, two trials side by side", t_ef2,
                side.number("flutter_ubar"),
                side.number("flutter_ubar") == stored.number("flutter_ubar") ? "the same bits" : "DIFFERENT",
                t_ef / t_ef2);
  }
  return 0;
}
