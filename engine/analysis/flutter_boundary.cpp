#include "engine/analysis/flutter_boundary.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/linear_aero/wagner_finite_state.hpp"
#include "engine/simulation/table_views.hpp"

namespace flutterlab::analysis {

std::vector<simulation::TableView> vg_vf_views(const std::string& method, const std::string& style) {
  using simulation::axis;
  simulation::TableView vg =
      simulation::plot_view("V-g (" + method + "): damping against Ubar", axis("ubar", "Ubar = U / (b ω_α)"),
                            {axis("damping_g", "damping g")}, style);
  simulation::TableView vf =
      simulation::plot_view("V-f (" + method + "): frequency ratio against Ubar",
                            axis("ubar", "Ubar = U / (b ω_α)"), {axis("frequency_ratio", "ω / ω_α")}, style);
  for (simulation::TableView* v : {&vg, &vf}) {
    v->series_column = "mode";
    v->series_label = "mode";
  }
  vg.marks = {simulation::point_mark("flutter", "flutter_ubar", 0.0)};
  vf.marks = {simulation::point_mark("flutter", "flutter_ubar", "flutter_frequency_ratio")};
  for (simulation::TableView* v : {&vg, &vf})
    v->marks.push_back(simulation::x_line_mark("static divergence (flap held)", "divergence_ubar_flap_held"));
  return {vg, vf};
}

TheodorsenFlutter compute_theodorsen_flutter(const structure::SectionParameters& s, bool with_tables,
                                             int n_dof) {
  TheodorsenFlutter out;
  linear_aero::FlutterOptions o;
  o.n_dof = n_dof;
  const linear_aero::KMethodResult k = linear_aero::solve_flutter_k_method(s, o);
  out.exact = k.flutter;
  for (const linear_aero::KMethodPoint& p : k.branches)
    if (std::isfinite(p.ubar)) out.largest_ubar_scanned = std::max(out.largest_ubar_scanned, p.ubar);
  linear_aero::FlutterOptions oj = o;
  oj.lift = linear_aero::jones_lift_deficiency();
  out.jones = linear_aero::solve_flutter_k_method(s, oj).flutter;
  if (!with_tables) return out;

  out.k_table.name = "k_method";
  out.k_table.columns = {"mode", "reduced_frequency", "ubar", "damping_g", "frequency_ratio"};
  for (const linear_aero::KMethodPoint& p : k.branches)
    if (std::isfinite(p.ubar))
      out.k_table.rows.push_back(
          {static_cast<double>(p.mode), p.reduced_frequency, p.ubar, p.damping_g, p.frequency_ratio});
  out.k_table.views = vg_vf_views("k-method", "points");
  const double top = out.exact.found ? 1.5 * out.exact.ubar : 10.0;
  std::vector<double> ubars;
  const int n = 60;
  for (int i = 0; i < n; ++i) ubars.push_back(0.1 * top / 1.5 + (top - 0.1 * top / 1.5) * i / (n - 1));
  out.vg_table.name = "v_g";
  out.vg_table.columns = {"mode", "ubar", "damping_g", "frequency_ratio", "reduced_frequency"};
  for (const linear_aero::PkPoint& p : linear_aero::solve_flutter_pk(s, ubars, o))
    out.vg_table.rows.push_back(
        {static_cast<double>(p.mode), p.ubar, p.damping_g, p.frequency_ratio, p.reduced_frequency});
  out.vg_table.views = vg_vf_views("p-k", "lines");
  return out;
}

double jones_time_domain_flutter_ubar(const structure::SectionParameters& s, double ubar_max,
                                      structure::FlapMode flap) {
  auto growth = [&](double ubar) {
    const linear_aero::JonesSectionSystem sys(s, ubar, flap);
    Eigen::EigenSolver<Eigen::MatrixXd> eig(sys.A(), false);
    double g = -std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < eig.eigenvalues().size(); ++i)
      if (eig.eigenvalues()(i).imag() > 1e-9) g = std::max(g, eig.eigenvalues()(i).real());
    return g;
  };
  double lo = 0.05, hi = 0.0;
  for (double u = 0.05; u <= ubar_max; u += 0.02) {
    if (growth(u) > 0.0) {
      hi = u;
      break;
    }
    lo = u;
  }
  if (hi == 0.0) return 0.0;
  for (int it = 0; it < 200 && hi - lo > 1e-13 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (growth(mid) > 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

namespace {

/// The trials sorted by Ubar, and in it the crossing: the lowest unstable trial `hi` and the trial
/// below it `hi - 1` (stable). hi is 0 when every trial is unstable, size() when none is.
struct SortedTrials {
  std::vector<BracketTrial> by_ubar;
  std::size_t hi = 0;
  explicit SortedTrials(const std::vector<BracketTrial>& trials) : by_ubar(trials) {
    std::sort(by_ubar.begin(), by_ubar.end(),
              [](const BracketTrial& a, const BracketTrial& b) { return a.ubar < b.ubar; });
    hi = by_ubar.size();
    for (std::size_t i = 0; i < by_ubar.size(); ++i)
      if (by_ubar[i].growth_rate_per_tbar > 0.0) {
        hi = i;
        break;
      }
  }
  bool bracketed() const { return hi > 0 && hi < by_ubar.size(); }
};

/// The zero of the secant between a stable `lo` and an unstable `hi`.
double secant_zero(const BracketTrial& lo, const BracketTrial& hi) {
  const double glo = lo.growth_rate_per_tbar, ghi = hi.growth_rate_per_tbar;
  return (lo.ubar * ghi - hi.ubar * glo) / (ghi - glo);
}

/// The zero in [lo, hi] of the polynomial through `points` (Newton's divided differences; two of
/// the points are lo and hi, so it changes sign between them), by bisection to round-off.
double interpolated_zero(const BracketTrial& lo, const BracketTrial& hi,
                         const std::vector<BracketTrial>& points) {
  const std::size_t n = points.size();
  std::vector<double> c(n);
  for (std::size_t i = 0; i < n; ++i) c[i] = points[i].growth_rate_per_tbar;
  for (std::size_t k = 1; k < n; ++k)
    for (std::size_t i = n - 1; i >= k; --i) c[i] = (c[i] - c[i - 1]) / (points[i].ubar - points[i - k].ubar);
  auto p = [&](double u) {
    double v = c[n - 1];
    for (std::size_t i = n - 1; i-- > 0;) v = c[i] + (u - points[i].ubar) * v;
    return v;
  };
  double a = lo.ubar, b = hi.ubar;
  for (int i = 0; i < 200 && b - a > 1e-15 * b; ++i) {
    const double m = 0.5 * (a + b);
    (p(m) > 0.0 ? b : a) = m;
  }
  return 0.5 * (a + b);
}

}  // namespace

BracketResult search_flutter_speed(const ResponseRound& responses, const BracketOptions& options) {
  BracketResult out;
  auto run_round = [&](std::vector<double> ubars) {
    const std::size_t room =
        static_cast<std::size_t>(std::max(0, options.max_evaluations)) - out.trials.size();
    if (ubars.size() > room) ubars.resize(room);
    const std::vector<ResponseEstimate> e = responses(ubars);
    ++out.rounds;
    for (std::size_t i = 0; i < ubars.size(); ++i)
      out.trials.push_back({ubars[i], e[i].growth_rate_per_tbar, e[i].frequency_ratio, e[i].steps_per_tbar,
                            out.rounds, e[i].limit_cycle_alpha_amplitude_deg});
  };
  auto room = [&] { return static_cast<int>(out.trials.size()) < options.max_evaluations; };
  run_round({options.ubar_low, options.ubar_high});
  // Widen until the growth rate changes sign.
  for (;;) {
    const SortedTrials s(out.trials);
    if (s.bracketed() || !room()) break;
    if (s.hi == 0) {  // every trial unstable: lower, down to a fifth of ubar_low
      const double u = s.by_ubar.front().ubar;
      if (!(u > 0.2 * options.ubar_low)) break;
      run_round({0.8 * u, 0.64 * u});
    } else {  // every trial stable: raise
      const double u = s.by_ubar.back().ubar;
      run_round({1.25 * u, 1.5625 * u});
    }
  }
  // Narrow: two speeds about the estimated zero, until the bracket or the estimate is good enough.
  for (;;) {
    const SortedTrials s(out.trials);
    if (!s.bracketed()) return out;
    const BracketTrial& lo = s.by_ubar[s.hi - 1];
    const BracketTrial& hi = s.by_ubar[s.hi];
    const double width = hi.ubar - lo.ubar;
    // The zero of the highest-order interpolation at hand and its error, estimated by its
    // difference to the lower orders': the secant alone; the quadratic with the nearest other
    // trial, against the secant; the cubic with one other trial each side, against both quadratics
    // (a curve that bends differently either side of the zero, as where two modes' growth rates
    // cross, shows there).
    // A neighbour is used only where the growth rate still rises through it (a fit's noise can
    // make trials a few 1e-4 apart disagree in order; a polynomial through those is noise).
    const BracketTrial* below = s.hi >= 2 ? &s.by_ubar[s.hi - 2] : nullptr;
    const BracketTrial* above = s.hi + 1 < s.by_ubar.size() ? &s.by_ubar[s.hi + 1] : nullptr;
    if (below != nullptr && !(below->growth_rate_per_tbar < lo.growth_rate_per_tbar)) below = nullptr;
    if (above != nullptr && !(above->growth_rate_per_tbar > hi.growth_rate_per_tbar)) above = nullptr;
    const double secant = secant_zero(lo, hi);
    double zero = secant;
    double error = std::numeric_limits<double>::infinity();
    if (below != nullptr && above != nullptr) {
      zero = interpolated_zero(lo, hi, {*below, lo, hi, *above});
      error = std::max(std::abs(zero - interpolated_zero(lo, hi, {*below, lo, hi})),
                       std::abs(zero - interpolated_zero(lo, hi, {lo, hi, *above})));
    } else if (below != nullptr || above != nullptr) {
      zero = interpolated_zero(lo, hi, {lo, hi, below != nullptr ? *below : *above});
      error = std::abs(zero - secant);
    }
    // Only the cubic's estimate (two comparisons) may end the search short of a narrow bracket: the
    // quadratic and the secant can agree by chance when the curve bends both ways.
    // And only within a few tolerances: from trials far apart the two quadratics can agree while
    // the cubic is off by more than their difference (the 64A006 from Ubar 2.8: a bracket of 29
    // tolerances, the quadratics within 0.25, the cubic 0.8 tolerances off).
    const double tolerance = options.relative_tolerance * hi.ubar;
    const bool estimate_may_end = below != nullptr && above != nullptr && width <= 16.0 * tolerance;
    if (width <= tolerance || (estimate_may_end && error <= 0.25 * tolerance) || !room()) {
      const double w = (zero - lo.ubar) / width;
      out.found = true;
      out.ubar = zero;
      out.frequency_ratio = lo.frequency_ratio + w * (hi.frequency_ratio - lo.frequency_ratio);
      return out;
    }
    // Two speeds either side of the zero, twice its estimated error away (a quarter of the bracket
    // with no third trial), each at most halfway from the zero to its end of the bracket, so that
    // a zero near one end still moves the other.
    const double d = std::isfinite(error) ? std::max(2.0 * error, 0.25 * tolerance) : 0.25 * width;
    const double a = std::max(zero - d, 0.5 * (lo.ubar + zero)),
                 b = std::min(zero + d, 0.5 * (zero + hi.ubar));
    run_round(b - a > 0.01 * tolerance ? std::vector<double>{a, b} : std::vector<double>{zero});
  }
}

BracketResult bracket_flutter_speed(const std::function<ResponseEstimate(double ubar)>& response,
                                    const BracketOptions& options) {
  return search_flutter_speed(
      [&](const std::vector<double>& ubars) {
        std::vector<ResponseEstimate> e;
        for (double u : ubars) e.push_back(response(u));
        return e;
      },
      options);
}

}  // namespace flutterlab::analysis
