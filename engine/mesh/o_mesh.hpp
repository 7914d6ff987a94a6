#pragma once
// Structured O-mesh about an airfoil, in chords, for node-centred finite volumes.
//
// Node (i, j) has index j * ni + i: i = 0 .. ni-1 around (periodic; i = 0 is the trailing edge, then
// the lower surface to the leading edge and the upper surface back), j = 0 on the airfoil .. nj-1 on
// the far-field circle (radius farfield_chords about midchord). With this ordering every cell
// (i, j), (i+1, j), (i+1, j+1), (i, j+1) is counter-clockwise (positive area).
//
// Around: a cosine law in the angle t (x = (1 + cos t) / 2) clusters points at the leading and
// trailing edges; an extra density bump at the hinge clusters them there. Outwards: geometric
// growth from a first spacing of 0.6 / ni chords; a ray leaves each surface point along its normal
// and bends into the radial direction to a far-field point equally spaced in angle.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/errors.hpp"
#include "engine/core/types.hpp"
#include "engine/geometry/airfoil.hpp"

namespace flutterlab::mesh {

struct OMeshOptions {
  int ni = 128;                         // points around
  int nj = 32;                          // rings, airfoil to far field
  double farfield_chords = 25.0;        // far-field radius about midchord
  double hinge_x_over_c = 0.75;         // clustering at the hinge (<= 0 or >= 1: none)
  double le_te_spacing_floor = 0.0015;  // smallest spacing along the surface at LE / TE, chords
  // > 0: the mesh lines leaving the surface within this arc length of the trailing edge, chords,
  // turn from the surface normal towards the trailing edge's bisector in proportion to their
  // distance from it, so the fan behind a sharp trailing edge is filled with lines, and the LE / TE
  // spacing floor scales as 128 / ni: the whole family refines there (docs/engine.md, "Grid
  // convergence"). 0: every line leaves along the surface normal, and the fan is two cells wide on
  // every mesh.
  double trailing_edge_fan_chords = 0.0;
};

/// Presets of docs/design.md 3.1: coarse 64 x 16, paper 128 x 32 (4,096 nodes; the paper's 4,092),
/// fine 256 x 64. Throws InvalidInput on mesh.preset for other names.
OMeshOptions o_mesh_preset(const std::string& name);
/// The same presets; nullopt for a name that is none of them.
std::optional<OMeshOptions> find_o_mesh_preset(std::string_view name);

/// Smallest O-mesh make_o_mesh builds: points around and rings out.
inline constexpr int min_o_mesh_ni = 16;
inline constexpr int min_o_mesh_nj = 4;
/// The O-mesh's rules on its size, as input errors on mesh.ni and mesh.nj (empty when both hold):
/// ni even (coarsen_o_mesh, the multigrid's coarse level, takes every other point around) and
/// >= min_o_mesh_ni; nj >= min_o_mesh_nj. make_o_mesh throws InvalidInput with these errors, and
/// simulation::validate reports them when a case is admitted (the one place the rule is written).
std::vector<InputError> check_o_mesh_size(int ni, int nj);

class OMesh {
 public:
  int ni() const { return ni_; }
  int nj() const { return nj_; }
  Index n_nodes() const { return static_cast<Index>(ni_) * nj_; }
  Index node(int i, int j) const { return static_cast<Index>(j) * ni_ + ((i % ni_) + ni_) % ni_; }
  const std::vector<Vec2>& nodes() const { return nodes_; }  // undeformed positions
  double farfield_radius() const { return farfield_radius_; }
  /// Distance fraction of each node from the airfoil (0 on it, 1 at the far field), along its ray.
  const std::vector<double>& distance_fraction() const { return distance_fraction_; }

  friend OMesh make_o_mesh(const geometry::Airfoil& airfoil, const OMeshOptions& options);
  /// The O-mesh of every other node (the multigrid coarse level): around, the even i; outwards,
  /// the even j and always the far field. fine_i / fine_j: the fine index of each coarse i / j.
  OMesh coarsen_o_mesh(const OMesh& fine, std::vector<int>& fine_i, std::vector<int>& fine_j);
  friend OMesh coarsen_o_mesh(const OMesh& fine, std::vector<int>& fine_i, std::vector<int>& fine_j);

 private:
  int ni_ = 0, nj_ = 0;
  double farfield_radius_ = 0.0;
  std::vector<Vec2> nodes_;
  std::vector<double> distance_fraction_;
};

OMesh make_o_mesh(const geometry::Airfoil& airfoil, const OMeshOptions& options);
/// The O-mesh of every other node (the multigrid coarse level): around, the even i; outwards,
/// the even j and always the far field. fine_i / fine_j: the fine index of each coarse i / j.
OMesh coarsen_o_mesh(const OMesh& fine, std::vector<int>& fine_i, std::vector<int>& fine_j);

/// Signed area of quad cell (i, j) .. (i+1, j+1) for node positions x.
double cell_area(const OMesh& mesh, const std::vector<Vec2>& x, int i, int j);
/// Smallest cell area of the mesh at positions x.
double min_cell_area(const OMesh& mesh, const std::vector<Vec2>& x);

}  // namespace flutterlab::mesh
