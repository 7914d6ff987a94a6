#include "engine/mesh/dual_metrics.hpp"

namespace flutterlab::mesh {

EdgeTopology make_edge_topology(const OMesh& m) {
  EdgeTopology t;
  for (int j = 0; j < m.nj(); ++j)
    for (int i = 0; i < m.ni(); ++i) {
      t.a.push_back(static_cast<int>(m.node(i, j)));
      t.b.push_back(static_cast<int>(m.node(i + 1, j)));
    }
  t.n_i_edges = t.n_edges();
  for (int j = 0; j + 1 < m.nj(); ++j)
    for (int i = 0; i < m.ni(); ++i) {
      t.a.push_back(static_cast<int>(m.node(i, j)));
      t.b.push_back(static_cast<int>(m.node(i, j + 1)));
    }
  return t;
}

namespace {

// Rotation by -90 degrees: the normal to the right of a path segment d.
inline Vec2 right_normal(const Vec2& d) { return {d.y(), -d.x()}; }

// Cell centroids (mean of the four nodes) of cell (i, j) = nodes (i..i+1, j..j+1), at c[j * ni + i],
// for the cells of rows [j0, j1) (c sized by the caller to ni (nj - 1)).
void cell_centroids(const OMesh& m, const std::vector<Vec2>& x, std::vector<Vec2>& c, int j0, int j1) {
  const int ni = m.ni();
  for (int j = j0; j < j1; ++j) {
    const Vec2* row = x.data() + static_cast<std::size_t>(j) * ni;
    const Vec2* up = row + ni;
    for (int i = 0; i < ni; ++i) {
      const int k = i + 1 < ni ? i + 1 : 0;
      c[j * ni + i] = 0.25 * (row[i] + row[k] + up[k] + up[i]);
    }
  }
}

// One segment P -> Q of a dual face, moving linearly from (p0, q0) to (p1, q1) during dt, oriented
// so that right_normal(Q - P) points from a to b (edges) or out of the fluid (boundaries).
struct Segment {
  Vec2 n;    // the normal at the end, or at mid-motion (NormalsAt)
  double s;  // the rate of the area it sweeps
  double f;  // its share of the area of the dual cell on its left at the end: 1/2 side midpoint . normal
};
inline Segment segment(const Vec2& p0, const Vec2& q0, const Vec2& p1, const Vec2& q1, double inv_dt,
                       bool at_end) {
  const Vec2 n_mid = right_normal(0.5 * ((q0 + q1) - (p0 + p1)));
  const Vec2 n1 = right_normal(q1 - p1);
  return {at_end ? n1 : n_mid, 0.5 * ((p1 - p0) + (q1 - q0)).dot(n_mid) * inv_dt, 0.25 * (p1 + q1).dot(n1)};
}
inline Vec2 mid(const std::vector<Vec2>& x, Index a, Index b) { return Vec2(0.5 * (x[a] + x[b])); }

}  // namespace

// Every face of the dual mesh is two segments: an i-edge's (node (i, j) to (i + 1, j)) from the
// centroid of cell (i, j - 1) to the edge's midpoint and on to that of cell (i, j) (one of them
// at the wall and the far field); a j-edge's ((i, j) to (i, j + 1)) from cell (i, j) to the midpoint
// and on to cell (i - 1, j); the wall's and the far field's half edges either side of a node. A
// face's normal and sweep are its segments' sums; a node's dual area sums the segments of its
// faces, in a fixed order: its i-edges (the one from node i - 1 first, but at i = 0 last), its
// j-edges (from the row below first), then its wall or far-field half edges. Sums begin at zero.
// Three loops over rows, each element computed once by the arithmetic above, so any split over
// `parallel` gives the same bits: the centroids, the faces of each row (its i-edges and the j-edges
// outwards from it; the wall and the far field with the first and the last row), the areas.
void compute_moving_faces(const OMesh& m, const EdgeTopology& t, const std::vector<Vec2>& x0,
                          const std::vector<Vec2>& x1, double dt, NormalsAt normals_at, MovingFaces& out,
                          ParallelRows* parallel) {
  const int ni = m.ni(), nj = m.nj();
  const std::size_t n_i_edges = static_cast<std::size_t>(t.n_i_edges);
  const double inv_dt = 1.0 / dt;
  const bool at_end = normals_at == NormalsAt::end, same = &x0 == &x1;
  FaceScratch& sc = out.scratch;
  const std::size_t n_cells = static_cast<std::size_t>(ni) * (nj - 1);
  sc.centroids1.resize(n_cells);
  if (!same) sc.centroids0.resize(n_cells);
  for_rows(parallel, nj - 1, ni, [&](int, int j0, int j1) {
    cell_centroids(m, x1, sc.centroids1, j0, j1);
    if (!same) cell_centroids(m, x0, sc.centroids0, j0, j1);
  });
  const std::vector<Vec2>& c1 = sc.centroids1;
  const std::vector<Vec2>& cc0 = same ? c1 : sc.centroids0;
  auto cell = [&](int i, int j) { return static_cast<std::size_t>(j) * ni + (i < 0 ? i + ni : i); };
  FaceGeometry& g = out.faces;
  g.edge_normal.resize(static_cast<std::size_t>(t.n_edges()));
  g.edge_sweep.resize(static_cast<std::size_t>(t.n_edges()));
  for (auto* v : {&g.wall_normal, &g.far_normal}) v->resize(static_cast<std::size_t>(ni));
  for (auto* v : {&g.wall_sweep, &g.far_sweep}) v->resize(static_cast<std::size_t>(ni));
  // The area shares of each face's two segments (0 where a segment is missing).
  sc.area_share.resize(2 * (static_cast<std::size_t>(t.n_edges()) + 2 * static_cast<std::size_t>(ni)));
  double* share = sc.area_share.data();
  double* wall_share = share + 2 * static_cast<std::size_t>(t.n_edges());
  double* far_share = wall_share + 2 * static_cast<std::size_t>(ni);
  auto face = [&](const Segment* s1, const Segment* s2, Vec2& normal, double& sweep, double* f) {
    Vec2 n(0.0, 0.0);
    double w = 0.0;
    f[0] = f[1] = 0.0;
    if (s1) n += s1->n, w += s1->s, f[0] = s1->f;
    if (s2) n += s2->n, w += s2->s, f[1] = s2->f;
    normal = n;
    sweep = w;
  };
  auto i_edges = [&](int j) {
    for (int i = 0; i < ni; ++i) {
      const std::size_t e = static_cast<std::size_t>(j) * ni + i;
      const Index a = m.node(i, j), b = m.node(i + 1, j);
      const Vec2 m0 = mid(x0, a, b), m1 = mid(x1, a, b);
      Segment s1{}, s2{};
      if (j > 0) s1 = segment(cc0[cell(i, j - 1)], m0, c1[cell(i, j - 1)], m1, inv_dt, at_end);
      if (j < nj - 1) s2 = segment(m0, cc0[cell(i, j)], m1, c1[cell(i, j)], inv_dt, at_end);
      face(j > 0 ? &s1 : nullptr, j < nj - 1 ? &s2 : nullptr, g.edge_normal[e], g.edge_sweep[e],
           share + 2 * e);
    }
  };
  auto j_edges = [&](int j) {
    for (int i = 0; i < ni; ++i) {
      const std::size_t e = n_i_edges + static_cast<std::size_t>(j) * ni + i;
      const Index a = m.node(i, j), b = m.node(i, j + 1);
      const Vec2 m0 = mid(x0, a, b), m1 = mid(x1, a, b);
      const Segment s1 = segment(cc0[cell(i, j)], m0, c1[cell(i, j)], m1, inv_dt, at_end);
      const Segment s2 = segment(m0, cc0[cell(i - 1, j)], m1, c1[cell(i - 1, j)], inv_dt, at_end);
      face(&s1, &s2, g.edge_normal[e], g.edge_sweep[e], share + 2 * e);
    }
  };
  auto boundary = [&](int j, bool wall) {  // the wall along increasing i, the far field along decreasing i
    for (int i = 0; i < ni; ++i) {
      const Index n = m.node(i, j), before = m.node(wall ? i - 1 : i + 1, j),
                  after = m.node(wall ? i + 1 : i - 1, j);
      const Segment s1 = segment(mid(x0, before, n), x0[n], mid(x1, before, n), x1[n], inv_dt, at_end);
      const Segment s2 = segment(x0[n], mid(x0, n, after), x1[n], mid(x1, n, after), inv_dt, at_end);
      face(&s1, &s2, (wall ? g.wall_normal : g.far_normal)[i], (wall ? g.wall_sweep : g.far_sweep)[i],
           (wall ? wall_share : far_share) + 2 * i);
    }
  };
  for_rows(parallel, nj, ni, [&](int, int j0, int j1) {
    for (int j = j0; j < j1; ++j) {
      i_edges(j);
      if (j + 1 < nj) j_edges(j);
    }
    if (j0 == 0) boundary(0, true);
    if (j1 == nj) boundary(nj - 1, false);
  });
  // The dual areas: + the shares of the faces a node is the a of, - those it is the b of (the
  // subtraction of a share is the addition of its negation, bit for bit).
  out.areas.resize(x1.size());
  for_rows(parallel, nj, ni, [&](int, int j0, int j1) {
    for (int j = j0; j < j1; ++j)
      for (int i = 0; i < ni; ++i) {
        const bool inner = j > 0, outer = j < nj - 1;
        double area = 0.0;
        // Face k's segments that exist (an i-edge of the wall or far-field row has one).
        auto add = [&](std::size_t k, double sign, bool first, bool second) {
          if (first) area += sign * share[2 * k];
          if (second) area += sign * share[2 * k + 1];
        };
        const std::size_t e = static_cast<std::size_t>(j) * ni + i,
                          before = static_cast<std::size_t>(j) * ni + (i > 0 ? i - 1 : ni - 1);
        if (i > 0) add(before, -1.0, inner, outer);
        add(e, 1.0, inner, outer);
        if (i == 0) add(before, -1.0, inner, outer);
        if (inner) add(n_i_edges + e - static_cast<std::size_t>(ni), -1.0, true, true);
        if (outer) add(n_i_edges + e, 1.0, true, true);
        if (j == 0) add(static_cast<std::size_t>(t.n_edges()) + i, 1.0, true, true);
        if (j == nj - 1) add(static_cast<std::size_t>(t.n_edges() + ni) + i, 1.0, true, true);
        out.areas[m.node(i, j)] = area;
      }
  });
}

MovingFaces compute_moving_faces(const OMesh& m, const EdgeTopology& t, const std::vector<Vec2>& x0,
                                 const std::vector<Vec2>& x1, double dt, NormalsAt normals_at) {
  MovingFaces out;
  compute_moving_faces(m, t, x0, x1, dt, normals_at, out);
  return out;
}

FaceGeometry compute_face_motion(const OMesh& m, const EdgeTopology& t, const std::vector<Vec2>& x0,
                                 const std::vector<Vec2>& x1, double dt) {
  return compute_moving_faces(m, t, x0, x1, dt, NormalsAt::midpoint).faces;
}

FaceGeometry compute_face_geometry(const OMesh& m, const EdgeTopology& t, const std::vector<Vec2>& x) {
  MovingFaces still;
  compute_moving_faces(m, t, x, x, 1.0, NormalsAt::end, still);
  return std::move(still.faces);
}

std::vector<double> compute_dual_areas(const OMesh& m, const EdgeTopology& t, const std::vector<Vec2>& x) {
  MovingFaces still;
  compute_moving_faces(m, t, x, x, 1.0, NormalsAt::end, still);
  return std::move(still.areas);
}

void combine_bdf_sweeps(FaceGeometry& faces, const FaceGeometry* previous, double c_new, double c_prev) {
  auto combine = [&](std::vector<double>& sweep, const std::vector<double>* prev) {
    for (std::size_t e = 0; e < sweep.size(); ++e)
      sweep[e] = c_new * sweep[e] - (prev ? c_prev * (*prev)[e] : 0.0);
  };
  combine(faces.edge_sweep, previous ? &previous->edge_sweep : nullptr);
  combine(faces.wall_sweep, previous ? &previous->wall_sweep : nullptr);
  combine(faces.far_sweep, previous ? &previous->far_sweep : nullptr);
}

}  // namespace flutterlab::mesh
