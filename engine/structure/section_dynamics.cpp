#include "engine/structure/section_dynamics.hpp"

#include <Eigen/Dense>

namespace flutterlab::structure {

SectionDynamics::SectionDynamics(const SectionParameters& parameters, double ubar, FlapMode flap_mode)
    : parameters_(parameters),
      ubar_(ubar),
      flap_mode_(flap_mode),
      M_(mass_matrix(parameters)),
      C_(damping_matrix(parameters)),
      K_(stiffness_matrix(parameters)) {
  M_inverse_ = M_.inverse();
  M_ff_inverse_ = M_.topLeftCorner<2, 2>().inverse();
}

Eigen::Vector3d SectionDynamics::generalized_load(const AeroCoefficients& a) const {
  const double scale = ubar_ * ubar_ / (pi * parameters_.mu);
  return scale * Eigen::Vector3d(-a.cl, 2.0 * a.cm, 2.0 * parameters_.hinge_correction * a.ch);
}

Eigen::Vector3d SectionDynamics::accelerations(const SectionState& s, const Eigen::Vector3d& load,
                                               const FlapMotion* flap) const {
  Eigen::Vector3d rhs = load - C_ * s.q_rate - K_ * s.q;
  if (flap_mode_ == FlapMode::spring_driven) {
    if (flap != nullptr) rhs(2) += K_(2, 2) * flap->beta;
    return M_inverse_ * rhs;
  }
  if (flap_mode_ == FlapMode::free || flap == nullptr) return M_inverse_ * rhs;
  Eigen::Vector3d a;
  a(2) = flap->beta_accel;
  a.head<2>() = M_ff_inverse_ * (rhs.head<2>() - M_.topRightCorner<2, 1>() * flap->beta_accel);
  return a;
}

SectionState SectionDynamics::rk_stage(const SectionState& start, const SectionState& previous_stage,
                                       const Eigen::Vector3d& load, double c,
                                       const FlapMotion* flap_at_stage) const {
  const Eigen::Vector3d a = accelerations(previous_stage, load, flap_at_stage ? flap_at_stage : nullptr);
  SectionState next;
  next.q = start.q + c * previous_stage.q_rate;
  next.q_rate = start.q_rate + c * a;
  next.q_accel = a;
  if (flap_mode_ == FlapMode::driven && flap_at_stage != nullptr) {
    next.q(2) = flap_at_stage->beta;
    next.q_rate(2) = flap_at_stage->beta_rate;
    next.q_accel(2) = flap_at_stage->beta_accel;
  }
  return next;
}

SectionDynamics::Predicted SectionDynamics::predicted(const Eigen::Vector3d& load,
                                                      const FlapMotion* flap_next,
                                                      const LoadPredictor* predictor) const {
  Predicted p{K_, load};
  if (flap_mode_ == FlapMode::spring_driven && flap_next != nullptr) p.Q(2) += K_(2, 2) * flap_next->beta;
  if (predictor) {
    p.K -= predictor->J;
    p.Q -= predictor->J * predictor->q_about;
  }
  return p;
}

SectionState SectionDynamics::bdf_level(const Mat3& A, const Eigen::Vector3d& rhs, double rate_weight,
                                        const Eigen::Vector3d& qh, double q_weight,
                                        const FlapMotion* flap_next) const {
  SectionState next;
  if (flap_mode_ == FlapMode::driven && flap_next != nullptr) {
    next.q_rate(2) = flap_next->beta_rate;
    next.q_rate.head<2>() =
        A.topLeftCorner<2, 2>().inverse() * (rhs.head<2>() - A.topRightCorner<2, 1>() * flap_next->beta_rate);
    next.q = (rate_weight * next.q_rate + qh) / q_weight;
    next.q(2) = flap_next->beta;
  } else {
    next.q_rate = A.inverse() * rhs;
    next.q = (rate_weight * next.q_rate + qh) / q_weight;
  }
  return next;
}

SectionState SectionDynamics::bdf2_step(const SectionState& now, const SectionState& previous,
                                        const Eigen::Vector3d& load, double dtau, const FlapMotion* flap_next,
                                        const LoadPredictor* predictor) const {
  // q^{n+1} = (2 dtau v + 4 q^n - q^{n-1}) / 3 substituted into the momentum rows:
  // [3 M + 2 dtau C + (4 dtau^2 / 3) K] v = 2 dtau load + M (4 v^n - v^{n-1}) - (2 dtau / 3) K (4 q^n -
  // q^{n-1}) (with a predictor, K - J and load - J q_k).
  const Mat3& M = M_;
  const auto [K, Q] = predicted(load, flap_next, predictor);
  const Mat3 A = 3.0 * M + 2.0 * dtau * C_ + (4.0 * dtau * dtau / 3.0) * K;
  const Eigen::Vector3d qh = 4.0 * now.q - previous.q;
  const Eigen::Vector3d rhs =
      2.0 * dtau * Q + M * (4.0 * now.q_rate - previous.q_rate) - (2.0 * dtau / 3.0) * K * qh;
  SectionState next = bdf_level(A, rhs, 2.0 * dtau, qh, 3.0, flap_next);
  next.q_accel = (3.0 * next.q_rate - 4.0 * now.q_rate + previous.q_rate) / (2.0 * dtau);
  if (flap_mode_ == FlapMode::driven && flap_next != nullptr) next.q_accel(2) = flap_next->beta_accel;
  return next;
}

SectionState SectionDynamics::bdf3_step(const SectionState& now, const SectionState& previous,
                                        const SectionState& previous2, const Eigen::Vector3d& load,
                                        double dtau, const FlapMotion* flap_next,
                                        const LoadPredictor* predictor) const {
  // q^{n+1} = (6 dtau v + 18 q^n - 9 q^{n-1} + 2 q^{n-2}) / 11 substituted into the momentum rows:
  // [11 M + 6 dtau C + (36 dtau^2 / 11) K] v = 6 dtau load + M (18 v^n - 9 v^{n-1} + 2 v^{n-2})
  // - (6 dtau / 11) K (18 q^n - 9 q^{n-1} + 2 q^{n-2}) (with a predictor, K - J and load - J q_k).
  const Mat3& M = M_;
  const auto [K, Q] = predicted(load, flap_next, predictor);
  const Mat3 A = 11.0 * M + 6.0 * dtau * C_ + (36.0 * dtau * dtau / 11.0) * K;
  const Eigen::Vector3d qh = 18.0 * now.q - 9.0 * previous.q + 2.0 * previous2.q;
  const Eigen::Vector3d vh = 18.0 * now.q_rate - 9.0 * previous.q_rate + 2.0 * previous2.q_rate;
  const Eigen::Vector3d rhs = 6.0 * dtau * Q + M * vh - (6.0 * dtau / 11.0) * K * qh;
  SectionState next = bdf_level(A, rhs, 6.0 * dtau, qh, 11.0, flap_next);
  next.q_accel = (11.0 * next.q_rate - vh) / (6.0 * dtau);
  if (flap_mode_ == FlapMode::driven && flap_next != nullptr) next.q_accel(2) = flap_next->beta_accel;
  return next;
}

double SectionDynamics::kinetic_energy(const SectionState& s) const {
  return 0.5 * s.q_rate.dot(M_ * s.q_rate);
}
double SectionDynamics::strain_energy(const SectionState& s) const { return 0.5 * s.q.dot(K_ * s.q); }

}  // namespace flutterlab::structure
