// The boundary conditions of the spatial operator (euler_residual.hpp):
//  - wall: tangency relative to the moving wall through the flux, (0, p n, p w) with n the wall's
//    integrated normal and w its sweep rate;
//  - far field: Riemann invariants normal to the boundary, R+- = Vn +- 2 a / (gamma - 1), the
//    outgoing one from the interior and the incoming one from the outside state, entropy p / rho^gamma
//    and tangential velocity upwind; the face flux is F(U_b) . n - w U_b at the boundary state U_b.
//    The outside state is the freestream, or (steady runs) the freestream plus the compressible
//    point vortex of the section's circulation (euler_solver.cpp, Thomas & Salas 1986).
#include <cmath>
#include <utility>

#include "engine/core/vector_clones.hpp"
#include "engine/flow/central_flux.hpp"
#include "engine/flow/euler_residual.hpp"

namespace flutterlab::flow {

namespace {

// The Riemann far-field boundary of one boundary row (its nodes' velocities, pressures and sound
// speeds u, v, p, c and densities rho_i; normals n (x, y interleaved), sweeps w; the outside state
// per node, or `free` at every node where `outside` is null), in three loops over the row's nodes
// so that the two without a power function vectorise:
//  1. the invariants normal to the boundary (unit normal nh, boundary normal speed vb),
//       R+- = Vn +- 2 a / (gamma - 1), the outgoing one from the interior and the incoming one from
//     the outside state: the boundary's Vn and a, and which way the flow crosses;
//  2. the entropy p / rho^gamma, from inside where the flow leaves (std::pow), else the outside's;
//  3. the boundary state (tangential velocity from upwind, rho from a and the entropy), and the
//     flux F(U_b) . n - w U_b and spectral radius |V_b . n - w| + a_b |n|.
struct RiemannRow {
  const double *u, *v, *p, *c, *rho;  // interior, per node of the row
  const double* n;
  const double* w;
  const FarfieldOutside* outside;  // per node, or null: `free`
  FarfieldOutside free;
  // Scratch per node: |n|, unit normal, normal speed and sound speed at the boundary, entropy, and
  // the invariants' normal velocities inside and outside.
  double *len, *nhx, *nhy, *vn, *cb, *s, *vni, *vne;
  char* out;  // the flow leaves the domain
  Conserved* flux;
  double* lambda;
};

// The outside state at node i (Free: `free` at every node).
template <bool Free>
inline const FarfieldOutside& outside_at(const RiemannRow& r, int i) {
  return Free ? r.free : r.outside[i];
}

// Each loop on a copy of the row's pointers (a local the stores cannot alias), once for a row with
// the freestream outside and once for one with outside states per node.
template <bool Free>
FLUTTERLAB_VECTOR_CLONES void riemann_invariants(const RiemannRow& row, int i0, int i1) {
  const RiemannRow r = row;
  const double g1 = gamma_gas - 1.0;
  FLUTTERLAB_IVDEP
  for (int i = i0; i < i1; ++i) {
    const double nx = r.n[2 * i], ny = r.n[2 * i + 1];
    const double len = std::sqrt(nx * nx + ny * ny);
    const double hx = nx / len, hy = ny / len, vb = r.w[i] / len;
    const FarfieldOutside& e = outside_at<Free>(r, i);
    const double vni = r.u[i] * hx + r.v[i] * hy;
    const double vne = e.u * hx + e.v * hy;
    const double r_out = vni + 2.0 * r.c[i] / g1;
    const double r_in = vne - 2.0 * e.c / g1;
    const double vn = 0.5 * (r_out + r_in);
    r.len[i] = len, r.nhx[i] = hx, r.nhy[i] = hy, r.vni[i] = vni, r.vne[i] = vne, r.vn[i] = vn;
    r.cb[i] = 0.25 * g1 * (r_out - r_in);
    r.out[i] = vn - vb > 0.0;
  }
}

template <bool Free>
void boundary_entropy(const RiemannRow& r, int i0, int i1) {
  for (int i = i0; i < i1; ++i)
    r.s[i] = r.out[i] ? r.p[i] / std::pow(r.rho[i], gamma_gas) : outside_at<Free>(r, i).s;
}

template <bool Free, bool Lambda>
FLUTTERLAB_VECTOR_CLONES void riemann_flux(const RiemannRow& row, int i0, int i1) {
  const RiemannRow r = row;
  const double g1 = gamma_gas - 1.0;
  FLUTTERLAB_IVDEP
  for (int i = i0; i < i1; ++i) {
    const double nx = r.n[2 * i], ny = r.n[2 * i + 1], w = r.w[i];
    const double hx = r.nhx[i], hy = r.nhy[i], vn = r.vn[i], c = r.cb[i];
    const FarfieldOutside& e = outside_at<Free>(r, i);
    // The tangential velocity from upwind: inside where the flow leaves, else outside (the
    // choice made of the operands, so the loop has no branch).
    const bool leaves = r.out[i] != 0;
    const double vni = r.vni[i], vne = r.vne[i], ui = r.u[i], vi = r.v[i], eu = e.u, ev = e.v;
    const double from_u = leaves ? ui : eu, from_v = leaves ? vi : ev, from_vn = leaves ? vni : vne;
    const double ut = from_u - from_vn * hx, vt = from_v - from_vn * hy;
    const double x = c * c / (gamma_gas * r.s[i]);
    const double rho = gamma_gas == 1.4 ? x * x * std::sqrt(x) : std::pow(x, 1.0 / g1);  // x^2.5 for air
    const Conserved Ub = conserved(rho, ut + vn * hx, vt + vn * hy, rho * c * c / gamma_gas);
    const double ub = Ub[1] / Ub[0], vb = Ub[2] / Ub[0], pb = pressure(Ub);
    const Conserved f = flux_normal(Ub, ub, vb, pb, Vec2(nx, ny));
    for (int q = 0; q < 4; ++q) r.flux[i][q] = f[q] - w * Ub[q];
    if constexpr (Lambda) r.lambda[i] = std::abs(ub * nx + vb * ny - w) + sound_speed(Ub[0], pb) * r.len[i];
  }
}

}  // namespace

void EulerResidual::set_farfield_states(std::vector<Conserved> states) {
  farfield_states_ = std::move(states);
  outside_.clear();
  for (const Conserved& e : farfield_states_) {
    const double pe = pressure(e);
    outside_.push_back({e[1] / e[0], e[2] / e[0], sound_speed(e[0], pe), pe / std::pow(e[0], gamma_gas)});
  }
}

void EulerResidual::farfield_terms(const mesh::FaceGeometry& g, bool with_spectral_radius, int i0,
                                   int i1) const {
  const mesh::OMesh& m = *mesh_;
  const int ni = m.ni(), nj = m.nj();
  const FarfieldOutside free{freestream_.u(), freestream_.v(), 1.0, freestream_.p()};  // rho_inf = a_inf = 1
  auto row = [&](int j, const std::vector<Vec2>& normal, const std::vector<double>& sweep,
                 const FarfieldOutside* outside, std::vector<Conserved>& flux, std::vector<double>& lambda) {
    const std::size_t base = static_cast<std::size_t>(j) * ni;
    double* s = riemann_scratch_.data();
    const std::size_t n = static_cast<std::size_t>(ni);
    const RiemannRow r{u_.data() + base,
                       v_.data() + base,
                       p_.data() + base,
                       c_.data() + base,
                       U_.q[0].data() + base,
                       normal.front().data(),
                       sweep.data(),
                       outside,
                       free,
                       s,
                       s + n,
                       s + 2 * n,
                       s + 3 * n,
                       s + 4 * n,
                       s + 5 * n,
                       s + 6 * n,
                       s + 7 * n,
                       riemann_out_.data(),
                       flux.data(),
                       lambda.data()};
    if (outside) {
      riemann_invariants<false>(r, i0, i1);
      boundary_entropy<false>(r, i0, i1);
      with_spectral_radius ? riemann_flux<false, true>(r, i0, i1) : riemann_flux<false, false>(r, i0, i1);
    } else {
      riemann_invariants<true>(r, i0, i1);
      boundary_entropy<true>(r, i0, i1);
      with_spectral_radius ? riemann_flux<true, true>(r, i0, i1) : riemann_flux<true, false>(r, i0, i1);
    }
  };
  if (options_.inner != InnerBoundary::wall)
    row(0, g.wall_normal, g.wall_sweep, nullptr, wall_flux_, wall_lambda_);
  row(nj - 1, g.far_normal, g.far_sweep, outside_.empty() ? nullptr : outside_.data(), far_flux_,
      far_lambda_);
}

// 4. The boundary terms of the wall and far-field rows, added after the faces' balances (plain
//    pointers: the loops vectorise).
FLUTTERLAB_VECTOR_CLONES void EulerResidual::boundaries(const mesh::FaceGeometry& g,
                                                        bool with_spectral_radius, int j0, int j1,
                                                        Residual& out) const {
  const mesh::OMesh& m = *mesh_;
  const int ni = m.ni(), nj = m.nj();
  Conserved* flux = out.flux.data();
  double* radius = with_spectral_radius ? out.spectral_radius.data() : nullptr;
  // The Riemann boundary's terms of a row's nodes [base, base + ni).
  auto add = [&](std::size_t base, const std::vector<Conserved>& row_flux,
                 const std::vector<double>& lambda) {
    Conserved* f = flux + base;
    const Conserved* b = row_flux.data();
    FLUTTERLAB_IVDEP
    for (int i = 0; i < ni; ++i)
      for (int q = 0; q < 4; ++q) f[i][q] += b[i][q];
    if (radius) {
      FLUTTERLAB_IVDEP
      for (int i = 0; i < ni; ++i) radius[base + i] += lambda[i];
    }
  };
  if (j0 == 0) {  // the wall row: nodes 0 .. ni - 1
    if (options_.inner == InnerBoundary::wall) {
      const double* nw = g.wall_normal.front().data();  // x and y interleaved
      const double* sweep = g.wall_sweep.data();
      const double *p = p_.data(), *c = c_.data();
      FLUTTERLAB_IVDEP
      for (int i = 0; i < ni; ++i) {
        flux[i][1] += p[i] * nw[2 * i];
        flux[i][2] += p[i] * nw[2 * i + 1];
        flux[i][3] += p[i] * sweep[i];
      }
      if (radius) {
        FLUTTERLAB_IVDEP
        for (int i = 0; i < ni; ++i)
          radius[i] += c[i] * std::sqrt(nw[2 * i] * nw[2 * i] + nw[2 * i + 1] * nw[2 * i + 1]);
      }
    } else {
      add(0, wall_flux_, wall_lambda_);
    }
  }
  if (j1 == nj) add(static_cast<std::size_t>(m.node(0, nj - 1)), far_flux_, far_lambda_);
}

}  // namespace flutterlab::flow
