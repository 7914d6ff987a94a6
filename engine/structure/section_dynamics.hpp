#pragma once
// The section's equations of motion as a first-order system, for aerodynamic models that advance the
// structure stage by stage with the flow (the paper's Eq. 9: the same Runge-Kutta stages) or
// implicitly (dual time). In tau = omega_alpha t:
//   [M] q'' + [C] q' + [K] q = Q,   Q = (Ubar^2 / (pi mu)) (-Cl, 2 Cm, 2 delta_n Ch)      (Eq. 7)
// With a driven flap, beta and its derivatives are given and only the rows of xi and alpha are
// solved; the flap row then gives the hinge moment the actuator must supply.
#include <Eigen/Core>

#include "engine/structure/section_state.hpp"
#include "engine/structure/typical_section.hpp"

namespace flutterlab::structure {

/// Aerodynamic coefficients as the structure sees them (Cl up, Cm about the elastic axis nose up,
/// Ch about the hinge trailing edge down, before the hinge correction delta_n).
struct AeroCoefficients {
  double cl = 0.0, cm = 0.0, ch = 0.0;
};

/// free: the spring-restrained flap of Eq. (7). driven: the flap angle is prescribed (an ideal
/// position servo; only the xi, alpha rows are solved). spring_driven: the flap is a free DOF whose
/// hinge spring is anchored at a prescribed angle beta_a (an actuator driving the flap through its
/// spring): the flap row gains K_bb beta_a, and the aerodynamic hinge moment moves the flap.
enum class FlapMode { free, driven, spring_driven };

/// A linear estimate of how the load responds to the section's position about an iterate q_k,
///   Q ~ Q_k + J (q - q_k)
/// (within one implicit step q' and q'' are functions of q, so J also carries the velocity and
/// apparent-mass response). Moved to the left of the equations, (K - J) q replaces K q and
/// Q_k - J q_k the load: a sub-iterated coupling then converges where the flow's response exceeds a
/// light DOF's own inertia and stiffness, and nothing changes once it converges (q = q_k).
struct LoadPredictor {
  Mat3 J = Mat3::Zero();
  Eigen::Vector3d q_about = Eigen::Vector3d::Zero();  // q_k, the position the load was computed with
};

class SectionDynamics {
 public:
  SectionDynamics(const SectionParameters& parameters, double ubar, FlapMode flap_mode);

  const SectionParameters& parameters() const { return parameters_; }
  double ubar() const { return ubar_; }
  FlapMode flap_mode() const { return flap_mode_; }
  const Mat3& M() const { return M_; }
  const Mat3& C() const { return C_; }
  const Mat3& K() const { return K_; }

  /// Q = (Ubar^2 / (pi mu)) (-Cl, 2 Cm, 2 delta_n Ch).
  Eigen::Vector3d generalized_load(const AeroCoefficients& a) const;

  /// q'' from q, q' and the load. Free flap: [M]^-1 (Q - C q' - K q). Driven flap: beta'' is
  /// `flap.beta_accel` and the xi, alpha rows are solved (q and q' must already hold the flap's values).
  Eigen::Vector3d accelerations(const SectionState& s, const Eigen::Vector3d& load,
                                const FlapMotion* flap = nullptr) const;

  /// One stage of a low-storage Runge-Kutta scheme (the paper's explicit scheme: the structure of
  /// Eq. 9 advanced with the flow's stages, x_k = x_0 + alpha_k dtau f(x_{k-1})), x = (q, q'):
  ///   q_k = q_0 + c q'_{k-1},  q'_k = q'_0 + c q''(x_{k-1}, load_{k-1}),  c = alpha_k dtau.
  /// `load` is evaluated on the previous stage's pose. Driven flap: the flap's (beta, beta', beta'')
  /// at the new stage's time overwrite q(2), q_rate(2), q_accel(2). The result's q_accel holds the
  /// acceleration used (of the previous stage).
  SectionState rk_stage(const SectionState& start, const SectionState& previous_stage,
                        const Eigen::Vector3d& load, double c,
                        const FlapMotion* flap_at_stage = nullptr) const;

  /// Dual time: BDF2 in physical time solved exactly for the structure with the current loads,
  ///   (3 x^{n+1} - 4 x^n + x^{n-1}) / (2 dtau) = f(x^{n+1}, load),
  /// called once per sub-iteration with the latest flow loads (strong coupling). Driven flap: the
  /// flap's motion at n+1. q_accel of the result is the BDF2 derivative of q'. With a `predictor`
  /// the step solves the predicted equations above instead.
  SectionState bdf2_step(const SectionState& now, const SectionState& previous, const Eigen::Vector3d& load,
                         double dtau, const FlapMotion* flap_next = nullptr,
                         const LoadPredictor* predictor = nullptr) const;

  /// The same with BDF3 (numerics.time_order 3; engine/core/bdf.hpp),
  ///   (11 x^{n+1} - 18 x^n + 9 x^{n-1} - 2 x^{n-2}) / (6 dtau) = f(x^{n+1}, load);
  /// q_accel of the result is the BDF3 derivative of q'.
  SectionState bdf3_step(const SectionState& now, const SectionState& previous, const SectionState& previous2,
                         const Eigen::Vector3d& load, double dtau, const FlapMotion* flap_next = nullptr,
                         const LoadPredictor* predictor = nullptr) const;

  /// Kinetic and strain energy over m b^2 omega_alpha^2: q'^T M q' / 2 and q^T K q / 2.
  double kinetic_energy(const SectionState& s) const;
  double strain_energy(const SectionState& s) const;

 private:
  // The BDF steps' system: K and the load with the spring-driven flap's anchor and the predictor.
  struct Predicted {
    Mat3 K;
    Eigen::Vector3d Q;
  };
  Predicted predicted(const Eigen::Vector3d& load, const FlapMotion* flap_next,
                      const LoadPredictor* predictor) const;
  // The new level from the momentum rows A v = rhs (driven flap: v(2) given) and
  // q = (rate_weight v + qh) / q_weight.
  SectionState bdf_level(const Mat3& A, const Eigen::Vector3d& rhs, double rate_weight,
                         const Eigen::Vector3d& qh, double q_weight, const FlapMotion* flap_next) const;

  SectionParameters parameters_;
  double ubar_;
  FlapMode flap_mode_;
  Mat3 M_, C_, K_;
  Eigen::Matrix2d M_ff_inverse_;  // driven flap: inverse of the (xi, alpha) block of M
  Mat3 M_inverse_;
};

}  // namespace flutterlab::structure
