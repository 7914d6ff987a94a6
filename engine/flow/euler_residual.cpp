#include "engine/flow/euler_residual.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "engine/core/vector_clones.hpp"
#include "engine/flow/central_flux.hpp"
#include "engine/flow/jst_dissipation.hpp"

namespace flutterlab::flow {

EulerResidual::EulerResidual(const mesh::OMesh& mesh, const mesh::EdgeTopology& topology,
                             const ResidualOptions& options, const Freestream& freestream)
    : mesh_(&mesh), topo_(&topology), options_(options), freestream_(freestream) {
  const int ni = mesh.ni(), nj = mesh.nj();
  // The face loops take the edges' ends from the grid: i-edge n joins n and its neighbour around,
  // j-edge n_i_edges + n joins n and its neighbour outwards.
  bool grid_order = topology.n_i_edges == ni * nj && topology.n_edges() == ni * nj + ni * (nj - 1);
  for (int e = 0; grid_order && e < topology.n_edges(); ++e) {
    const int n = e < topology.n_i_edges ? e : e - topology.n_i_edges;
    const int b = e < topology.n_i_edges ? (n % ni == ni - 1 ? n + 1 - ni : n + 1) : n + ni;
    grid_order = topology.a[e] == n && topology.b[e] == b;
  }
  if (!grid_order)
    throw std::invalid_argument("EulerResidual: the edge topology is not make_edge_topology's");
  const std::size_t n = static_cast<std::size_t>(mesh.n_nodes());
  for (Components* c : {&U_, &lap_i_, &lap_j_}) c->resize(n);
  for (std::vector<double>* a : {&p_, &u_, &v_, &c_, &nu_i_, &nu_j_}) a->assign(n, 0.0);
  no_faces_.resize(static_cast<std::size_t>(ni));
  far_flux_.resize(static_cast<std::size_t>(ni));
  wall_flux_.resize(static_cast<std::size_t>(ni));
  far_lambda_.assign(static_cast<std::size_t>(ni), 0.0);
  wall_lambda_.assign(static_cast<std::size_t>(ni), 0.0);
  riemann_scratch_.assign(8 * static_cast<std::size_t>(ni), 0.0);
  riemann_out_.assign(static_cast<std::size_t>(ni), 0);
  set_parallel(nullptr);
}

void EulerResidual::set_parallel(ParallelRows* parallel) {
  parallel_ = parallel;
  const std::size_t chunks = static_cast<std::size_t>(parallel ? parallel->concurrency() : 1);
  if (chunk_faces_.size() == chunks) return;
  chunk_faces_.resize(chunks);
  for (ChunkFaces& c : chunk_faces_)
    for (RowFaces* r : {&c.i, &c.j_next, &c.j_prev}) r->resize(static_cast<std::size_t>(mesh_->ni()));
}

namespace {

// The node arrays a face reads, and the row it writes; the face loops run over contiguous nodes
// with these as plain pointers (no aliasing between them: the row buffers are not node arrays).
struct FaceKernel {
  const double *U[4], *lap[4], *u, *v, *p, *c, *nu;
  const double* normal;  // edge normals, x and y interleaved (std::vector<Vec2>)
  const double* sweep;
  double *flux[4], *diss[4], *lambda;
  double k2, k4, k2c;

  // The face of edge e from node a to node b, written at row position k:
  //   f = ((F(U_a) + F(U_b)) . n - w (U_a + U_b)) / 2,  d = lambda (eps2 (U_b - U_a) - eps4 (L_b - L_a)).
  template <bool Lambda, bool Dissipation>
  inline void face(Index a, Index b, Index e, Index k) const {
    const double nx = normal[2 * e], ny = normal[2 * e + 1], w = sweep[e];
    double fxa[4], fya[4], fxb[4], fyb[4];
    physical_flux(U[1][a], U[2][a], U[3][a], u[a], v[a], p[a], fxa, fya);
    physical_flux(U[1][b], U[2][b], U[3][b], u[b], v[b], p[b], fxb, fyb);
    for (int q = 0; q < 4; ++q)
      flux[q][k] = central_face_flux(fxa[q], fxb[q], fya[q], fyb[q], U[q][a], U[q][b], nx, ny, w);
    if constexpr (Lambda) {
      const double lam = face_spectral_radius(u[a], u[b], v[a], v[b], c[a], c[b], nx, ny, w);
      lambda[k] = lam;
      if constexpr (Dissipation) {
        const JstCoefficients eps = jst_coefficients(k2, k4, k2c, nu[a], nu[b]);
        for (int q = 0; q < 4; ++q)
          diss[q][k] = jst_face_dissipation(lam, eps, U[q][a], U[q][b], lap[q][a], lap[q][b]);
      }
    }
  }
};

void point_at(FaceKernel& k, const EulerResidual::Components& lap, const std::vector<double>& nu,
              EulerResidual::RowFaces& row) {
  for (int q = 0; q < 4; ++q) {
    k.lap[q] = lap.q[q].data();
    k.flux[q] = row.flux.q[q].data();
    k.diss[q] = row.dissipation.q[q].data();
  }
  k.nu = nu.data();
  k.lambda = row.lambda.data();
}

}  // namespace

// Each node's balance is its faces' in a fixed order: around (i-1 -> i, i -> i+1), then outwards
// (j-1 -> j, j -> j+1), each face's value computed once per chunk for the two nodes it joins (the
// j-faces from the row below a chunk's first row once more by that chunk, with the same arithmetic).
template <bool Lambda, bool Dissipation>
FLUTTERLAB_VECTOR_CLONES void EulerResidual::evaluate_rows(const mesh::FaceGeometry& g, Residual& out, int j0,
                                                           int j1, ChunkFaces& faces) const {
  const int ni = mesh_->ni(), nj = mesh_->nj();
  const Index n_i_edges = topo_->n_i_edges;
  FaceKernel k{};
  for (int q = 0; q < 4; ++q) {
    k.U[q] = U_.q[q].data();
  }
  k.u = u_.data(), k.v = v_.data(), k.p = p_.data(), k.c = c_.data();
  k.normal = g.edge_normal.front().data();
  k.sweep = g.edge_sweep.data();
  k.k2 = options_.k2, k.k4 = options_.k4, k.k2c = options_.k2_constant;
  const RowFaces* prev = &no_faces_;  // j-faces from the row below (none below the wall)
  RowFaces* next = &faces.j_next;
  RowFaces* spare = &faces.j_prev;
  if (j0 > 0) {  // the j-faces from the row below this chunk
    const Index base = static_cast<Index>(j0 - 1) * ni;
    point_at(k, lap_j_, nu_j_, *spare);
    FLUTTERLAB_IVDEP
    for (Index i = 0; i < ni; ++i)
      k.face<Lambda, Dissipation>(base + i, base + i + ni, n_i_edges + base + i, i);
    prev = spare;  // as after a row of the loop below: `next` free, `spare` the buffer `prev` is
  }
  for (int j = j0; j < j1; ++j) {
    const Index base = static_cast<Index>(j) * ni;
    point_at(k, lap_i_, nu_i_, faces.i);
    FLUTTERLAB_IVDEP
    for (Index i = 0; i + 1 < ni; ++i) k.face<Lambda, Dissipation>(base + i, base + i + 1, base + i, i);
    k.face<Lambda, Dissipation>(base + ni - 1, base, base + ni - 1, ni - 1);
    const RowFaces* up = &no_faces_;  // j-faces to the row above (none beyond the far field)
    if (j + 1 < nj) {
      point_at(k, lap_j_, nu_j_, *next);
      FLUTTERLAB_IVDEP
      for (Index i = 0; i < ni; ++i)
        k.face<Lambda, Dissipation>(base + i, base + i + ni, n_i_edges + base + i, i);
      up = next;
    }
    const RowFaces& around = faces.i;
    auto node = [&](Index i, Index im) {
      Conserved& f = out.flux[base + i];
      for (int q = 0; q < 4; ++q)
        f[q] = ((around.flux.q[q][i] - around.flux.q[q][im]) - prev->flux.q[q][i]) + up->flux.q[q][i];
      if constexpr (Lambda)
        out.spectral_radius[base + i] =
            ((around.lambda[im] + around.lambda[i]) + prev->lambda[i]) + up->lambda[i];
      if constexpr (Dissipation) {
        Conserved& d = out.dissipation[base + i];
        for (int q = 0; q < 4; ++q)
          d[q] = ((around.dissipation.q[q][i] - around.dissipation.q[q][im]) - prev->dissipation.q[q][i]) +
                 up->dissipation.q[q][i];
      }
    };
    node(0, ni - 1);
    FLUTTERLAB_IVDEP
    for (Index i = 1; i < ni; ++i) node(i, i - 1);
    if (j + 1 < nj) {
      prev = next;
      std::swap(next, spare);
    }
  }
}

// 1. Components, primitive variables and the nodes' physical fluxes of rows [j0, j1); with
//    dissipation also the undivided second differences and pressure sensors around (i).
FLUTTERLAB_VECTOR_CLONES void EulerResidual::node_arrays(const std::vector<Conserved>& U,
                                                         bool with_spectral_radius, bool with_dissipation,
                                                         int j0, int j1) const {
  const int ni = mesh_->ni(), nj = mesh_->nj();
  const std::size_t n0 = static_cast<std::size_t>(j0) * ni, n1 = static_cast<std::size_t>(j1) * ni;
  double *U0 = U_.q[0].data(), *U1 = U_.q[1].data(), *U2 = U_.q[2].data(), *U3 = U_.q[3].data();
  double *u = u_.data(), *v = v_.data(), *p = p_.data(), *c = c_.data();
  FLUTTERLAB_IVDEP
  for (std::size_t n = n0; n < n1; ++n) {
    const double r = U[n][0], ru = U[n][1], rv = U[n][2], E = U[n][3];
    U0[n] = r, U1[n] = ru, U2[n] = rv, U3[n] = E;
    const double un = ru / r, vn = rv / r;
    const double pn = (gamma_gas - 1.0) * (E - 0.5 * r * (un * un + vn * vn));
    u[n] = un, v[n] = vn, p[n] = pn;
  }
  // Sound speeds: every node's for the spectral radii, else only the boundary rows' (the
  // Riemann far field). A square root per node is a fifth of the flux-only evaluation.
  auto sound_speeds = [&](std::size_t begin, std::size_t end) {
    for (std::size_t n = begin; n < end; ++n) c[n] = std::sqrt(gamma_gas * std::abs(p[n]) / U0[n]);
  };
  if (with_spectral_radius) {
    sound_speeds(n0, n1);
  } else {
    if (j0 == 0) sound_speeds(0, static_cast<std::size_t>(ni));
    if (j1 == nj) sound_speeds(static_cast<std::size_t>(nj - 1) * ni, n1);
  }
  if (!with_dissipation) return;
  auto along = [&](Components& lap, std::vector<double>& nu, Index n, Index a,
                   Index b) {  // a, b: n's neighbours
    for (int q = 0; q < 4; ++q) lap.q[q][n] = second_difference(U_.q[q][a], U_.q[q][n], U_.q[q][b]);
    nu[n] = pressure_sensor(p[a], p[n], p[b]);
  };
  for (int j = j0; j < j1; ++j) {
    const Index base = static_cast<Index>(j) * ni;
    along(lap_i_, nu_i_, base, base + ni - 1, base + 1);  // around the O
    FLUTTERLAB_IVDEP
    for (Index n = base + 1; n < base + ni - 1; ++n) along(lap_i_, nu_i_, n, n - 1, n + 1);
    along(lap_i_, nu_i_, base + ni - 1, base + ni - 2, base);
  }
}

// 2. The same outwards (j) for rows [j0, j1), from the node arrays of the rows beside them; at the
//    wall and the far field the j-line's stay zero (set at construction).
FLUTTERLAB_VECTOR_CLONES void EulerResidual::j_differences(int j0, int j1) const {
  const int ni = mesh_->ni(), nj = mesh_->nj();
  const double* p = p_.data();
  auto along = [&](Components& lap, std::vector<double>& nu, Index n, Index a, Index b) {
    for (int q = 0; q < 4; ++q) lap.q[q][n] = second_difference(U_.q[q][a], U_.q[q][n], U_.q[q][b]);
    nu[n] = pressure_sensor(p[a], p[n], p[b]);
  };
  const Index n0 = static_cast<Index>(std::max(j0, 1)) * ni,
              n1 = static_cast<Index>(std::min(j1, nj - 1)) * ni;
  FLUTTERLAB_IVDEP
  for (Index n = n0; n < n1; ++n) along(lap_j_, nu_j_, n, n - ni, n + ni);
}

void EulerResidual::evaluate(const std::vector<Conserved>& U, const mesh::FaceGeometry& g,
                             bool with_dissipation, Residual& out, bool with_spectral_radius) const {
  evaluate(U, g, with_dissipation, out, with_spectral_radius, RowWork{});
}

void EulerResidual::evaluate(const std::vector<Conserved>& U, const mesh::FaceGeometry& g,
                             bool with_dissipation, Residual& out, bool with_spectral_radius,
                             const RowWork& fused) const {
  with_spectral_radius = with_spectral_radius || with_dissipation;
  const int ni = mesh_->ni(), nj = mesh_->nj();
  const std::size_t nn = U.size();
  out.flux.resize(nn);
  if (with_spectral_radius) out.spectral_radius.resize(nn);
  if (with_dissipation) out.dissipation.resize(nn);

  // 1-2. The node arrays, then (they read the rows beside) the differences outwards, and the
  //      far-field boundary's terms, split around (the same chunks of i as of j).
  for_rows(parallel_, nj, ni, [&](int chunk, int j0, int j1) {
    if (fused.before) (*fused.before)(chunk, j0, j1);
    node_arrays(U, with_spectral_radius, with_dissipation, j0, j1);
  });
  for_rows(parallel_, nj, ni, [&](int, int j0, int j1) {
    if (with_dissipation) j_differences(j0, j1);
    farfield_terms(g, with_spectral_radius, static_cast<int>(static_cast<long>(ni) * j0 / nj),
                   static_cast<int>(static_cast<long>(ni) * j1 / nj));
  });

  // 3. Interior faces, row by row; one instantiation per combination of terms, so the flux-only
  //    stages skip the spectral radii. 4. The boundaries of the chunk's wall and far-field rows.
  for_rows(parallel_, nj, ni, [&](int chunk, int j0, int j1) {
    ChunkFaces& faces = chunk_faces_[static_cast<std::size_t>(chunk)];
    if (with_dissipation)
      evaluate_rows<true, true>(g, out, j0, j1, faces);
    else if (with_spectral_radius)
      evaluate_rows<true, false>(g, out, j0, j1, faces);
    else
      evaluate_rows<false, false>(g, out, j0, j1, faces);
    boundaries(g, with_spectral_radius, j0, j1, out);
    if (fused.after) (*fused.after)(chunk, j0, j1);
  });
}

}  // namespace flutterlab::flow
