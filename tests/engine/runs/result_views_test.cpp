// What every kind's result promises the page and the docs: every table it produces declares at
// least one view whose axes, series and map values are columns of the table and whose marks name
// summary figures of the table of summary figures; every summary figure it sets has an entry in
// that table (engine/simulation/summary_fields.hpp), and every entry is set by some kind.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "engine/case/case_fields.hpp"
#include "engine/case/presets.hpp"
#include "engine/case/validate.hpp"
#include "engine/core/errors.hpp"
#include "engine/runs/run_case.hpp"
#include "engine/simulation/summary_fields.hpp"

namespace sim = flutterlab::simulation;

namespace {

/// One fast case of every kind (Theodorsen where the kind allows it, coarse Euler meshes and a
/// fraction of a period otherwise), named for the messages.
std::vector<std::pair<std::string, sim::Case>> fast_cases() {
  std::vector<std::pair<std::string, sim::Case>> out;
  sim::Case steady = sim::find_preset("naca0012_m080_a125")->value;
  steady.mesh.preset = "coarse";
  steady.numerics.max_iterations = 200;
  out.emplace_back("steady euler", steady);

  sim::Case forced = sim::find_preset("agard_ct5")->value;
  forced.mesh.preset = "coarse";
  forced.motion.cycles = 0.05;
  forced.numerics.steps_per_tbar = 64;
  forced.numerics.subiterations = 3;
  forced.numerics.max_iterations = 100;
  out.emplace_back("forced euler", forced);

  sim::Case response = sim::find_preset("open_loop_64a006")->value;
  response.kind = sim::CaseKind::response;
  response.timeline.tbar_end = 10.0;
  out.emplace_back("response theodorsen", response);

  sim::Case transonic = sim::find_preset("fig6")->value;  // NACA 0012 at M 0.85: shocks
  transonic.kind = sim::CaseKind::response;
  transonic.mesh.preset = "coarse";
  transonic.numerics.max_iterations = 200;
  transonic.timeline.tbar_end = 0.3;
  transonic.output.surface_every_tbar = 0.1;
  transonic.output.field_snapshots_tbar = {0.2};
  out.emplace_back("response euler", transonic);

  out.emplace_back("closed_loop theodorsen", [] {
    sim::Case c = sim::find_preset("fig4")->value;
    c.flow.aero_model = sim::AeroModel::theodorsen;
    return c;
  }());
  sim::Case loop = sim::find_preset("fig6")->value;
  loop.mesh.preset = "coarse";
  loop.numerics.max_iterations = 200;
  loop.timeline.tbar_end = 0.5;
  out.emplace_back("closed_loop euler", loop);

  sim::Case flutter = sim::find_preset("open_loop_64a006")->value;
  flutter.kind = sim::CaseKind::flutter;
  flutter.flow.aero_model = sim::AeroModel::theodorsen;
  out.emplace_back("flutter theodorsen", flutter);
  sim::Case sweep = flutter;
  sweep.kind = sim::CaseKind::flutter_sweep;
  sweep.sweep.mach = {0.5, 0.7};
  out.emplace_back("flutter_sweep theodorsen", sweep);

  sim::Case map = sim::find_preset("fig4")->value;
  map.kind = sim::CaseKind::suppression_map;
  map.timeline.tbar_end = 20.0;
  map.map.aero_model = sim::AeroModel::theodorsen;
  map.map.beta_max_deg = {1.0, 2.0};
  map.map.sample_period_tau = {map.controller.sample_period_tau};
  out.emplace_back("suppression_map theodorsen", map);
  return out;
}

/// The results of fast_cases(), computed once for the tests of this file.
const std::vector<std::pair<std::string, sim::RunResult>>& fast_results() {
  static const std::vector<std::pair<std::string, sim::RunResult>> results = [] {
    std::vector<std::pair<std::string, sim::RunResult>> r;
    for (const auto& [name, c] : fast_cases())
      r.emplace_back(name, flutterlab::runs::run_case(sim::ValidatedCase::validate(c)));
    return r;
  }();
  return results;
}

/// Every name engine/ gives a figure with a literal: r.set("name", ...), or v("name", field) and
/// v.required("name", field) in the serializer of the typed results (engine/runs/result_fields.cpp).
std::set<std::string> literal_summary_names() {
  std::set<std::string> names;
  const std::regex set_re(R"((?:\.set|\bv|\bv\.required)\(\"([a-z0-9_]+)\")");
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(std::string(FLUTTERLAB_SOURCE_DIR) + "/engine")) {
    if (entry.path().extension() != ".cpp") continue;
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    for (std::sregex_iterator m(s.begin(), s.end(), set_re), end; m != end; ++m) names.insert((*m)[1]);
  }
  return names;
}

}  // namespace

TEST(ResultViews, EveryKindIsCoveredByTheFastCases) {
  std::set<sim::CaseKind> kinds;
  for (const auto& [name, r] : fast_results()) kinds.insert(r.kind);
  EXPECT_EQ(kinds.size(), 7u) << "a kind without a fast case here";
}

TEST(ResultViews, EveryTableOfEveryKindDeclaresAViewOfItsOwnColumns) {
  std::set<std::string> tables_seen;
  for (const auto& [name, r] : fast_results()) {
    for (const sim::ResultTable& t : r.tables) {
      tables_seen.insert(t.name);
      SCOPED_TRACE(name + ", table " + t.name);
      ASSERT_FALSE(t.views.empty());
      auto has = [&](const std::string& c) {
        return std::find(t.columns.begin(), t.columns.end(), c) != t.columns.end();
      };
      for (const sim::TableView& v : t.views) {
        SCOPED_TRACE(v.title);
        EXPECT_FALSE(v.title.empty());
        EXPECT_TRUE(v.style == "lines" || v.style == "points" || v.style == "map") << v.style;
        EXPECT_TRUE(has(v.x.column)) << v.x.column;
        EXPECT_FALSE(v.x.label.empty());
        ASSERT_FALSE(v.y.empty());
        for (const sim::PlotAxis& a : v.y) EXPECT_TRUE(has(a.column) && !a.label.empty()) << a.column;
        for (const sim::PlotAxis& a : v.values) EXPECT_TRUE(has(a.column) && !a.label.empty()) << a.column;
        if (v.style == "map") {
          EXPECT_FALSE(v.values.empty());
        }
        if (!v.series_column.empty()) {
          EXPECT_TRUE(has(v.series_column)) << v.series_column;
        }
        if (!v.frame_column.empty()) {
          EXPECT_TRUE(has(v.frame_column)) << v.frame_column;
        }
        for (const sim::PlotMark& m : v.marks) {
          EXPECT_FALSE(m.label.empty());
          EXPECT_TRUE(!m.x_summary.empty() || !m.y_summary.empty() || !m.x_table.empty())
              << m.label << ": a mark at nothing";
          for (const std::string& s : {m.x_summary, m.y_summary}) {
            if (!s.empty()) {
              EXPECT_NE(sim::find_summary_field(s), nullptr) << s << " is no summary figure";
            }
          }
          if (!m.x_table.empty()) {
            EXPECT_FALSE(v.frame_column.empty())
                << m.label << ": a mark from another table on a view without frames";
            const sim::ResultTable* other = r.table(m.x_table);
            ASSERT_NE(other, nullptr) << m.x_table;
            EXPECT_NE(std::find(other->columns.begin(), other->columns.end(), m.x_column),
                      other->columns.end());
          }
        }
      }
    }
  }
  for (const char* t : {"surface", "convergence", "shocks", "surface_history", "samples", "v_g", "k_method",
                        "flutter_sweep", "map"})
    EXPECT_TRUE(tables_seen.count(t)) << "no fast case produced the table " << t;
}

// The Euler flutter search's table of trial responses (its own case: a dozen short coarse responses).
TEST(ResultViews, AnEulerFlutterSearchDrawsItsTrialsWithTheFlutterPoint) {
  sim::Case c = sim::find_preset("open_loop_64a006")->value;
  c.kind = sim::CaseKind::flutter;
  c.flow.aero_model = sim::AeroModel::euler;
  c.mesh.preset = "coarse";
  c.numerics.max_iterations = 200;
  c.timeline.tbar_end = 3.0;
  const sim::RunResult r = flutterlab::runs::run_case(sim::ValidatedCase::validate(c));
  const sim::ResultTable* t = r.table("trials");
  ASSERT_NE(t, nullptr);
  ASSERT_EQ(t->views.size(), 2u);
  EXPECT_EQ(t->views[0].x.column, "ubar");
  EXPECT_EQ(t->views[0].y.at(0).column, "growth_rate_per_tbar");
  EXPECT_EQ(t->views[1].y.at(0).column, "frequency_ratio");
  ASSERT_FALSE(t->views[0].marks.empty());
  EXPECT_EQ(t->views[0].marks[0].x_summary, "flutter_ubar");
  EXPECT_TRUE(std::isfinite(r.number("flutter_ubar")));
  for (const auto& entry : r.summary) EXPECT_NE(sim::find_summary_field(entry.first), nullptr) << entry.first;
}

TEST(ResultViews, TheFlutterTablesAreVgAndVfPerModeWithTheFlutterPointMarked) {
  for (const auto& [name, r] : fast_results()) {
    if (r.kind != sim::CaseKind::flutter) continue;
    for (const char* table : {"v_g", "k_method"}) {
      const sim::ResultTable* t = r.table(table);
      ASSERT_NE(t, nullptr) << table;
      ASSERT_EQ(t->views.size(), 2u);
      const sim::TableView& vg = t->views[0];
      const sim::TableView& vf = t->views[1];
      EXPECT_EQ(vg.x.column, "ubar");
      EXPECT_EQ(vg.y.at(0).column, "damping_g");
      EXPECT_EQ(vf.x.column, "ubar");
      EXPECT_EQ(vf.y.at(0).column, "frequency_ratio");
      EXPECT_EQ(vg.series_column, "mode");
      ASSERT_FALSE(vg.marks.empty());
      EXPECT_EQ(vg.marks[0].x_summary, "flutter_ubar");
      EXPECT_EQ(vg.marks[0].y_value, 0.0);
      EXPECT_EQ(vf.marks.at(0).y_summary, "flutter_frequency_ratio");
      EXPECT_TRUE(std::isfinite(r.number("flutter_ubar")));
    }
  }
}

TEST(SummaryFields, EverySummaryFigureAnyKindSetsHasAUnitAndADescription) {
  std::set<std::string> produced = literal_summary_names();
  EXPECT_GE(produced.size(), 60u) << "the scan of engine/ for set(\"name\") and v(\"name\") found too little";
  for (const auto& [name, r] : fast_results())
    for (const auto& entry : r.summary) {
      produced.insert(entry.first);
      EXPECT_NE(sim::find_summary_field(entry.first), nullptr)
          << name << " sets " << entry.first << ", which engine/simulation/summary_fields.cpp does not list";
    }
  for (const std::string& n : literal_summary_names())
    EXPECT_NE(sim::find_summary_field(n), nullptr) << "engine/ sets " << n << ", not in summary_fields.cpp";
  std::set<std::string> listed;
  for (const sim::SummaryField& f : sim::summary_fields()) {
    EXPECT_TRUE(listed.insert(f.name).second) << f.name << " is listed twice";
    EXPECT_TRUE(produced.count(f.name)) << f.name << " is listed but no kind sets it";
    EXPECT_GT(f.description.size(), 10u) << f.name;
  }
}

TEST(SummaryFields, ThePapersPublishedFiguresOfThePresetsAreSummaryFiguresOfTheirKind) {
  std::size_t n = 0;
  for (const sim::Preset& p : sim::presets())
    for (const sim::PublishedFigure& f : p.paper) {
      ++n;
      EXPECT_NE(sim::find_summary_field(f.summary), nullptr) << p.name << ": " << f.summary;
      EXPECT_FALSE(f.source.empty()) << p.name << ": " << f.summary;
      EXPECT_EQ(p.value.kind, sim::CaseKind::closed_loop) << p.name;
    }
  EXPECT_GE(n, 6u) << "figs. 3-8 say at least whether the loop suppresses flutter";
  const sim::Preset* fig4 = sim::find_preset("fig4");
  ASSERT_NE(fig4, nullptr);
  bool window = false;
  for (const sim::PublishedFigure& f : fig4->paper)
    window = window || (f.summary == "tbar_half_end" && f.value == 28.0);
  EXPECT_TRUE(window) << "fig4: the paper averages the power between tbar 16.6 and 28";
}

// output.surface_every_tbar and output.field_snapshots_tbar on an Euler response: Cp(x/c) in blocks
// of one surface each at the sampled instants, and one flow field at the asked instant.
TEST(FlowPictures, AnEulerResponseKeepsTheSurfaceAtTheSampledInstantsAndTheSnapshot) {
  const sim::RunResult* r = nullptr;
  for (const auto& [name, x] : fast_results())
    if (name == "response euler") r = &x;
  ASSERT_NE(r, nullptr);
  const sim::ResultTable* s = r->table("surface_history");
  ASSERT_NE(s, nullptr);
  ASSERT_EQ(s->columns, (std::vector<std::string>{"tbar", "x_over_c", "cp", "upper"}));
  std::vector<double> frames;
  std::vector<std::size_t> sizes;
  for (const auto& row : s->rows) {
    if (frames.empty() || row[0] != frames.back()) frames.push_back(row[0]), sizes.push_back(0);
    ++sizes.back();
    EXPECT_TRUE(std::isfinite(row[2]));
    EXPECT_GE(row[1], -1e-9);
    EXPECT_LE(row[1], 1.0 + 1e-9);
  }
  ASSERT_GE(frames.size(), 3u);  // tbar 0, 0.1, 0.2 and (the last step) 0.3
  EXPECT_LE(frames.size(), 4u);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    EXPECT_GE(frames[k] + 1e-9, 0.1 * static_cast<double>(k))
        << "the first recorded step at or after each instant";
    EXPECT_EQ(sizes[k], sizes[0]) << "one whole surface per instant";
  }
  ASSERT_EQ(r->snapshots.size(), 1u);
  const sim::FieldSnapshot& f = r->snapshots[0];
  EXPECT_GE(f.tbar + 1e-9, 0.2);
  EXPECT_LT(f.tbar, 0.3);
  EXPECT_EQ(f.field.mach.size(), static_cast<std::size_t>(f.field.ni) * f.field.nj);
  double peak = 0.0;
  for (double m : f.field.mach) peak = std::max(peak, m);
  EXPECT_GT(peak, 1.0) << "M 0.85 about a NACA 0012: a supersonic pocket";
}

// output.history_stride thins what the result carries, after the analysis: every summary figure is
// the same to the bit at any stride, the history is every stride-th row of the full one (the first
// and the last always), and the shocks are kept at the history's instants and at the surface's.
TEST(HistoryStride, NoSummaryFigureDependsOnTheStride) {
  for (const auto& [name, c] : fast_cases()) {
    const sim::RunResult* full = nullptr;
    for (const auto& [n, r] : fast_results())
      if (n == name) full = &r;
    ASSERT_NE(full, nullptr);
    if (!full->history) continue;
    for (int stride : {7, 100000}) {
      sim::Case thinned_case = c;
      thinned_case.output.history_stride = stride;
      const sim::RunResult r = flutterlab::runs::run_case(sim::ValidatedCase::validate(thinned_case));
      ASSERT_EQ(r.summary.size(), full->summary.size()) << name;
      for (std::size_t k = 0; k < r.summary.size(); ++k) {
        const auto& [figure, value] = r.summary[k];
        const double* a = std::get_if<double>(&value);
        const double* b = std::get_if<double>(&full->summary[k].second);
        if (a && b && std::isnan(*a) && std::isnan(*b)) continue;
        EXPECT_TRUE(value == full->summary[k].second) << name << ", stride " << stride << ": " << figure;
      }
      const sim::TimeHistory& h = *r.history;
      const sim::TimeHistory& f = *full->history;
      std::size_t expected = 0;
      for (std::size_t i = 0; i < f.size(); ++i) expected += i % stride == 0 || i + 1 == f.size();
      ASSERT_EQ(h.size(), expected) << name << ", stride " << stride;
      for (std::size_t i = 0, w = 0; i < f.size(); ++i) {
        if (!(i % stride == 0 || i + 1 == f.size())) continue;
        const auto mine = h.columns(), theirs = f.columns();
        for (std::size_t col = 0; col < mine.size(); ++col) {
          const double x = (*mine[col].second)[w], y = (*theirs[col].second)[i];
          EXPECT_TRUE(x == y || (std::isnan(x) && std::isnan(y)))
              << name << ": " << mine[col].first << " row " << i;
        }
        ++w;
      }
      const sim::ResultTable* shocks = r.table("shocks");
      if (shocks == nullptr) continue;
      std::set<double> instants(h.tbar.begin(), h.tbar.end());
      if (const sim::ResultTable* surface = r.table("surface_history"))
        for (const auto& row : surface->rows) instants.insert(row[0]);
      for (const auto& row : shocks->rows)
        EXPECT_EQ(instants.count(row[0]), 1u) << name << ": shocks at " << row[0];
      std::set<double> kept_shocks, all_shocks;
      for (const auto& row : shocks->rows) kept_shocks.insert(row[0]);
      if (const sim::ResultTable* all = full->table("shocks"))
        for (const auto& row : all->rows) all_shocks.insert(row[0]);
      const sim::ResultTable* surface = r.table("surface_history");
      for (const auto& row : surface ? surface->rows : std::vector<std::vector<double>>{}) {
        if (all_shocks.count(row[0]) == 0) continue;
        EXPECT_EQ(kept_shocks.count(row[0]), 1u)
            << name << ": the surface at " << row[0] << " marks its shocks";
      }
    }
  }
}

TEST(FlowPictures, TheResultsSizeLimitIsCheckedOnAdmission) {
  sim::Case c = sim::find_preset("fig6")->value;
  auto blames = [](const sim::Case& x, const std::string& field) {
    for (const flutterlab::InputError& e : sim::validate(x))
      if (e.field == field) return true;
    return false;
  };
  c.output.field_snapshots_tbar = std::vector<double>(13, 1.0);
  EXPECT_TRUE(blames(c, "output.field_snapshots_tbar"));
  c.output.field_snapshots_tbar = std::vector<double>(12, 1.0);
  EXPECT_FALSE(blames(c, "output.field_snapshots_tbar"));
  c.mesh.ni = 200;
  c.mesh.nj = 100;  // 20,000 nodes
  EXPECT_TRUE(blames(c, "output.field_snapshots_tbar"));
  c.timeline.tbar_end = 40.0;
  c.output.surface_every_tbar = 0.05;  // 800 instants: widened to 400
  EXPECT_DOUBLE_EQ(sim::surface_interval_tbar(c), 0.1);
  c.output.surface_every_tbar = 0.5;
  EXPECT_DOUBLE_EQ(sim::surface_interval_tbar(c), 0.5);
  c.output.surface_every_tbar = 0.0;
  EXPECT_EQ(sim::surface_interval_tbar(c), 0.0);
}
