#include "engine/case/case_mesh.hpp"

#include <optional>
#include <string>

namespace flutterlab::simulation {
namespace {
mesh::OMeshOptions with_overrides(mesh::OMeshOptions o, const MeshSpec& m) {
  if (m.ni > 0) o.ni = m.ni;
  if (m.nj > 0) o.nj = m.nj;
  o.farfield_chords = m.farfield_chords;
  o.trailing_edge_fan_chords = m.trailing_edge_fan_chords;
  return o;
}
long long node_count(const mesh::OMeshOptions& o) { return static_cast<long long>(o.ni) * o.nj; }
}  // namespace

mesh::OMeshOptions effective_mesh_options(const MeshSpec& m) {
  return with_overrides(mesh::o_mesh_preset(m.preset), m);
}

long long effective_mesh_node_count(const MeshSpec& m) { return node_count(effective_mesh_options(m)); }

std::vector<InputError> check_mesh(const MeshSpec& m) {
  const std::optional<mesh::OMeshOptions> preset = mesh::find_o_mesh_preset(m.preset);
  if (!preset) return {};
  const mesh::OMeshOptions o = with_overrides(*preset, m);
  std::vector<InputError> errors = mesh::check_o_mesh_size(o.ni, o.nj);
  const long long nodes = node_count(o);
  if (nodes > max_mesh_nodes)
    errors.push_back({"mesh.ni", "mesh too large: ni x nj must be at most 300,000, got " +
                                     std::to_string(o.ni) + " x " + std::to_string(o.nj) + " = " +
                                     std::to_string(nodes)});
  return errors;
}

}  // namespace flutterlab::simulation
