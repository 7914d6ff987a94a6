#include "engine/mesh/o_mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/mesh/deformation.hpp"
#include "engine/mesh/dual_metrics.hpp"

namespace flutterlab::mesh {
namespace {

OMesh preset_mesh(const std::string& airfoil, const std::string& preset) {
  return make_o_mesh(geometry::Airfoil::from_name(airfoil), o_mesh_preset(preset));
}

TEST(OMesh, EveryCellAreaIsPositiveOnAllPresets) {
  for (const char* af : {"NACA0012", "NACA64A006", "NACA2412"})
    for (const char* p : {"coarse", "paper", "fine"}) {
      const OMesh m = preset_mesh(af, p);
      EXPECT_GT(min_cell_area(m, m.nodes()), 0.0) << af << " " << p;
    }
}

TEST(OMesh, PaperPresetHasAbout4100NodesAndFarFieldAt25Chords) {
  const OMesh m = preset_mesh("NACA0012", "paper");
  EXPECT_EQ(m.ni(), 128);
  EXPECT_NEAR(static_cast<double>(m.n_nodes()), 4100.0, 50.0);
  for (int i = 0; i < m.ni(); ++i)
    EXPECT_NEAR((m.nodes()[m.node(i, m.nj() - 1)] - Vec2(0.5, 0.0)).norm(), 25.0, 1e-12);
}

TEST(OMesh, SurfacePointsLieOnTheAirfoilAndClusterAtLeadingAndTrailingEdge) {
  const auto af = geometry::Airfoil::from_name("NACA0012");
  const OMesh m = make_o_mesh(af, o_mesh_preset("paper"));
  double ds_le = 1e9, ds_mid = 0.0;
  for (int i = 0; i < m.ni(); ++i) {
    const Vec2 p = m.nodes()[m.node(i, 0)];
    EXPECT_NEAR(std::abs(p.y()), af.half_thickness(p.x()), 1e-12);
    const double ds = (m.nodes()[m.node(i + 1, 0)] - p).norm();
    if (p.x() < 0.02) ds_le = std::min(ds_le, ds);
    if (std::abs(p.x() - 0.5) < 0.05) ds_mid = std::max(ds_mid, ds);
  }
  EXPECT_LT(ds_le, 0.3 * ds_mid);
}

// The O-mesh's lines leave the surface along its normal; at a sharp trailing edge the normals of
// the two surfaces differ by about 164 deg (NACA 0012), so the fan between them is two cells wide
// on every mesh unless mesh.trailing_edge_fan_chords turns the lines near the edge towards its
// bisector. Measured: the spacing across the wake (the seam i = 0 to the line i = 1) at the ring
// nearest x = 1.17, behind the trailing edge.
double wake_spacing(int ni, double fan) {
  OMeshOptions o = o_mesh_preset("paper");
  o.ni = ni;
  o.nj = ni / 4;
  o.trailing_edge_fan_chords = fan;
  const OMesh m = make_o_mesh(geometry::Airfoil::from_name("NACA0012"), o);
  int j = 0;
  while (j + 1 < m.nj() && m.nodes()[m.node(0, j)].x() < 1.17) ++j;
  return (m.nodes()[m.node(1, j)] - m.nodes()[m.node(0, j)]).norm();
}

TEST(OMesh, TheTrailingEdgeFanRefinesTheWakeWithTheMeshAndTheNormalLinesDoNot) {
  for (int ni : {128, 256}) {
    // Along the normals the first line off the seam rises from the same surface point on every
    // mesh (the LE / TE spacing floor): the spacing across the wake hardly shrinks (measured 8 %,
    // the ring nearest x = 1.17 lying a little nearer the edge on the finer mesh).
    EXPECT_GT(wake_spacing(2 * ni, 0.0) / wake_spacing(ni, 0.0), 0.85) << ni;
    // Fanned, it halves with each doubling of the points around (2 to within 25 %).
    EXPECT_NEAR(wake_spacing(ni, 0.05) / wake_spacing(2 * ni, 0.05), 2.0, 0.5) << ni;
  }
  EXPECT_LT(wake_spacing(128, 0.05), 0.1 * wake_spacing(128, 0.0));
}

TEST(OMesh, EveryCellAreaIsPositiveWithTheTrailingEdgeFan) {
  for (const char* af : {"NACA0012", "NACA64A006", "NACA2412"})
    for (int ni : {64, 128, 256, 512})
      for (double fan : {0.005, 0.05, 0.2, 0.5}) {
        OMeshOptions o = o_mesh_preset("paper");
        o.ni = ni;
        o.nj = ni / 4;
        o.trailing_edge_fan_chords = fan;
        const OMesh m = make_o_mesh(geometry::Airfoil::from_name(af), o);
        EXPECT_GT(min_cell_area(m, m.nodes()), 0.0) << af << " " << ni << " " << fan;
      }
}

TEST(DualMetrics, DualCellsAreClosedAndTileTheAnnulus) {
  const OMesh m = preset_mesh("NACA0012", "coarse");
  const EdgeTopology t = make_edge_topology(m);
  const FaceGeometry g = compute_face_geometry(m, t, m.nodes());
  std::vector<Vec2> sum(m.n_nodes(), Vec2(0, 0));
  for (int e = 0; e < t.n_edges(); ++e) {
    sum[t.a[e]] += g.edge_normal[e];
    sum[t.b[e]] -= g.edge_normal[e];
  }
  for (int i = 0; i < m.ni(); ++i) {
    sum[m.node(i, 0)] += g.wall_normal[i];
    sum[m.node(i, m.nj() - 1)] += g.far_normal[i];
  }
  for (const Vec2& s : sum) EXPECT_LT(s.norm(), 1e-12);
  const std::vector<double> area = compute_dual_areas(m, t, m.nodes());
  double total = 0.0, cells = 0.0;
  for (double a : area) {
    EXPECT_GT(a, 0.0);
    total += a;
  }
  for (int j = 0; j + 1 < m.nj(); ++j)
    for (int i = 0; i < m.ni(); ++i) cells += cell_area(m, m.nodes(), i, j);
  EXPECT_NEAR(total, cells, 1e-9 * cells);
}

// A coarse mesh moved between two poses (pitch, plunge and flap all change) during dt = 0.3.
struct MovedMesh {
  OMesh m;
  EdgeTopology t;
  std::vector<Vec2> x0, x1;
  double dt = 0.3;
};
MovedMesh moved_mesh(const char* airfoil, double pitch_axis_x) {
  const auto af = geometry::Airfoil::from_name(airfoil);
  MovedMesh s{make_o_mesh(af, o_mesh_preset("coarse")), {}, {}, {}};
  s.t = make_edge_topology(s.m);
  const MeshDeformer d(s.m, af, {pitch_axis_x, 0.75});
  s.x0 = d.positions({0.02, 0.03, 0.05});
  s.x1 = d.positions({-0.05, 0.10, -0.12});
  return s;
}

TEST(DualMetrics, SweptAreasMatchTheChangeOfDualAreas) {
  const auto& [m, t, x0, x1, dt] = moved_mesh("NACA0012", 0.25);
  const FaceGeometry g = compute_face_motion(m, t, x0, x1, dt);
  const std::vector<double> v0 = compute_dual_areas(m, t, x0), v1 = compute_dual_areas(m, t, x1);
  std::vector<double> swept(m.n_nodes(), 0.0);
  for (int e = 0; e < t.n_edges(); ++e) {
    swept[t.a[e]] += g.edge_sweep[e] * dt;
    swept[t.b[e]] -= g.edge_sweep[e] * dt;
  }
  for (int i = 0; i < m.ni(); ++i) {
    swept[m.node(i, 0)] += g.wall_sweep[i] * dt;
    swept[m.node(i, m.nj() - 1)] += g.far_sweep[i] * dt;
  }
  for (Index n = 0; n < m.n_nodes(); ++n) EXPECT_NEAR(v1[n] - v0[n], swept[n], 1e-14 * (1.0 + v0[n]));
}

TEST(MeshDeformer, WallFollowsTheSectionAndFarFieldStays) {
  const auto af = geometry::Airfoil::from_name("NACA0012");
  const OMesh m = make_o_mesh(af, o_mesh_preset("paper"));
  MeshDeformer d(m, af, {0.25, 0.75});
  const SectionPose pose{-0.04, 10.0 * deg_to_rad, 10.0 * deg_to_rad};  // the paper's Fig. 2
  const std::vector<Vec2> x = d.positions(pose);
  EXPECT_GT(min_cell_area(m, x), 0.0);
  for (int i = 0; i < m.ni(); ++i) {
    EXPECT_LT((x[m.node(i, m.nj() - 1)] - m.nodes()[m.node(i, m.nj() - 1)]).norm(), 1e-12);
    const Vec2 body = m.nodes()[m.node(i, 0)];
    if (!d.on_flap(i)) {
      EXPECT_LT((x[m.node(i, 0)] - d.rigid_point(body, pose)).norm(), 1e-12);
    }
  }
  // Nose up: the leading edge rises; plunge h = xi b = -0.02 c (up); flap down: the TE goes down
  // relative to the rigid position.
  EXPECT_GT(x[m.node(m.ni() / 2, 0)].y(), 0.0);
  const Vec2 te_rigid = d.rigid_point(Vec2(1.0, 0.0), pose);
  EXPECT_LT(x[m.node(0, 0)].y(), te_rigid.y() - 0.03);
  EXPECT_FALSE(d.spring_nodes().empty());
}

}  // namespace
// The spring network is in equilibrium for any flap angle: each spring node's displacement is the
// stiffness-weighted (1 / undeformed length) mean of its four neighbours', the flap's wall nodes are
// rotated about the hinge, and the displacements scale with (R(-beta) - I), here at 10 and -25 deg.
TEST(MeshDeformer, SpringNetworkIsInEquilibriumAtAnyFlapAngle) {
  const auto af = geometry::Airfoil::from_name("NACA64A006");
  const OMesh m = make_o_mesh(af, o_mesh_preset("coarse"));
  MeshDeformer d(m, af, {0.4, 0.75});
  const auto& x0 = m.nodes();
  for (double beta_deg : {10.0, -25.0}) {
    const double beta = beta_deg * deg_to_rad;
    const std::vector<Vec2> x = d.positions({0.0, 0.0, beta});
    double worst = 0.0, largest = 0.0;
    for (int n : d.spring_nodes()) {
      const int i = n % m.ni(), j = n / m.ni();
      Vec2 sum(0, 0);
      double ksum = 0.0;
      for (Index k : {m.node(i - 1, j), m.node(i + 1, j), m.node(i, j - 1), m.node(i, j + 1)}) {
        const double kk = 1.0 / (x0[k] - x0[n]).norm();
        sum += kk * (x[k] - x0[k]);
        ksum += kk;
      }
      worst = std::max(worst, (x[n] - x0[n] - sum / ksum).norm());
      largest = std::max(largest, (x[n] - x0[n]).norm());
    }
    EXPECT_GT(largest, 1e-3);
    EXPECT_LT(worst, 1e-12) << "beta " << beta_deg << " deg";
    for (int i = 0; i < m.ni(); ++i) {
      const Vec2 w = x0[m.node(i, 0)];
      const Vec2 rel = w - d.hinge();
      const Vec2 want = d.on_flap(i) ? d.hinge() + Vec2(std::cos(beta) * rel.x() + std::sin(beta) * rel.y(),
                                                        -std::sin(beta) * rel.x() + std::cos(beta) * rel.y())
                                     : w;
      EXPECT_LT((x[m.node(i, 0)] - want).norm(), 1e-14);
    }
  }
}

// The one-pass moving-face geometry equals the separate functions: sweeps and midpoint normals of
// compute_face_motion, end normals of compute_face_geometry, areas of compute_dual_areas at x1.
TEST(DualMetrics, MovingFacesEqualTheSeparateComputations) {
  const auto& [m, t, x0, x1, dt] = moved_mesh("NACA64A006", 0.4);
  const FaceGeometry motion = compute_face_motion(m, t, x0, x1, dt), at1 = compute_face_geometry(m, t, x1);
  const std::vector<double> v1 = compute_dual_areas(m, t, x1);
  for (NormalsAt where : {NormalsAt::midpoint, NormalsAt::end}) {
    const MovingFaces f = compute_moving_faces(m, t, x0, x1, dt, where);
    const FaceGeometry& normals = where == NormalsAt::end ? at1 : motion;
    for (int e = 0; e < t.n_edges(); ++e) {
      EXPECT_DOUBLE_EQ(f.faces.edge_sweep[e], motion.edge_sweep[e]);
      EXPECT_LT((f.faces.edge_normal[e] - normals.edge_normal[e]).norm(), 1e-15);
    }
    for (int i = 0; i < m.ni(); ++i) {
      EXPECT_DOUBLE_EQ(f.faces.wall_sweep[i], motion.wall_sweep[i]);
      EXPECT_DOUBLE_EQ(f.faces.far_sweep[i], motion.far_sweep[i]);
      EXPECT_LT((f.faces.wall_normal[i] - normals.wall_normal[i]).norm(), 1e-15);
      EXPECT_LT((f.faces.far_normal[i] - normals.far_normal[i]).norm(), 1e-12);
    }
    for (Index n = 0; n < m.n_nodes(); ++n) EXPECT_NEAR(f.areas[n], v1[n], 1e-13 * (1.0 + v1[n]));
  }
  // And the sweeps are not all zero (the mesh did move).
  double swept = 0.0;
  for (double w : motion.edge_sweep) swept += std::abs(w);
  EXPECT_GT(swept, 1e-3);
}

}  // namespace flutterlab::mesh
