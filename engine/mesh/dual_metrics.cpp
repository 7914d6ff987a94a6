#include "engine/mesh/dual_metrics.hpp"

#include "engine/core/vector_clones.hpp"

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

// The node positions and cell centroids at x0 and x1 with x and y in arrays of their own, so that
// the loops over a row's faces vectorise: the arithmetic of `segment` and `mid` per coordinate.
struct Coordinates {
  const double *x0x, *x0y, *x1x, *x1y;  // nodes
  const double *c0x, *c0y, *c1x, *c1y;  // cells: (i, j) at j ni + i
  double inv_dt;
};

// Positions [n0, n1) of x into xx, xy.
FLUTTERLAB_VECTOR_CLONES void split_coordinates(const std::vector<Vec2>& x, double* xx, double* xy,
                                                std::size_t n0, std::size_t n1) {
  const double* v = x.front().data();
  FLUTTERLAB_IVDEP
  for (std::size_t n = n0; n < n1; ++n) xx[n] = v[2 * n], xy[n] = v[2 * n + 1];
}

// Cell centroids (mean of the four nodes, summed in the order i, i + 1 of the row, then i + 1, i of
// the row above) of the cells of rows [j0, j1) of one coordinate.
FLUTTERLAB_VECTOR_CLONES void cell_centroids(int ni, const double* x, double* c, int j0, int j1) {
  for (int j = j0; j < j1; ++j) {
    const double* row = x + static_cast<std::size_t>(j) * ni;
    const double* up = row + ni;
    double* out = c + static_cast<std::size_t>(j) * ni;
    FLUTTERLAB_IVDEP
    for (int i = 0; i + 1 < ni; ++i) out[i] = 0.25 * (((row[i] + row[i + 1]) + up[i + 1]) + up[i]);
    out[ni - 1] = 0.25 * (((row[ni - 1] + row[0]) + up[0]) + up[ni - 1]);
  }
}

// One segment P -> Q of a dual face, moving linearly from (p0, q0) to (p1, q1) during dt, oriented so
// that its normal, the segment turned by -90 degrees, points from a to b (edges) or out of the fluid
// (boundaries): the normal (nx, ny) at the end or at mid-motion (AtEnd), the rate s of the area it
// sweeps (the mean velocity of its ends . the mid-motion normal), and its share f of the area of the
// dual cell on its left at the end (1/2 its midpoint . its normal).
template <bool AtEnd>
inline void segment_xy(double p0x, double p0y, double q0x, double q0y, double p1x, double p1y, double q1x,
                       double q1y, double inv_dt, double& nx, double& ny, double& s, double& f) {
  const double mx = 0.5 * ((q0y + q1y) - (p0y + p1y)), my = -(0.5 * ((q0x + q1x) - (p0x + p1x)));
  const double ex = q1y - p1y, ey = -(q1x - p1x);
  s = ((0.5 * ((p1x - p0x) + (q1x - q0x))) * mx + (0.5 * ((p1y - p0y) + (q1y - q0y))) * my) * inv_dt;
  f = (0.25 * (p1x + q1x)) * ex + (0.25 * (p1y + q1y)) * ey;
  nx = AtEnd ? ex : mx;
  ny = AtEnd ? ey : my;
}

// The face of the edge from node a to node b: the segments from the centroid of cell ca to the
// edge's midpoint (First) and from there to that of cell cb (Second), the normal and sweep their
// sums from zero, their area shares (0 for a missing one).
template <bool AtEnd, bool First, bool Second>
inline void edge_face(const Coordinates& p, Index a, Index b, std::size_t ca, std::size_t cb, double* normal,
                      double& sweep, double* share) {
  const double m0x = 0.5 * (p.x0x[a] + p.x0x[b]), m0y = 0.5 * (p.x0y[a] + p.x0y[b]);
  const double m1x = 0.5 * (p.x1x[a] + p.x1x[b]), m1y = 0.5 * (p.x1y[a] + p.x1y[b]);
  double nx = 0.0, ny = 0.0, w = 0.0, sx, sy, ss, sf;
  share[0] = share[1] = 0.0;
  if constexpr (First) {
    segment_xy<AtEnd>(p.c0x[ca], p.c0y[ca], m0x, m0y, p.c1x[ca], p.c1y[ca], m1x, m1y, p.inv_dt, sx, sy, ss,
                      sf);
    nx += sx, ny += sy, w += ss, share[0] = sf;
  }
  if constexpr (Second) {
    segment_xy<AtEnd>(m0x, m0y, p.c0x[cb], p.c0y[cb], m1x, m1y, p.c1x[cb], p.c1y[cb], p.inv_dt, sx, sy, ss,
                      sf);
    nx += sx, ny += sy, w += ss, share[1] = sf;
  }
  normal[0] = nx, normal[1] = ny;
  sweep = w;
}

// The face of a wall or far-field node n: the half edges from the midpoint of the edge to node
// `before` to n and from n to the midpoint of the edge to node `after`.
template <bool AtEnd>
inline void boundary_face(const Coordinates& p, Index n, Index before, Index after, Vec2& normal,
                          double& sweep, double* share) {
  const double b0x = 0.5 * (p.x0x[before] + p.x0x[n]), b0y = 0.5 * (p.x0y[before] + p.x0y[n]);
  const double b1x = 0.5 * (p.x1x[before] + p.x1x[n]), b1y = 0.5 * (p.x1y[before] + p.x1y[n]);
  const double a0x = 0.5 * (p.x0x[n] + p.x0x[after]), a0y = 0.5 * (p.x0y[n] + p.x0y[after]);
  const double a1x = 0.5 * (p.x1x[n] + p.x1x[after]), a1y = 0.5 * (p.x1y[n] + p.x1y[after]);
  double nx = 0.0, ny = 0.0, w = 0.0, sx, sy, ss;
  segment_xy<AtEnd>(b0x, b0y, p.x0x[n], p.x0y[n], b1x, b1y, p.x1x[n], p.x1y[n], p.inv_dt, sx, sy, ss,
                    share[0]);
  nx += sx, ny += sy, w += ss;
  segment_xy<AtEnd>(p.x0x[n], p.x0y[n], a0x, a0y, p.x1x[n], p.x1y[n], a1x, a1y, p.inv_dt, sx, sy, ss,
                    share[1]);
  nx += sx, ny += sy, w += ss;
  normal = Vec2(nx, ny);
  sweep = w;
}

// Row j's i-edges ((i, j) -> (i + 1, j), from the centroid of cell (i, j - 1) to that of (i, j);
// First: not the wall row, Second: not the far-field row) and, unless it is the far-field row,
// its j-edges ((i, j) -> (i, j + 1), from cell (i, j) to cell (i - 1, j)).
template <bool AtEnd, bool First, bool Second>
FLUTTERLAB_VECTOR_CLONES void row_faces(const Coordinates& p, int ni, int j, std::size_t n_i_edges,
                                        double* normal, double* sweep, double* share) {
  const std::size_t row = static_cast<std::size_t>(j) * ni;
  const std::size_t below = First ? row - static_cast<std::size_t>(ni) : row;  // cells of row j - 1
  FLUTTERLAB_IVDEP
  for (int i = 0; i + 1 < ni; ++i) {
    const std::size_t e = row + i;
    edge_face<AtEnd, First, Second>(p, static_cast<Index>(e), static_cast<Index>(e + 1), below + i, row + i,
                                    normal + 2 * e, sweep[e], share + 2 * e);
  }
  const std::size_t last = row + ni - 1;
  edge_face<AtEnd, First, Second>(p, static_cast<Index>(last), static_cast<Index>(row), below + ni - 1, last,
                                  normal + 2 * last, sweep[last], share + 2 * last);
  if constexpr (Second) {
    const std::size_t e0 = n_i_edges + row;
    edge_face<AtEnd, true, true>(p, static_cast<Index>(row), static_cast<Index>(row + ni), row, last,
                                 normal + 2 * e0, sweep[e0], share + 2 * e0);
    FLUTTERLAB_IVDEP
    for (int i = 1; i < ni; ++i) {
      const std::size_t n = row + i, e = e0 + i;
      edge_face<AtEnd, true, true>(p, static_cast<Index>(n), static_cast<Index>(n + ni), n, n - 1,
                                   normal + 2 * e, sweep[e], share + 2 * e);
    }
  }
}

template <bool AtEnd>
void row_faces_of(const Coordinates& p, int ni, int nj, int j, std::size_t n_i_edges, double* normal,
                  double* sweep, double* share) {
  const bool first = j > 0, second = j < nj - 1;
  if (first && second)
    row_faces<AtEnd, true, true>(p, ni, j, n_i_edges, normal, sweep, share);
  else if (first)
    row_faces<AtEnd, true, false>(p, ni, j, n_i_edges, normal, sweep, share);
  else if (second)
    row_faces<AtEnd, false, true>(p, ni, j, n_i_edges, normal, sweep, share);
}

// The dual area of a node from the area shares of its faces, in the fixed order: its i-edges (e,
// the one from the node, and `before`, the one into it: first, but last where BeforeLast, at i = 0),
// its j-edges (into it from the row below, then out of it; Inner: not the wall row, Outer: not the
// far-field row), then its wall or far-field half edges (face `boundary`).
template <bool Inner, bool Outer, bool BeforeLast>
inline double node_area(const double* share, std::size_t e, std::size_t before, std::size_t j_below,
                        std::size_t j_out, std::size_t boundary) {
  double area = 0.0;
  auto add = [&](std::size_t k, double sign, bool first, bool second) {
    if (first) area += sign * share[2 * k];
    if (second) area += sign * share[2 * k + 1];
  };
  if (!BeforeLast) add(before, -1.0, Inner, Outer);
  add(e, 1.0, Inner, Outer);
  if (BeforeLast) add(before, -1.0, Inner, Outer);
  if (Inner) add(j_below, -1.0, true, true);
  if (Outer) add(j_out, 1.0, true, true);
  if (!Inner || !Outer) add(boundary, 1.0, true, true);
  return area;
}

// The dual areas of row j's nodes; `boundary` the first of the row's wall or far-field faces.
template <bool Inner, bool Outer>
FLUTTERLAB_VECTOR_CLONES void row_areas(const double* share, int ni, int j, std::size_t n_i_edges,
                                        std::size_t boundary, double* areas) {
  const std::size_t row = static_cast<std::size_t>(j) * ni, up = n_i_edges + row,
                    down = up - static_cast<std::size_t>(ni);
  areas[row] = node_area<Inner, Outer, true>(share, row, row + ni - 1, down, up, boundary);
  FLUTTERLAB_IVDEP
  for (int i = 1; i < ni; ++i)
    areas[row + i] =
        node_area<Inner, Outer, false>(share, row + i, row + i - 1, down + i, up + i, boundary + i);
}

}  // namespace

// Every face of the dual mesh is two segments: an i-edge's (node (i, j) to (i + 1, j)) from the
// centroid of cell (i, j - 1) to the edge's midpoint and on to that of cell (i, j) (one of them
// at the wall and the far field); a j-edge's ((i, j) to (i, j + 1)) from cell (i, j) to the midpoint
// and on to cell (i - 1, j); the wall's and the far field's half edges either side of a node. A
// face's normal and sweep are its segments' sums; a node's dual area sums the segments of its
// faces, in a fixed order: its i-edges (the one from node i - 1 first, but at i = 0 last), its
// j-edges (from the row below first), then its wall or far-field half edges. Sums begin at zero.
// Three loops over rows, each element computed once by the arithmetic above, so any split over
// `parallel` gives the same bits: the coordinates and centroids, the faces of each row (its
// i-edges and the j-edges outwards from it; the wall and the far field with the first and the last
// row), the areas.
void compute_moving_faces(const OMesh& m, const EdgeTopology& t, const std::vector<Vec2>& x0,
                          const std::vector<Vec2>& x1, double dt, NormalsAt normals_at, MovingFaces& out,
                          ParallelRows* parallel) {
  const int ni = m.ni(), nj = m.nj();
  const std::size_t n_i_edges = static_cast<std::size_t>(t.n_i_edges);
  const double inv_dt = 1.0 / dt;
  const bool at_end = normals_at == NormalsAt::end, same = &x0 == &x1;
  FaceScratch& sc = out.scratch;
  const std::size_t n_nodes = x1.size(), n_cells = static_cast<std::size_t>(ni) * (nj - 1);
  for (auto* v : {&sc.x1x, &sc.x1y}) v->resize(n_nodes);
  for (auto* v : {&sc.c1x, &sc.c1y}) v->resize(n_cells);
  if (!same) {
    for (auto* v : {&sc.x0x, &sc.x0y}) v->resize(n_nodes);
    for (auto* v : {&sc.c0x, &sc.c0y}) v->resize(n_cells);
  }
  const Coordinates p{same ? sc.x1x.data() : sc.x0x.data(),
                      same ? sc.x1y.data() : sc.x0y.data(),
                      sc.x1x.data(),
                      sc.x1y.data(),
                      same ? sc.c1x.data() : sc.c0x.data(),
                      same ? sc.c1y.data() : sc.c0y.data(),
                      sc.c1x.data(),
                      sc.c1y.data(),
                      inv_dt};
  const std::size_t row_nodes = static_cast<std::size_t>(ni);
  for_rows(parallel, nj, ni, [&](int, int j0, int j1) {
    split_coordinates(x1, sc.x1x.data(), sc.x1y.data(), j0 * row_nodes, j1 * row_nodes);
    if (!same) split_coordinates(x0, sc.x0x.data(), sc.x0y.data(), j0 * row_nodes, j1 * row_nodes);
  });
  for_rows(parallel, nj - 1, ni, [&](int, int j0, int j1) {
    cell_centroids(ni, sc.x1x.data(), sc.c1x.data(), j0, j1);
    cell_centroids(ni, sc.x1y.data(), sc.c1y.data(), j0, j1);
    if (!same) {
      cell_centroids(ni, sc.x0x.data(), sc.c0x.data(), j0, j1);
      cell_centroids(ni, sc.x0y.data(), sc.c0y.data(), j0, j1);
    }
  });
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
  auto boundary = [&](int j, bool wall) {  // the wall along increasing i, the far field along decreasing i
    for (int i = 0; i < ni; ++i) {
      const Index n = m.node(i, j), before = m.node(wall ? i - 1 : i + 1, j),
                  after = m.node(wall ? i + 1 : i - 1, j);
      Vec2& normal = (wall ? g.wall_normal : g.far_normal)[i];
      double& sweep = (wall ? g.wall_sweep : g.far_sweep)[i];
      double* f = (wall ? wall_share : far_share) + 2 * i;
      if (at_end)
        boundary_face<true>(p, n, before, after, normal, sweep, f);
      else
        boundary_face<false>(p, n, before, after, normal, sweep, f);
    }
  };
  double* normal = g.edge_normal.front().data();
  double* sweep = g.edge_sweep.data();
  for_rows(parallel, nj, ni, [&](int, int j0, int j1) {
    for (int j = j0; j < j1; ++j) {
      if (at_end)
        row_faces_of<true>(p, ni, nj, j, n_i_edges, normal, sweep, share);
      else
        row_faces_of<false>(p, ni, nj, j, n_i_edges, normal, sweep, share);
    }
    if (j0 == 0) boundary(0, true);
    if (j1 == nj) boundary(nj - 1, false);
  });
  // The dual areas: + the shares of the faces a node is the a of, - those it is the b of (the
  // subtraction of a share is the addition of its negation, bit for bit).
  out.areas.resize(x1.size());
  const std::size_t n_edges = static_cast<std::size_t>(t.n_edges());
  for_rows(parallel, nj, ni, [&](int, int j0, int j1) {
    for (int j = j0; j < j1; ++j) {
      if (j > 0 && j < nj - 1)
        row_areas<true, true>(share, ni, j, n_i_edges, n_edges, out.areas.data());
      else if (j > 0)
        row_areas<true, false>(share, ni, j, n_i_edges, n_edges + ni, out.areas.data());
      else
        row_areas<false, true>(share, ni, j, n_i_edges, n_edges, out.areas.data());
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

void combine_bdf_sweeps(FaceGeometry& faces, const FaceGeometry* previous, const FaceGeometry* previous2,
                        const BdfWeights& w) {
  auto combine = [&](std::vector<double>& sweep, const std::vector<double>* prev,
                     const std::vector<double>* prev2) {
    if (prev2)
      for (std::size_t e = 0; e < sweep.size(); ++e)
        sweep[e] = w.c_new * sweep[e] + w.sweep_prev * (*prev)[e] + w.sweep_prev2 * (*prev2)[e];
    else
      for (std::size_t e = 0; e < sweep.size(); ++e)
        sweep[e] = w.c_new * sweep[e] - (prev ? -w.sweep_prev * (*prev)[e] : 0.0);  // BDF1-2's form
  };
  const bool bdf3 = previous && previous2;
  combine(faces.edge_sweep, previous ? &previous->edge_sweep : nullptr,
          bdf3 ? &previous2->edge_sweep : nullptr);
  combine(faces.wall_sweep, previous ? &previous->wall_sweep : nullptr,
          bdf3 ? &previous2->wall_sweep : nullptr);
  combine(faces.far_sweep, previous ? &previous->far_sweep : nullptr, bdf3 ? &previous2->far_sweep : nullptr);
}

}  // namespace flutterlab::mesh
