#pragma once
// The typical section with Theodorsen's aerodynamics in the time domain: R. T. Jones' two-lag
// finite-state approximation of Wagner's function (docs/design.md 7). In tau:
//
//   Ms q'' + Cs q' + Ks q = (Ubar^2 / (pi mu)) D R (b1 e1 U y1 + b2 e2 U y2)
//   y_i' = w - e_i U y_i,    w = S1 q + S2 q' / U        (3/4-chord downwash, i = 1, 2)
//   Ms = M - D Mnc / (pi mu),  Cs = C - (U / (pi mu)) D (Bnc + R S2 / 2),
//   Ks = K - (U^2 / (pi mu)) D (Knc + R S1 / 2),   D = diag(1, 1, delta_n),  U = Ubar
//
// and the loads (-Cl, 2 Cm, 2 Ch) = Mnc q'' / U^2 + Bnc q' / U + Knc q + R (w / 2 + b1 e1 U y1 + b2 e2 U y2).
//
// The state is z = (q_f, p_f, y1, y2), q_f the free coordinates (xi, alpha, and beta when the flap is
// free), p_f = Ms_ff q_f' + Ms_fd beta' their generalized momentum. With a driven flap the input is
// (beta, beta') only: beta'' never enters z' (an impulsive flap acceleration leaves p_f continuous),
// so z' = A z + B (beta, beta'). Over a step with a quadratic flap trajectory the update is exact:
// exp of the augmented matrix [[A, B 0], [0, N]] with N the chain beta -> beta' -> beta''.
#include <Eigen/Core>

#include "engine/linear_aero/theodorsen.hpp"
#include "engine/structure/section_dynamics.hpp"
#include "engine/structure/section_state.hpp"
#include "engine/structure/typical_section.hpp"

namespace flutterlab::linear_aero {

/// Which aerodynamics load the section: Jones' finite-state Theodorsen, or none (wind off, for the
/// structure alone).
enum class SectionAero { jones, none };

class JonesSectionSystem {
 public:
  JonesSectionSystem(const structure::SectionParameters& s, double ubar, structure::FlapMode flap,
                     SectionAero aero = SectionAero::jones, const JonesCoefficients& jones = {});

  int n_free() const { return n_free_; }
  int n_states() const { return static_cast<int>(A_.rows()); }
  /// z' = A z + B (beta, beta')
  const Eigen::MatrixXd& A() const { return A_; }
  const Eigen::MatrixXd& B() const { return B_; }

  /// Sets the section's motion (q and q'; with a driven flap, q(2) and q_rate(2) are the flap's) and
  /// the lag states (zero when the wake carries no history).
  void set_state(const structure::SectionState& s, double y1 = 0.0, double y2 = 0.0);
  /// Changes the section's velocities at this instant (an impulse), keeping the wake's lag states.
  void set_rates(const Eigen::Vector3d& q_rate);
  /// Advances by dtau. With a driven flap the trajectory over the step is given; it must start at the
  /// flap's current angle (a jump of its rate is an impulsive acceleration).
  void step(double dtau, const structure::FlapTrajectory* flap = nullptr);

  /// The section's motion now (q'' from the equations, with the flap's beta'' when driven).
  const structure::SectionState& state() const { return state_; }
  double y1() const { return z_(n_states() - 2); }
  double y2() const { return z_(n_states() - 1); }
  /// Aerodynamic coefficients now (Ch before the hinge correction).
  structure::AeroCoefficients loads() const;

 private:
  void update_outputs();
  void prepare_step(double dtau);

  structure::SectionParameters parameters_;
  double ubar_;
  structure::FlapMode flap_;
  bool with_air_;
  JonesCoefficients jones_;
  int n_free_;
  TheodorsenOperator op_;
  Mat3 Ms_, Cs_, Ks_;
  Eigen::Vector3d G1_, G2_;  // load columns of y1, y2
  Eigen::MatrixXd P_;        // inverse of Ms_ff
  Eigen::MatrixXd A_, B_;
  Eigen::VectorXd z_;
  structure::FlapMotion flap_now_;  // driven flap: where the last step ended
  structure::SectionState state_;
  double cached_dtau_ = -1.0;
  Eigen::MatrixXd Phi_;    // exp(A dtau)
  Eigen::MatrixXd Gamma_;  // response to the flap's (beta, beta', beta'') at the step start
};

}  // namespace flutterlab::linear_aero
