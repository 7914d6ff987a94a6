// The multigrid's grid levels (multigrid.hpp): the coarse O-meshes of every other node around and
// outwards (mesh/o_mesh.hpp coarsen_o_mesh), their transfer operators (injection at coincident
// nodes, the full-weighting restriction as a gather, bilinear interpolation in index space), and
// each level's geometry, steady or through a dual-time step, and far-field states.
#include <utility>

#include "engine/flow/multigrid.hpp"

namespace flutterlab::flow {

namespace {
std::vector<Vec2> subset(const std::vector<Vec2>& x_fine, const std::vector<int>& nodes) {
  std::vector<Vec2> x(nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k) x[k] = x_fine[nodes[k]];
  return x;
}
}  // namespace

CoarseLevels::CoarseLevels(const mesh::OMesh& fine, const MultigridOptions& options, InnerBoundary inner,
                           const Freestream& freestream)
    : options_(options) {
  const mesh::OMesh* finer = &fine;
  const std::vector<int>* finer_finest = nullptr;  // the finer level's map to the fine mesh (fine: identity)
  correction_smoothers_.emplace_back(fine.ni(), fine.nj(), options.correction_smoothing);
  for (int l = 1; l < options.levels; ++l) {
    if (finer->ni() / 2 < 16 || finer->nj() < 5) break;
    auto c = std::make_unique<Level>();
    std::vector<int> fi, fj;
    c->mesh = mesh::coarsen_o_mesh(*finer, fi, fj);
    c->topo = mesh::make_edge_topology(c->mesh);
    const int nic = c->mesh.ni(), njc = c->mesh.nj(), nif = finer->ni(), njf = finer->nj();
    c->node_of_finer.resize(static_cast<std::size_t>(c->mesh.n_nodes()));
    for (int j = 0; j < njc; ++j)
      for (int i = 0; i < nic; ++i)
        c->node_of_finer[c->mesh.node(i, j)] = static_cast<int>(finer->node(fi[i], fj[j]));
    c->finest_node.resize(c->node_of_finer.size());
    for (std::size_t k = 0; k < c->node_of_finer.size(); ++k)
      c->finest_node[k] = finer_finest ? (*finer_finest)[c->node_of_finer[k]] : c->node_of_finer[k];
    // Bilinear interpolation in index space: fine node (i, j) between coarse rings J0, J1 and
    // coarse points I0, I1 around.
    c->from_finer.resize(static_cast<std::size_t>(finer->n_nodes()));
    for (int j = 0; j < njf; ++j) {
      int J0 = 0, J1 = 0;
      double w1 = 0.0;
      for (int J = 0; J + 1 < njc; ++J)
        if (fj[J] <= j && j <= fj[J + 1]) {
          J0 = J;
          J1 = J + 1;
          w1 = static_cast<double>(j - fj[J]) / (fj[J + 1] - fj[J]);
          break;
        }
      for (int i = 0; i < nif; ++i) {
        Transfer t{};
        const int I0 = i / 2, I1 = (i % 2) ? (I0 + 1) % nic : I0;
        const double wi1 = (i % 2) ? 0.5 : 0.0;
        const int ci[2] = {I0, I1};
        const double wi[2] = {1.0 - wi1, wi1};
        const int cj[2] = {J0, J1};
        const double wj[2] = {1.0 - w1, w1};
        for (int a = 0; a < 2; ++a)
          for (int b = 0; b < 2; ++b) {
            const double w = wi[a] * wj[b];
            if (w <= 0.0) continue;
            t.coarse[t.count] = static_cast<int>(c->mesh.node(ci[a], cj[b]));
            t.weight[t.count] = w;
            ++t.count;
          }
        c->from_finer[finer->node(i, j)] = t;
      }
    }
    c->finer_ni = nif;
    c->finer_nj = njf;
    {
      std::vector<int> count(static_cast<std::size_t>(c->mesh.n_nodes()) + 1, 0);
      for (const Transfer& t : c->from_finer)
        for (int m = 0; m < t.count; ++m) ++count[static_cast<std::size_t>(t.coarse[m]) + 1];
      for (std::size_t k = 1; k < count.size(); ++k) count[k] += count[k - 1];
      c->restrict_begin = count;
      c->restrict_finer.resize(static_cast<std::size_t>(count.back()));
      c->restrict_weight.resize(static_cast<std::size_t>(count.back()));
      for (std::size_t f = 0; f < c->from_finer.size(); ++f) {
        const Transfer& t = c->from_finer[f];
        for (int m = 0; m < t.count; ++m) {
          const int slot = count[static_cast<std::size_t>(t.coarse[m])]++;
          c->restrict_finer[static_cast<std::size_t>(slot)] = static_cast<int>(f);
          c->restrict_weight[static_cast<std::size_t>(slot)] = t.weight[m];
        }
      }
    }
    ResidualOptions ro;
    ro.k2 = 0.0;
    ro.k4 = 0.0;
    ro.k2_constant = options.k2_coarse;
    ro.inner = inner;
    c->residual = std::make_unique<EulerResidual>(c->mesh, c->topo, ro, freestream);
    c->smoothing =
        ResidualSmoothing(nic, njc,
                          options.smoothing_epsilon >= 0.0
                              ? options.smoothing_epsilon
                              : ResidualSmoothing::epsilon_for(options.cfl_coarse, multigrid_smoothing_cfl));
    correction_smoothers_.emplace_back(nic, njc, options.correction_smoothing);
    levels_.push_back(std::move(c));
    finer = &levels_.back()->mesh;
    finer_finest = &levels_.back()->finest_node;
  }
  correction_smoothers_.pop_back();  // the coarsest level's corrections are not prolongated onto it
}

void CoarseLevels::set_positions(const std::vector<Vec2>& x_fine) {
  for (auto& c : levels_) {
    c->x = subset(x_fine, c->finest_node);
    c->g = mesh::compute_face_geometry(c->mesh, c->topo, c->x);
    c->V = mesh::compute_dual_areas(c->mesh, c->topo, c->x);
  }
}

void CoarseLevels::begin_step(const std::vector<Vec2>* x_prev, const std::vector<Vec2>* x_prev2,
                              const std::vector<Vec2>& x_n, double dt, const BdfWeights& weights) {
  step_ = {dt, weights};
  for (auto& c : levels_) {
    c->x_n = subset(x_n, c->finest_node);
    c->history = 0;
    if (x_prev) {
      const std::vector<Vec2> x_prev_here = subset(*x_prev, c->finest_node);
      c->sweep_prev = mesh::compute_face_motion(c->mesh, c->topo, x_prev_here, c->x_n, dt);
      c->history = 1;
      if (x_prev2) {
        c->sweep_prev2 =
            mesh::compute_face_motion(c->mesh, c->topo, subset(*x_prev2, c->finest_node), x_prev_here, dt);
        c->history = 2;
      }
    }
  }
}

void CoarseLevels::move_to(const std::vector<Vec2>& x_new) {
  for (auto& c : levels_) {
    c->x = subset(x_new, c->finest_node);
    mesh::compute_moving_faces(c->mesh, c->topo, c->x_n, c->x, step_.dt, mesh::NormalsAt::end, c->moving,
                               parallel_);
    std::swap(c->V, c->moving.areas);  // the two sets of arrays take turns: nothing is allocated
    std::swap(c->g, c->moving.faces);
    mesh::combine_bdf_sweeps(c->g, c->history >= 1 ? &c->sweep_prev : nullptr,
                             c->history >= 2 ? &c->sweep_prev2 : nullptr, step_.weights);
  }
}

void CoarseLevels::set_parallel(ParallelRows* parallel) {
  parallel_ = parallel;
  for (auto& c : levels_) c->residual->set_parallel(parallel);
}

void CoarseLevels::set_farfield_states(const std::vector<Conserved>& fine_states) {
  int stride = 1;
  for (auto& c : levels_) {
    stride *= 2;
    std::vector<Conserved> s;
    if (!fine_states.empty()) {
      s.resize(static_cast<std::size_t>(c->mesh.ni()));
      for (int i = 0; i < c->mesh.ni(); ++i) s[i] = fine_states[static_cast<std::size_t>(i) * stride];
    }
    c->residual->set_farfield_states(std::move(s));
  }
}

}  // namespace flutterlab::flow
