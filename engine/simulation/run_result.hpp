#pragma once
// What a run returns (docs/design.md 5): summary figures, time histories, tables.
// Plain data; server/json/result_json turns it into JSON and CSV.
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "engine/case/case.hpp"

namespace flutterlab::simulation {

/// Time histories as columns of equal length. tbar = omega_alpha t / (2 pi); angles in degrees;
/// power_coefficient = Ch d(beta)/d(tbar) with beta in radians.
struct TimeHistory {
  std::vector<double> tbar, xi, alpha_deg, beta_deg, beta_cmd_deg, cl, cm, ch, sensor, power_coefficient;
  int step_stride = 1;  // time steps between rows (1 but for runs beyond CoupledRunOptions::max_history_rows)

  std::size_t size() const { return tbar.size(); }
  /// Column names in the contract's order, paired with the columns.
  template <class History>
  static auto columns_of(History& h) {
    using Column = decltype(&h.tbar);
    return std::vector<std::pair<const char*, Column>>{{"tbar", &h.tbar},
                                                       {"xi", &h.xi},
                                                       {"alpha_deg", &h.alpha_deg},
                                                       {"beta_deg", &h.beta_deg},
                                                       {"beta_cmd_deg", &h.beta_cmd_deg},
                                                       {"cl", &h.cl},
                                                       {"cm", &h.cm},
                                                       {"ch", &h.ch},
                                                       {"sensor", &h.sensor},
                                                       {"power_coefficient", &h.power_coefficient}};
  }
  std::vector<std::pair<const char*, const std::vector<double>*>> columns() const {
    return columns_of(*this);
  }
  std::vector<std::pair<const char*, std::vector<double>*>> columns() { return columns_of(*this); }
};

/// One axis of a table view: the column drawn on it, its label and unit for people.
struct PlotAxis {
  std::string column;     // a column of the table
  std::string label;      // "Ubar", "damping g", "x/c"
  std::string unit;       // "" for nondimensional figures, "deg", "tbar", ...
  bool log = false;       // a logarithmic scale (a residual)
  bool inverted = false;  // drawn upside down (pressure coefficient, negative up)
};

/// A mark on a table view at summary figures of the same result: a point at (x, y), a vertical line
/// at x when there is no y, a horizontal line at y when there is no x; or, on a view drawn frame by
/// frame, a vertical line from another table's row at the frame.
struct PlotMark {
  std::string label;              // "flutter", "static divergence (flap held)", "hinge"
  std::string x_summary;          // the summary figure giving x, or empty
  std::string y_summary;          // the summary figure giving y, or empty for y_value
  std::optional<double> y_value;  // a fixed y (zero damping at the flutter point)
  // Views with a frame_column: a vertical line at x_column of the row of table x_table whose first
  // column is the frame's value (the shock positions of the "shocks" table at that tbar).
  std::string x_table, x_column;
};

/// How a table is drawn, declared with the table by whoever makes it (the page does not guess
/// from column positions): `lines` or `points` of the y columns against x, one series per
/// distinct value of series_column when set (a mode, a surface side); `map`: cells over x and
/// the first y, coloured by one of `values`.
struct TableView {
  std::string title;
  std::string style = "lines";  // "lines", "points", "map"
  PlotAxis x;
  std::vector<PlotAxis> y;
  std::string series_column;     // "mode": one series per value
  std::string series_label;      // "mode": series named "mode 0", "mode 1", ...
  std::string frame_column;      // "tbar": rows come in blocks, one per value; one block is drawn at a time
  std::vector<PlotAxis> values;  // map: the columns a cell can be coloured by
  std::vector<PlotMark> marks;
};

/// A named table, e.g. the surface Cp of a steady run, a V-g table, or a sweep's points.
struct ResultTable {
  std::string name;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;  // each row has columns.size() values
  std::vector<TableView> views = {};      // at least one for every table a kind produces
};

/// A flow field on the structured O-mesh (ni points around, periodic; nj rings from the airfoil
/// out), node by node (index j * ni + i): positions in chords, primitive variables nondimensional
/// (docs/design.md 2). The final field goes to VTK only; snapshots (FieldSnapshot) are in the JSON.
struct FlowField {
  int ni = 0, nj = 0;
  std::vector<double> x, y, density, u, v, pressure, mach, cp;
};

/// One point of the surface pressure distribution.
struct SurfacePressurePoint {
  double x_over_c = 0.0;
  double cp = 0.0;
  bool upper = true;
};

/// A flow field at one instant of a run.
struct FieldSnapshot {
  double tbar = 0.0;
  FlowField field;
};

using SummaryValue = std::variant<double, bool, std::string>;

struct RunResult {
  CaseKind kind = CaseKind::steady;
  std::vector<std::pair<std::string, SummaryValue>> summary;  // in the order they were set
  std::optional<TimeHistory> history;
  std::vector<ResultTable> tables;
  std::vector<std::string> notes;        // warnings and remarks for the user
  std::optional<FlowField> field;        // the final flow field of Euler runs
  std::vector<FieldSnapshot> snapshots;  // Euler runs: fields at output.field_snapshots_tbar

  void set(const std::string& name, SummaryValue value) {
    for (auto& [n, v] : summary)
      if (n == name) {
        v = std::move(value);
        return;
      }
    summary.emplace_back(name, std::move(value));
  }
  const SummaryValue* find(const std::string& name) const {
    for (const auto& [n, v] : summary)
      if (n == name) return &v;
    return nullptr;
  }
  /// A summary value as a number: a double as it is, a bool as 1 or 0; NaN when absent or a string.
  double number(const std::string& name) const {
    const SummaryValue* v = find(name);
    if (v == nullptr) return std::numeric_limits<double>::quiet_NaN();
    if (const bool* b = std::get_if<bool>(v)) return *b ? 1.0 : 0.0;
    if (const double* d = std::get_if<double>(v)) return *d;
    return std::numeric_limits<double>::quiet_NaN();
  }
  const ResultTable* table(const std::string& name) const {
    for (const ResultTable& t : tables)
      if (t.name == name) return &t;
    return nullptr;
  }
};

}  // namespace flutterlab::simulation
