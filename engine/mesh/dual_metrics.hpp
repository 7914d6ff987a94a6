#pragma once
// Median-dual metrics of the O-mesh (node-centred finite volumes; the paper's linear elements with a
// lumped mass matrix): the dual cell of a node is bounded by the segments joining edge midpoints to
// the centroids (mean of the four nodes) of the adjacent quads, and on the airfoil and far field by
// the half edges.
//
// Edges: first the "i edges" (i, j) -> (i+1, j) for every ring j, then the "j edges"
// (i, j) -> (i, j+1). Edge e joins nodes a[e] -> b[e]; its dual-face normal is integrated over the
// face (length times unit normal) and points from a to b.
//
// Geometric conservation law. The dual cell is a polygon whose vertices are linear in the node
// positions, so its area is quadratic in them; for nodes moving linearly from x0 to x1 over dt,
//   V(x1) - V(x0) = dt * sum over faces of sweep,   sweep = vbar . n((x0 + x1) / 2),
// exactly (vbar: the mean velocity of the segment's end points). compute_face_motion returns those
// normals and sweeps, so a uniform flow stays uniform on any moving mesh to round-off.
#include <vector>

#include "engine/core/bdf.hpp"
#include "engine/core/parallel_rows.hpp"
#include "engine/core/types.hpp"
#include "engine/mesh/o_mesh.hpp"

namespace flutterlab::mesh {

/// Mesh connectivity, fixed for a mesh (computed once).
struct EdgeTopology {
  std::vector<int> a, b;  // end nodes of each edge
  int n_i_edges = 0;      // edges [0, n_i_edges) run around, the rest outwards
  int n_edges() const { return static_cast<int>(a.size()); }
};
EdgeTopology make_edge_topology(const OMesh& mesh);

/// Face normals (integrated) and sweep rates (area per unit time swept by the face, positive
/// towards b / out of the fluid) of one geometry state.
struct FaceGeometry {
  std::vector<Vec2> edge_normal;   // per edge, from a to b
  std::vector<double> edge_sweep;  // per edge
  std::vector<Vec2> wall_normal;   // per wall node (j = 0), out of the fluid (into the airfoil)
  std::vector<double> wall_sweep;
  std::vector<Vec2> far_normal;  // per far-field node (j = nj-1), out of the domain
  std::vector<double> far_sweep;
};

/// Normals at positions x, no motion (sweeps zero).
FaceGeometry compute_face_geometry(const OMesh& mesh, const EdgeTopology& topo, const std::vector<Vec2>& x);
/// Normals at (x0 + x1) / 2 and sweeps for the nodes moving linearly from x0 to x1 during dt.
FaceGeometry compute_face_motion(const OMesh& mesh, const EdgeTopology& topo, const std::vector<Vec2>& x0,
                                 const std::vector<Vec2>& x1, double dt);
/// Both at once, for nodes moving linearly from x0 to x1 during dt: the sweeps of compute_face_motion,
/// the normals at (x0 + x1) / 2 (NormalsAt::midpoint: the explicit stages') or at x1 (NormalsAt::end:
/// the dual-time level's), and the dual areas at x1. One pass over the faces.
enum class NormalsAt { midpoint, end };
/// What a walk over the faces computes on the way (kept between calls: no allocation): the node
/// positions and the cell centroids at x0 and x1, x and y in arrays of their own, and each face's
/// two segments' shares of the dual areas.
struct FaceScratch {
  std::vector<double> x0x, x0y, x1x, x1y, c0x, c0y, c1x, c1y;
  std::vector<double> area_share;
};
struct MovingFaces {
  FaceGeometry faces;
  std::vector<double> areas;  // at x1
  FaceScratch scratch;
};
MovingFaces compute_moving_faces(const OMesh& mesh, const EdgeTopology& topo, const std::vector<Vec2>& x0,
                                 const std::vector<Vec2>& x1, double dt, NormalsAt normals_at);
/// The same into `out`, reusing its storage (the dual-time sub-iterations move the mesh each time),
/// its loops split over grid rows on `parallel` (nullptr: serial; the same bits on any).
void compute_moving_faces(const OMesh& mesh, const EdgeTopology& topo, const std::vector<Vec2>& x0,
                          const std::vector<Vec2>& x1, double dt, NormalsAt normals_at, MovingFaces& out,
                          ParallelRows* parallel = nullptr);
/// The BDF sweeps of a dual-time step, in place (engine/core/bdf.hpp): for every face
///   s = c_new s(n -> n+1) + sweep_prev s(n-1 -> n) + sweep_prev2 s(n-2 -> n-1),
/// `previous` the sweeps s(n-1 -> n) (null for BDF1), `previous2` s(n-2 -> n-1) (null below
/// BDF3); the GCL of the scheme holds with these.
void combine_bdf_sweeps(FaceGeometry& faces, const FaceGeometry* previous, const FaceGeometry* previous2,
                        const BdfWeights& w);
/// Median-dual areas at positions x.
std::vector<double> compute_dual_areas(const OMesh& mesh, const EdgeTopology& topo,
                                       const std::vector<Vec2>& x);

}  // namespace flutterlab::mesh
