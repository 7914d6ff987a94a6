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
// Illinois false position between a stable `lo` and an unstable `hi`.
template <class Eval>
BracketResult refine_bracket(Eval& eval, BracketTrial lo, BracketTrial hi, const BracketOptions& options,
                             BracketResult& out) {
  // Illinois false position: the retained end's value is halved when it is kept twice in a row.
  double glo = lo.growth_rate_per_tbar, ghi = hi.growth_rate_per_tbar;
  int side = 0;
  while (static_cast<int>(out.trials.size()) < options.max_evaluations &&
         hi.ubar - lo.ubar > options.relative_tolerance * hi.ubar) {
    const double u = (lo.ubar * ghi - hi.ubar * glo) / (ghi - glo);
    const BracketTrial t = eval(u);
    if (t.growth_rate_per_tbar > 0.0) {
      hi = t, ghi = t.growth_rate_per_tbar;
      if (side == -1) glo *= 0.5;
      side = -1;
    } else {
      lo = t, glo = t.growth_rate_per_tbar;
      if (side == 1) ghi *= 0.5;
      side = 1;
    }
  }
  const double w = lo.growth_rate_per_tbar / (lo.growth_rate_per_tbar - hi.growth_rate_per_tbar);
  out.found = true;
  out.ubar = lo.ubar + w * (hi.ubar - lo.ubar);
  out.frequency_ratio = lo.frequency_ratio + w * (hi.frequency_ratio - lo.frequency_ratio);
  return out;
}
}  // namespace

BracketResult bracket_flutter_speed(const std::function<ResponseEstimate(double ubar)>& response,
                                    const BracketOptions& options) {
  BracketResult out;
  auto eval = [&](double u) {
    const ResponseEstimate e = response(u);
    out.trials.push_back({u, e.growth_rate_per_tbar, e.frequency_ratio, e.steps_per_tbar});
    return out.trials.back();
  };
  BracketTrial lo = eval(options.ubar_low);
  if (lo.growth_rate_per_tbar > 0.0) {
    // Unstable already: lower the low end by 20 % steps (down to a fifth of it).
    BracketTrial hi = lo;
    while (lo.growth_rate_per_tbar > 0.0 && lo.ubar > 0.2 * options.ubar_low &&
           static_cast<int>(out.trials.size()) < options.max_evaluations) {
      hi = lo;
      lo = eval(lo.ubar * 0.8);
    }
    if (lo.growth_rate_per_tbar > 0.0) return out;
    return refine_bracket(eval, lo, hi, options, out);
  }
  BracketTrial hi = eval(options.ubar_high);
  while (hi.growth_rate_per_tbar <= 0.0 && static_cast<int>(out.trials.size()) < options.max_evaluations) {
    lo = hi;
    hi = eval(hi.ubar * 1.25);
  }
  if (hi.growth_rate_per_tbar <= 0.0) return out;
  return refine_bracket(eval, lo, hi, options, out);
}

}  // namespace flutterlab::analysis
