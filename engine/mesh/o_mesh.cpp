#include "engine/mesh/o_mesh.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "engine/core/errors.hpp"

namespace flutterlab::mesh {

std::optional<OMeshOptions> find_o_mesh_preset(std::string_view name) {
  OMeshOptions o;
  if (name == "coarse") {
    o.ni = 64;
    o.nj = 16;
  } else if (name == "paper") {
    o.ni = 128;
    o.nj = 32;
  } else if (name == "fine") {
    o.ni = 256;
    o.nj = 64;
  } else {
    return std::nullopt;
  }
  return o;
}

OMeshOptions o_mesh_preset(const std::string& name) {
  if (const std::optional<OMeshOptions> o = find_o_mesh_preset(name)) return *o;
  throw InvalidInput("mesh.preset", "unknown mesh preset '" + name + "': use coarse, paper or fine");
}

std::vector<InputError> check_o_mesh_size(int ni, int nj) {
  std::vector<InputError> errors;
  if (ni < min_o_mesh_ni || ni % 2 != 0)
    errors.push_back({"mesh.ni", "need an even number of points around, >= " + std::to_string(min_o_mesh_ni) +
                                     ", got " + std::to_string(ni)});
  if (nj < min_o_mesh_nj)
    errors.push_back(
        {"mesh.nj", "need at least " + std::to_string(min_o_mesh_nj) + " rings, got " + std::to_string(nj)});
  return errors;
}

namespace {

// Angles t_i (0 at the TE, pi at the LE, 2 pi back at the TE) with a point density that is the
// cosine law's plus bumps at the hinge on both surfaces, and a floor on the LE/TE spacing.
std::vector<double> surface_angles(const OMeshOptions& o) {
  const int n_fine = 20000;
  const double t_h = std::acos(std::clamp(2.0 * o.hinge_x_over_c - 1.0, -1.0, 1.0));
  const bool hinge = o.hinge_x_over_c > 0.0 && o.hinge_x_over_c < 1.0;
  // Density in t: cosine spacing is uniform in t; the floor limits 1/density where dx/dt -> 0.
  auto density = [&](double t) {
    // Near the TE the cosine law's spacing 0.5 |sin t| dt shrinks to zero: cap the density there so
    // the spacing stays above the floor (the LE keeps its spacing through y ~ sqrt(x)).
    const double dsdt = std::cos(t) > 0.0 ? 0.5 * std::abs(std::sin(t)) : 1.0;
    // With the trailing edge's fan the floor scales with the points around, from its value at
    // the paper mesh's 128, so the whole family refines at the edges.
    constexpr double floor_ni = 128.0;
    const double floor =
        o.trailing_edge_fan_chords > 0.0 ? o.le_te_spacing_floor * floor_ni / o.ni : o.le_te_spacing_floor;
    double w = std::min(1.0, dsdt * (2.0 * pi / o.ni) / floor);
    if (hinge)
      for (double th : {t_h, 2.0 * pi - t_h}) w += 1.0 * std::exp(-std::pow((t - th) / 0.10, 2));
    return w;
  };
  std::vector<double> cum(n_fine + 1, 0.0);
  for (int k = 0; k < n_fine; ++k) {
    const double t = 2.0 * pi * (k + 0.5) / n_fine;
    cum[k + 1] = cum[k] + density(t);
  }
  std::vector<double> t(o.ni);
  for (int i = 0; i < o.ni; ++i) {
    const double target = cum[n_fine] * i / o.ni;
    const auto it = std::lower_bound(cum.begin(), cum.end(), target);
    const int k = std::max<int>(1, static_cast<int>(it - cum.begin()));
    const double f = (target - cum[k - 1]) / (cum[k] - cum[k - 1]);
    t[i] = 2.0 * pi * (k - 1 + f) / n_fine;
  }
  return t;
}

// Geometric growth ratio r with h0 (r^n - 1) / (r - 1) = length.
double growth_ratio(double h0, int n, double length) {
  double lo = 1.0 + 1e-9, hi = 3.0;
  for (int it = 0; it < 200; ++it) {
    const double r = 0.5 * (lo + hi);
    const double L = h0 * (std::pow(r, n) - 1.0) / (r - 1.0);
    (L > length ? hi : lo) = r;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

OMesh make_o_mesh(const geometry::Airfoil& airfoil, const OMeshOptions& o) {
  if (std::vector<InputError> errors = check_o_mesh_size(o.ni, o.nj); !errors.empty())
    throw InvalidInput(std::move(errors));
  OMesh m;
  m.ni_ = o.ni;
  m.nj_ = o.nj;
  m.farfield_radius_ = o.farfield_chords;
  m.nodes_.resize(static_cast<std::size_t>(o.ni) * o.nj);
  m.distance_fraction_.resize(m.nodes_.size());

  // 1. Surface points: lower surface for t in (0, pi), upper for (pi, 2 pi).
  const std::vector<double> t = surface_angles(o);
  std::vector<Vec2> s(o.ni);
  for (int i = 0; i < o.ni; ++i) {
    const double x = 0.5 * (1.0 + std::cos(t[i]));
    s[i] = i == 0 ? Vec2(1.0, 0.0) : airfoil.surface(x, t[i] > pi);
  }
  s[0] = airfoil.surface(1.0, true);
  // 2. Outward unit normals from the neighbours (periodic); at the TE the bisector.
  std::vector<Vec2> nrm(o.ni);
  for (int i = 0; i < o.ni; ++i) {
    const Vec2 d = s[(i + 1) % o.ni] - s[(i - 1 + o.ni) % o.ni];
    nrm[i] = Vec2(-d.y(), d.x()).normalized();  // i runs clockwise: (-dy, dx) points outward
  }
  // 2b. The trailing edge's fan: a line leaving the surface at arc length a < L from the trailing
  //     edge leaves at the angle a / L of the way from the bisector (the trailing edge's own
  //     direction) to its surface normal.
  if (o.trailing_edge_fan_chords > 0.0) {
    const double L = o.trailing_edge_fan_chords;
    const Vec2 bisector = nrm[0];
    auto turned = [&](const Vec2& n, double a) -> Vec2 {
      const double full = std::atan2(bisector.x() * n.y() - bisector.y() * n.x(), bisector.dot(n));
      return Eigen::Rotation2Dd(full * a / L) * bisector;
    };
    double lower = 0.0, upper = 0.0;  // arc lengths from the trailing edge along each surface
    for (int k = 1; k < o.ni / 2; ++k) {
      const int ku = o.ni - k;
      lower += (s[k] - s[k - 1]).norm();
      upper += (s[(ku + 1) % o.ni] - s[ku]).norm();
      if (lower >= L && upper >= L) break;
      if (lower < L) nrm[k] = turned(nrm[k], lower);
      if (upper < L) nrm[ku] = turned(nrm[ku], upper);
    }
  }
  // 3. Ray distances: geometric growth.
  const Vec2 centre(0.5, 0.0);
  const double h0 = 0.6 / o.ni;
  // 4. Far-field points equally spaced in angle, clockwise from downstream.
  for (int i = 0; i < o.ni; ++i) {
    const double phi = -2.0 * pi * i / o.ni;
    const Vec2 f = centre + o.farfield_chords * Vec2(std::cos(phi), std::sin(phi));
    const double L = (f - s[i]).norm();
    const double r = growth_ratio(h0, o.nj - 1, L);
    double d = 0.0, step = h0;
    for (int j = 0; j < o.nj; ++j) {
      const double frac = d / L;
      // Normal marching near the wall, blending into the straight ray to the far-field point.
      const double b = 1.0 - std::exp(-d / 0.6);
      const Vec2 near = s[i] + d * nrm[i];
      const Vec2 ray = s[i] + frac * (f - s[i]);
      const Vec2 p = j == o.nj - 1 ? f : Vec2((1.0 - b) * near + b * ray);
      m.nodes_[m.node(i, j)] = p;
      m.distance_fraction_[m.node(i, j)] = j == o.nj - 1 ? 1.0 : frac;
      d += step;
      step *= r;
    }
  }
  return m;
}

OMesh coarsen_o_mesh(const OMesh& fine, std::vector<int>& fine_i, std::vector<int>& fine_j) {
  const int nic = fine.ni() / 2, njc = (fine.nj() - 1) / 2 + 1 + ((fine.nj() - 1) % 2);
  fine_i.resize(nic);
  fine_j.resize(njc);
  for (int i = 0; i < nic; ++i) fine_i[i] = 2 * i;
  for (int j = 0; j < njc; ++j) fine_j[j] = j == njc - 1 ? fine.nj() - 1 : 2 * j;
  OMesh c;
  c.ni_ = nic;
  c.nj_ = njc;
  c.farfield_radius_ = fine.farfield_radius_;
  c.nodes_.resize(static_cast<std::size_t>(nic) * njc);
  c.distance_fraction_.resize(c.nodes_.size());
  for (int j = 0; j < njc; ++j)
    for (int i = 0; i < nic; ++i) {
      c.nodes_[c.node(i, j)] = fine.nodes_[fine.node(fine_i[i], fine_j[j])];
      c.distance_fraction_[c.node(i, j)] = fine.distance_fraction_[fine.node(fine_i[i], fine_j[j])];
    }
  return c;
}

double cell_area(const OMesh& mesh, const std::vector<Vec2>& x, int i, int j) {
  const Vec2& a = x[mesh.node(i, j)];
  const Vec2& b = x[mesh.node(i + 1, j)];
  const Vec2& c = x[mesh.node(i + 1, j + 1)];
  const Vec2& d = x[mesh.node(i, j + 1)];
  const Vec2 p = c - a, q = d - b;
  return 0.5 * (p.x() * q.y() - p.y() * q.x());
}

double min_cell_area(const OMesh& mesh, const std::vector<Vec2>& x) {
  double best = 1e300;
  for (int j = 0; j + 1 < mesh.nj(); ++j)
    for (int i = 0; i < mesh.ni(); ++i) best = std::min(best, cell_area(mesh, x, i, j));
  return best;
}

}  // namespace flutterlab::mesh
