// Steady NACA 0012 on the paper mesh (128 x 32, far field at 25 chords) against
// docs/validation.md (Vassberg & Jameson 2010; AGARD AR-211).
#include <gtest/gtest.h>

#include <cmath>
#include <variant>

#include "engine/case/presets.hpp"
#include "engine/runs/run_case.hpp"

namespace flutterlab {
namespace {

simulation::RunResult run_preset(const char* name) {
  simulation::Case c = simulation::find_preset(name)->value;
  c.numerics.residual_drop_orders = 7.0;
  return runs::run_case(simulation::ValidatedCase::validate(c), {});
}

TEST(EulerSteadyValidation, Naca0012Mach080Alpha125LiftDragAndShockOnPaperMesh) {
  const simulation::RunResult r = run_preset("naca0012_m080_a125");
  EXPECT_GE(r.number("cl"), 0.33);
  EXPECT_LE(r.number("cl"), 0.37);
  EXPECT_GE(r.number("cd"), 0.019);
  EXPECT_LE(r.number("cd"), 0.026);
  EXPECT_NEAR(r.number("shock_x_over_c_upper"), 0.62, 0.05);  // AR-211: strong upper shock near 62 %
  EXPECT_NEAR(r.number("shock_x_over_c_lower"), 0.35, 0.06);  // weak lower shock near 35 %
  EXPECT_LT(r.number("cm_quarter"), -0.02);                   // AR-211: about -0.03 to -0.04
  EXPECT_GT(r.number("cm_quarter"), -0.05);
}

TEST(EulerSteadyValidation, Naca0012Mach050Alpha125LiftWithinTwoPerCentAndNearlyNoDrag) {
  const simulation::RunResult r = run_preset("naca0012_m050_a125");
  EXPECT_NEAR(r.number("cl"), 0.1798, 0.02 * 0.1798);  // Vassberg & Jameson: 0.179784 extrapolated
  EXPECT_LT(r.number("cd"), 1e-3);
  EXPECT_TRUE(std::isnan(r.number("shock_x_over_c_upper")));
}

// The O-mesh's lines leave the surface along its normal, so the fan behind the sharp trailing edge
// is two cells wide on every mesh; filled with lines (mesh.trailing_edge_fan_chords), the paper
// mesh's transonic lift falls into the band of CFL3D's fine meshes (Vassberg & Jameson: 0.359073
// on 256^2 cells, 0.357581 on 512^2, 0.355944 on 1024^2), which the default mesh's lies above.
TEST(EulerSteadyValidation, Naca0012Mach080LiftWithTheTrailingEdgeFanFilledLiesAmongCfl3dsFineMeshes) {
  simulation::Case c = simulation::find_preset("naca0012_m080_a125")->value;
  c.numerics.residual_drop_orders = 7.0;
  const double normal = runs::run_case(simulation::ValidatedCase::validate(c), {}).number("cl");
  c.mesh.trailing_edge_fan_chords = 0.05;
  const double filled = runs::run_case(simulation::ValidatedCase::validate(c), {}).number("cl");
  EXPECT_GT(filled, 0.355944 * 0.99);
  EXPECT_LT(filled, 0.359073);
  EXPECT_GT(normal, 0.359073 * 1.02);  // the default mesh: measured 0.3679, 2.5 % above CFL3D's 256^2
}

TEST(EulerSteadyValidation, Naca0012Mach085Alpha1LiftAndWaveDrag) {
  const simulation::RunResult r = run_preset("naca0012_m085_a100");
  EXPECT_GE(r.number("cl"), 0.30);
  EXPECT_LE(r.number("cl"), 0.42);
  EXPECT_GE(r.number("cd"), 0.045);
  EXPECT_LE(r.number("cd"), 0.065);
  EXPECT_NEAR(r.number("shock_x_over_c_upper"), 0.865, 0.04);
}

}  // namespace
}  // namespace flutterlab
