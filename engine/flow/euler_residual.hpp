#pragma once
// The spatial operator: node-centred finite volumes on the median dual of the O-mesh, returning the
// flux balance whose negative is d(V U)/dt. It knows nothing of time stepping.
//
//   d(V_i U_i)/dt = -R_i + D_i,
//   R_i = sum over the dual faces (i, k) of the central flux f_ik (central_flux.hpp) + boundaries,
//   D_i = sum over the dual faces of the JST dissipation d_ik (jst_dissipation.hpp),
// the boundaries' terms (wall tangency, Riemann far field) in boundary_conditions.cpp. This file
// holds the loops: the node arrays, the differences along the grid lines and the face balances.
#include <array>
#include <vector>

#include "engine/core/parallel_rows.hpp"
#include "engine/flow/ideal_gas.hpp"
#include "engine/mesh/dual_metrics.hpp"
#include "engine/mesh/o_mesh.hpp"

namespace flutterlab::flow {

enum class InnerBoundary {
  wall,      // the airfoil: flow tangency
  farfield,  // Riemann invariants as at the outer boundary (geometric-conservation tests only)
};

struct ResidualOptions {
  double k2 = 0.5;
  double k4 = 1.0 / 32.0;
  // A constant added to eps2 (first-order dissipation, lambda k2_constant (U_k - U_i)): the
  // multigrid's coarse levels (multigrid.hpp); 0 on the fine level.
  double k2_constant = 0.0;
  InnerBoundary inner = InnerBoundary::wall;
};

/// What one evaluation returns (arrays per node).
struct Residual {
  std::vector<Conserved> flux;          // R: convective + boundary flux balance
  std::vector<Conserved> dissipation;   // D (kept from the last evaluation that computed it)
  std::vector<double> spectral_radius;  // sum of face spectral radii (for local time steps)
};

/// A state outside the far-field boundary as the Riemann-invariant boundary uses it: velocity,
/// sound speed, entropy p / rho^gamma.
struct FarfieldOutside {
  double u, v, c, s;
};

class EulerResidual {
 public:
  /// `topology` must be make_edge_topology(mesh)'s: the evaluation walks the grid lines (throws
  /// std::invalid_argument otherwise).
  EulerResidual(const mesh::OMesh& mesh, const mesh::EdgeTopology& topology, const ResidualOptions& options,
                const Freestream& freestream);

  /// Fills out.flux; out.dissipation when `with_dissipation`; out.spectral_radius when
  /// `with_spectral_radius` or `with_dissipation` (the dissipation is scaled by it). Arrays not
  /// filled keep their last values.
  void evaluate(const std::vector<Conserved>& U, const mesh::FaceGeometry& g, bool with_dissipation,
                Residual& out, bool with_spectral_radius = true) const;

  /// Node-by-node work fused into evaluate()'s passes over the grid rows, so that a time step's
  /// loops hand out fewer parallel regions (docs/engine.md, "Threads"). Each is called as
  /// f(chunk, j0, j1) by the chunk of rows [j0, j1) that computes those rows (the chunks of
  /// for_rows over the mesh's rows), serially in the caller when the loop is not split:
  ///  - `before`, ahead of the chunk's node arrays: it may write U's rows [j0, j1) (and any
  ///    per-node array of those rows), which the chunk then reads;
  ///  - `after`, once the chunk's node balances (boundaries included) are done: it may read and
  ///    write out's rows [j0, j1).
  /// The arithmetic of every node is the same as running each part in a loop of its own.
  struct RowWork {
    const ChunkFunction* before = nullptr;
    const ChunkFunction* after = nullptr;
  };
  void evaluate(const std::vector<Conserved>& U, const mesh::FaceGeometry& g, bool with_dissipation,
                Residual& out, bool with_spectral_radius, const RowWork& fused) const;

  /// The executor its loops split over grid rows on (nullptr: serial; not owned). Any gives the
  /// same bits: each row's faces and nodes are computed as the serial loop does, a chunk
  /// recomputing the j-faces from the row below it into its own row buffers.
  void set_parallel(ParallelRows* parallel);
  ParallelRows* parallel() const { return parallel_; }

  /// The state outside the far-field boundary, per far-field node (i); empty = the freestream.
  void set_farfield_states(std::vector<Conserved> states);
  const std::vector<Conserved>& farfield_states() const { return farfield_states_; }
  const Freestream& freestream() const { return freestream_; }
  const ResidualOptions& options() const { return options_; }
  const mesh::OMesh& mesh() const { return *mesh_; }

  /// Four components per node (or per face of one grid row), one array each: the layout the
  /// face loops vectorise on.
  struct Components {
    std::array<std::vector<double>, 4> q;
    void resize(std::size_t n) {
      for (auto& c : q) c.assign(n, 0.0);
    }
  };
  /// What the faces of one grid row give: convective flux, dissipation, spectral radius.
  struct RowFaces {
    Components flux, dissipation;
    std::vector<double> lambda;
    void resize(std::size_t n) {
      flux.resize(n);
      dissipation.resize(n);
      lambda.assign(n, 0.0);
    }
  };

 private:
  // The faces of one chunk of rows: i-faces of the current row; j-faces towards the next row and
  // from the previous one.
  struct ChunkFaces {
    RowFaces i, j_next, j_prev;
  };
  template <bool Lambda, bool Dissipation>
  void evaluate_rows(const mesh::FaceGeometry& g, Residual& out, int j0, int j1, ChunkFaces& faces) const;
  void node_arrays(const std::vector<Conserved>& U, bool with_spectral_radius, bool with_dissipation, int j0,
                   int j1) const;
  void j_differences(int j0, int j1) const;
  void farfield_terms(const mesh::FaceGeometry& g, bool with_spectral_radius, int i0, int i1) const;
  void boundaries(const mesh::FaceGeometry& g, bool with_spectral_radius, int j0, int j1,
                  Residual& out) const;

  const mesh::OMesh* mesh_;
  const mesh::EdgeTopology* topo_;
  ResidualOptions options_;
  Freestream freestream_;
  std::vector<Conserved> farfield_states_;
  std::vector<FarfieldOutside> outside_;  // farfield_states_ as the Riemann boundary uses them
  ParallelRows* parallel_ = nullptr;
  // Scratch (per evaluation): node arrays, and per chunk of rows the faces of its current row (a
  // zero row stands for the missing j-faces)
  mutable Components U_, lap_i_, lap_j_;
  mutable std::vector<double> p_, u_, v_, c_, nu_i_, nu_j_;
  mutable std::vector<ChunkFaces> chunk_faces_;
  // The Riemann far-field boundary's flux and spectral radius per node around, of the far-field
  // row and (inner boundary farfield) the wall row: computed split over i before the faces, so
  // the chunk with the row only adds them.
  mutable std::vector<Conserved> far_flux_, wall_flux_;
  mutable std::vector<double> far_lambda_, wall_lambda_;
  // The Riemann boundary's per-node scratch of one row (boundary_conditions.cpp): 8 arrays of ni
  // values, and whether the flow leaves there.
  mutable std::vector<double> riemann_scratch_;
  mutable std::vector<char> riemann_out_;
  RowFaces no_faces_;
};
}  // namespace flutterlab::flow
