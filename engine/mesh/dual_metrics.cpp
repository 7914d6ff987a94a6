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

// Cell centroids (mean of the four nodes) of cell (i, j) = nodes (i..i+1, j..j+1), at c[j * ni + i].
void cell_centroids(const OMesh& m, const std::vector<Vec2>& x, std::vector<Vec2>& c) {
  const int ni = m.ni(), nj = m.nj();
  c.resize(static_cast<std::size_t>(ni) * (nj - 1));
  for (int j = 0; j + 1 < nj; ++j) {
    const Vec2* row = x.data() + static_cast<std::size_t>(j) * ni;
    const Vec2* up = row + ni;
    for (int i = 0; i < ni; ++i) {
      const int k = i + 1 < ni ? i + 1 : 0;
      c[j * ni + i] = 0.25 * (row[i] + row[k] + up[k] + up[i]);
    }
  }
}

// Walks every face segment of the dual mesh once, at two sets of node positions x0 and x1 (the same
// vector for one), and hands it to `visit(kind, index, P0, Q0, P1, Q1)` with P -> Q oriented so
// that right_normal(Q - P) points from a to b (edges) or out of the fluid (boundaries). `scratch`
// holds the cell centroids (kept by the caller, so a repeated walk allocates nothing).
template <class Visit>
void for_each_face_segment(const OMesh& m, const std::vector<Vec2>& x0, const std::vector<Vec2>& x1,
                           FaceScratch& scratch, Visit&& visit) {
  const int ni = m.ni(), nj = m.nj();
  const bool same = &x0 == &x1;
  cell_centroids(m, x1, scratch.centroids1);
  if (!same) cell_centroids(m, x0, scratch.centroids0);
  const std::vector<Vec2>& c1 = scratch.centroids1;
  const std::vector<Vec2>& cc0 = same ? c1 : scratch.centroids0;
  auto cell = [&](int i, int j) { return static_cast<std::size_t>(j) * ni + (i < 0 ? i + ni : i); };
  auto mid = [](const std::vector<Vec2>& x, Index a, Index b) { return Vec2(0.5 * (x[a] + x[b])); };
  // i edges: path from the inner cell (j-1) through the midpoint to the outer cell (j).
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      const int e = j * ni + i;
      const Index a = m.node(i, j), b = m.node(i + 1, j);
      const Vec2 m0 = mid(x0, a, b), m1 = mid(x1, a, b);
      if (j > 0) visit(0, e, cc0[cell(i, j - 1)], m0, c1[cell(i, j - 1)], m1);
      if (j < nj - 1) visit(0, e, m0, cc0[cell(i, j)], m1, c1[cell(i, j)]);
    }
  // j edges: path from cell (i, j) through the midpoint to cell (i-1, j).
  const int n_i_edges = ni * nj;
  for (int j = 0; j + 1 < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      const int e = n_i_edges + j * ni + i;
      const Index a = m.node(i, j), b = m.node(i, j + 1);
      const Vec2 m0 = mid(x0, a, b), m1 = mid(x1, a, b);
      visit(0, e, cc0[cell(i, j)], m0, c1[cell(i, j)], m1);
      visit(0, e, m0, cc0[cell(i - 1, j)], m1, c1[cell(i - 1, j)]);
    }
  // Wall half edges (j = 0): along increasing i, so the right normal points into the airfoil.
  for (int i = 0; i < ni; ++i) {
    const Index n = m.node(i, 0), nm = m.node(i - 1, 0), np = m.node(i + 1, 0);
    visit(1, i, mid(x0, nm, n), x0[n], mid(x1, nm, n), x1[n]);
    visit(1, i, x0[n], mid(x0, n, np), x1[n], mid(x1, n, np));
  }
  // Far-field half edges: along decreasing i, so the right normal points outwards.
  for (int i = 0; i < ni; ++i) {
    const Index n = m.node(i, nj - 1), nm = m.node(i - 1, nj - 1), np = m.node(i + 1, nj - 1);
    visit(2, i, mid(x0, np, n), x0[n], mid(x1, np, n), x1[n]);
    visit(2, i, x0[n], mid(x0, n, nm), x1[n], mid(x1, n, nm));
  }
}

// Every normal and sweep zero (the vectors keep their storage).
void clear_geometry(const OMesh& m, const EdgeTopology& t, FaceGeometry& g) {
  g.edge_normal.assign(t.n_edges(), Vec2(0, 0));
  g.edge_sweep.assign(t.n_edges(), 0.0);
  g.wall_normal.assign(m.ni(), Vec2(0, 0));
  g.wall_sweep.assign(m.ni(), 0.0);
  g.far_normal.assign(m.ni(), Vec2(0, 0));
  g.far_sweep.assign(m.ni(), 0.0);
}

}  // namespace

FaceGeometry compute_face_geometry(const OMesh& m, const EdgeTopology& t, const std::vector<Vec2>& x) {
  FaceGeometry g;
  clear_geometry(m, t, g);
  FaceScratch scratch;
  for_each_face_segment(m, x, x, scratch,
                        [&](int kind, int k, const Vec2&, const Vec2&, const Vec2& p, const Vec2& q) {
                          const Vec2 n = right_normal(q - p);
                          (kind == 0 ? g.edge_normal : kind == 1 ? g.wall_normal : g.far_normal)[k] += n;
                        });
  return g;
}

void compute_moving_faces(const OMesh& m, const EdgeTopology& t, const std::vector<Vec2>& x0,
                          const std::vector<Vec2>& x1, double dt, NormalsAt normals_at, MovingFaces& out) {
  FaceGeometry& g = out.faces;
  clear_geometry(m, t, g);
  out.areas.assign(x1.size(), 0.0);
  std::vector<double>& area = out.areas;
  const int nj = m.nj();
  const double inv_dt = 1.0 / dt;
  const bool at_end = normals_at == NormalsAt::end;
  for_each_face_segment(m, x0, x1, out.scratch,
                        [&](int kind, int k, const Vec2& p0, const Vec2& q0, const Vec2& p1, const Vec2& q1) {
                          const Vec2 n_mid = right_normal(0.5 * ((q0 + q1) - (p0 + p1)));
                          const Vec2 n1 = right_normal(q1 - p1);
                          const Vec2 n = at_end ? n1 : n_mid;
                          const double s = 0.5 * ((p1 - p0) + (q1 - q0)).dot(n_mid) * inv_dt;
                          // Area of a polygon: 1/2 the sum of side midpoint . side normal.
                          const double f = 0.25 * (p1 + q1).dot(n1);
                          if (kind == 0) {
                            g.edge_normal[k] += n;
                            g.edge_sweep[k] += s;
                            area[t.a[k]] += f;  // outward for a
                            area[t.b[k]] -= f;
                          } else if (kind == 1) {
                            g.wall_normal[k] += n;
                            g.wall_sweep[k] += s;
                            area[m.node(k, 0)] += f;
                          } else {
                            g.far_normal[k] += n;
                            g.far_sweep[k] += s;
                            area[m.node(k, nj - 1)] += f;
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

std::vector<double> compute_dual_areas(const OMesh& m, const EdgeTopology& t, const std::vector<Vec2>& x) {
  std::vector<double> area(x.size(), 0.0);
  const int nj = m.nj();
  FaceScratch scratch;
  for_each_face_segment(m, x, x, scratch,
                        [&](int kind, int k, const Vec2&, const Vec2&, const Vec2& p, const Vec2& q) {
                          const double f = 0.25 * (p + q).dot(right_normal(q - p));
                          if (kind == 0) {
                            area[t.a[k]] += f;  // outward for a
                            area[t.b[k]] -= f;
                          } else if (kind == 1) {
                            area[m.node(k, 0)] += f;
                          } else {
                            area[m.node(k, nj - 1)] += f;
                          }
                        });
  return area;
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
