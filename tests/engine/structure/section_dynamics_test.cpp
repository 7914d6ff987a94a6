// The structure's stage and dual-time updates that an Euler coupling uses (structure alone here).
#include "engine/structure/section_dynamics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace st = flutterlab::structure;
using flutterlab::pi;

namespace {
st::SectionState start_state() {
  st::SectionState s;
  s.q << 0.02, 0.03, -0.01;
  return s;
}
/// Free vibration to tau_end by the low-storage stage form with coefficients alpha.
st::SectionState run_stages(const st::SectionDynamics& d, const std::vector<double>& alpha, double dtau,
                            double tau_end) {
  st::SectionState x = start_state();
  const int n = static_cast<int>(std::lround(tau_end / dtau));
  for (int i = 0; i < n; ++i) {
    st::SectionState stage = x;
    for (double a : alpha) stage = d.rk_stage(x, stage, Eigen::Vector3d::Zero(), a * dtau);
    x = stage;
  }
  return x;
}
// BDF2 or BDF3 free vibration to tau_end from the exact first levels (`exact[0]` the state at dtau,
// `exact[1]` at 2 dtau for BDF3).
st::SectionState run_bdf(const st::SectionDynamics& d, double dtau, double tau_end,
                         const std::vector<st::SectionState>& exact) {
  const bool bdf3 = exact.size() >= 2;
  st::SectionState prev2 = start_state(), prev = bdf3 ? exact[0] : start_state(), now = exact.back();
  const int n = static_cast<int>(std::lround(tau_end / dtau));
  for (int i = static_cast<int>(exact.size()); i < n; ++i) {
    const st::SectionState next = bdf3 ? d.bdf3_step(now, prev, prev2, Eigen::Vector3d::Zero(), dtau)
                                       : d.bdf2_step(now, prev, Eigen::Vector3d::Zero(), dtau);
    prev2 = prev;
    prev = now;
    now = next;
  }
  return now;
}
st::SectionState run_bdf2(const st::SectionDynamics& d, double dtau, double tau_end,
                          const st::SectionState& exact1) {
  return run_bdf(d, dtau, tau_end, {exact1});
}
st::SectionState run_bdf3(const st::SectionDynamics& d, double dtau, double tau_end,
                          const st::SectionState& exact1, const st::SectionState& exact2) {
  return run_bdf(d, dtau, tau_end, {exact1, exact2});
}
}  // namespace

TEST(SectionDynamics, StageFormWithClassicalCoefficientsIsFourthOrder) {
  const st::SectionDynamics d(st::SectionParameters{}, 1.0, st::FlapMode::free);
  const std::vector<double> rk4 = {1.0 / 4, 1.0 / 3, 1.0 / 2, 1.0};  // linear problems: classical RK4
  const double T = 4 * pi;
  const st::SectionState ref = run_stages(d, rk4, T / 3200, T);
  const double e1 = (run_stages(d, rk4, T / 200, T).q - ref.q).norm();
  const double e2 = (run_stages(d, rk4, T / 400, T).q - ref.q).norm();
  EXPECT_NEAR(std::log2(e1 / e2), 4.0, 0.3);
}

TEST(SectionDynamics, JamesonFiveStageConservesEnergyClosely) {
  const st::SectionDynamics d(st::SectionParameters{}, 1.0, st::FlapMode::free);
  const std::vector<double> jameson = {1.0 / 4, 1.0 / 6, 3.0 / 8, 1.0 / 2, 1.0};
  const st::SectionState x0 = start_state();
  const double e0 = d.strain_energy(x0) + d.kinetic_energy(x0);
  const st::SectionState x = run_stages(d, jameson, 2 * pi / 400, 2 * pi * 100);  // 100 periods
  EXPECT_NEAR((d.strain_energy(x) + d.kinetic_energy(x)) / e0, 1.0, 1e-3);
}

TEST(SectionDynamics, Bdf2IsSecondOrder) {
  const st::SectionDynamics d(st::SectionParameters{}, 1.0, st::FlapMode::free);
  const std::vector<double> rk4 = {1.0 / 4, 1.0 / 3, 1.0 / 2, 1.0};
  const double T = 4 * pi;
  const st::SectionState ref = run_stages(d, rk4, T / 6400, T);
  auto err = [&](int n) {
    const st::SectionState first = run_stages(d, rk4, T / n / 64, T / n);
    return (run_bdf2(d, T / n, T, first).q - ref.q).norm();
  };
  EXPECT_NEAR(std::log2(err(400) / err(800)), 2.0, 0.2);
}

TEST(SectionDynamics, Bdf3IsThirdOrder) {
  const st::SectionDynamics d(st::SectionParameters{}, 1.0, st::FlapMode::free);
  const std::vector<double> rk4 = {1.0 / 4, 1.0 / 3, 1.0 / 2, 1.0};
  const double T = 4 * pi;
  const st::SectionState ref = run_stages(d, rk4, T / 6400, T);
  auto err = [&](int n) {
    const st::SectionState first = run_stages(d, rk4, T / n / 64, T / n);
    const st::SectionState second = run_stages(d, rk4, T / n / 64, 2 * T / n);
    return (run_bdf3(d, T / n, T, first, second).q - ref.q).norm();
  };
  // Third order once the fourth-order phase error has fallen below the amplitude's (ratios 13, 11,
  // 9.8, 8.9 from 100 steps a period on).
  EXPECT_NEAR(std::log2(err(800) / err(1600)), 3.0, 0.2);
  // At a step where BDF2 is 1 % off, BDF3 is far closer.
  const st::SectionState first = run_stages(d, rk4, T / 200 / 64, T / 200);
  EXPECT_LT(err(200), 0.1 * (run_bdf2(d, T / 200, T, first).q - ref.q).norm());
}

TEST(SectionDynamics, Bdf3ReducesToTheDrivenFlapsMotionAndItsDerivative) {
  // A driven flap: q(2) and q'(2) are the prescribed motion, q''(2) its acceleration; the free rows
  // see the flap's inertia through M.
  const st::SectionDynamics d(st::SectionParameters{}, 1.0, st::FlapMode::driven);
  st::SectionState s0 = start_state(), s1 = s0, s2 = s0;
  const st::FlapMotion flap{0.02, 0.1, -0.3};
  const st::SectionState next = d.bdf3_step(s2, s1, s0, Eigen::Vector3d::Zero(), 0.01, &flap);
  EXPECT_EQ(next.q(2), flap.beta);
  EXPECT_EQ(next.q_rate(2), flap.beta_rate);
  EXPECT_EQ(next.q_accel(2), flap.beta_accel);
  // The free rows satisfy BDF3's momentum equation with the flap's motion in them:
  // M (11 v - 18 v^n + 9 v^n-1 - 2 v^n-2) / (6 dtau) + C v + K q = 0 (no load).
  s0.q_rate << 0.01, -0.02, 0.0;
  s1.q_rate << 0.015, -0.01, 0.05;
  s2.q_rate << 0.02, 0.0, 0.08;
  s1.q(2) = 0.005, s2.q(2) = 0.012;
  const double h = 0.01;
  const st::SectionState n2 = d.bdf3_step(s2, s1, s0, Eigen::Vector3d::Zero(), h, &flap);
  const Eigen::Vector3d accel =
      (11.0 * n2.q_rate - 18.0 * s2.q_rate + 9.0 * s1.q_rate - 2.0 * s0.q_rate) / (6.0 * h);
  const Eigen::Vector3d rows = d.M() * accel + d.C() * n2.q_rate + d.K() * n2.q;
  EXPECT_LT(rows.head<2>().norm(), 1e-10 * (d.K() * n2.q).norm());
  const Eigen::Vector3d displacement = (11.0 * n2.q - 18.0 * s2.q + 9.0 * s1.q - 2.0 * s0.q) / (6.0 * h);
  EXPECT_LT((displacement - n2.q_rate).head<2>().norm(), 1e-12);  // q' is BDF3's derivative of q
}

TEST(SectionDynamics, DrivenFlapStagesFollowThePrescribedMotion) {
  const st::SectionDynamics d(st::SectionParameters{}, 1.0, st::FlapMode::driven);
  const st::FlapMotion f{0.01, 0.2, 0.0};
  const st::SectionState x = d.rk_stage(start_state(), start_state(), Eigen::Vector3d::Zero(), 0.1, &f);
  EXPECT_DOUBLE_EQ(x.q(2), 0.01);
  EXPECT_DOUBLE_EQ(x.q_rate(2), 0.2);
  const st::SectionState y = d.bdf2_step(start_state(), start_state(), Eigen::Vector3d::Zero(), 0.1, &f);
  EXPECT_DOUBLE_EQ(y.q(2), 0.01);
}

// The sub-iterated coupling of dual time with a load that responds to the section's own position,
// Q = J q (a stand-in for the flow's per-sub-iteration response, strong on the light flap): plain
// Gauss-Seidel sub-iterations diverge once (4 dtau^2 / 9) M^-1 J has an eigenvalue beyond -1, the
// predictor with J converges to the same step as the monolithic solve (M q'' + K q = J q), and a
// predictor with a rough J (half or twice the true one) still converges to it.
namespace {
st::SectionParameters light_flap_section() {
  st::SectionParameters s;
  s.a_h = -0.2;
  s.x_alpha = 0.2;
  s.r_alpha = 0.5385;
  s.omega_h_over_omega_alpha = 0.3434;
  s.mu = 26.4885;
  s.x_beta = 0.008;
  s.r_beta = 0.06;
  s.omega_beta_over_omega_alpha = 1.5;
  s.c_beta = 0.5;
  return s;
}
constexpr double kDtau = 2 * pi / 40;  // 40 steps per tbar
struct SubiteratedStep {
  st::SectionState next;
  double last_change;
};
SubiteratedStep subiterate(const st::SectionDynamics& d, const flutterlab::Mat3& J,
                           const st::SectionState& now, const flutterlab::Mat3* predicted_J, int n) {
  st::SectionState x = now;
  double change = 0.0;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d load = J * x.q;  // the "flow" saw the last iterate's pose
    st::LoadPredictor p;
    if (predicted_J) {
      p.J = *predicted_J;
      p.q_about = x.q;
    }
    const st::SectionState y = d.bdf2_step(now, now, load, kDtau, nullptr, predicted_J ? &p : nullptr);
    change = (y.q - x.q).norm();
    x = y;
  }
  return {x, change};
}
}  // namespace

TEST(SectionDynamics, LoadPredictorMakesStronglyCoupledSubiterationsConverge) {
  const st::SectionDynamics d(light_flap_section(), 3.0, st::FlapMode::free);
  flutterlab::Mat3 J = flutterlab::Mat3::Zero();
  J(2, 2) = -1.0;  // a restoring generalized hinge moment per radian of flap
  st::SectionState now = start_state();
  now.q_rate << 0.0, 0.1, 0.5;

  // Monolithic: the same BDF2 step with the load's stiffness moved to the left (a predictor about any
  // state with the exact J is exactly that).
  st::LoadPredictor exact;
  exact.J = J;  // q_about = 0: with Q = J q the predicted equations are the monolithic ones
  const st::SectionState mono = d.bdf2_step(now, now, Eigen::Vector3d::Zero(), kDtau, nullptr, &exact);

  const SubiteratedStep plain = subiterate(d, J, now, nullptr, 30);
  EXPECT_GT(plain.last_change, 1.0) << "plain sub-iterations should diverge here";
  for (double factor : {1.0, 0.5, 2.0}) {
    const flutterlab::Mat3 Jp = factor * J;
    const SubiteratedStep s = subiterate(d, J, now, &Jp, 60);
    EXPECT_LT((s.next.q - mono.q).norm(), 1e-10) << "predictor " << factor << " x J";
    EXPECT_LT((s.next.q_rate - mono.q_rate).norm(), 1e-8) << "predictor " << factor << " x J";
  }
}

// A spring-driven flap is the free flap with the anchor's spring force K_bb beta_a added to its row:
// stage and BDF2 updates equal the free section's with that load.
TEST(SectionDynamics, SpringDrivenFlapEqualsFreeFlapWithTheAnchorLoad) {
  const st::SectionParameters p = light_flap_section();
  const st::SectionDynamics spring(p, 3.0, st::FlapMode::spring_driven), free(p, 3.0, st::FlapMode::free);
  const st::FlapMotion anchor{0.03, 0.1, 0.0};
  const Eigen::Vector3d load(0.001, -0.002, 0.0005);
  const Eigen::Vector3d with_anchor = load + Eigen::Vector3d(0, 0, free.K()(2, 2) * anchor.beta);
  st::SectionState now = start_state();
  now.q_rate << 0.01, -0.02, 0.3;
  const st::SectionState a = spring.rk_stage(now, now, load, 0.05, &anchor);
  const st::SectionState b = free.rk_stage(now, now, with_anchor, 0.05);
  EXPECT_LT((a.q - b.q).norm() + (a.q_rate - b.q_rate).norm(), 1e-15);
  const st::SectionState c = spring.bdf2_step(now, now, load, kDtau, &anchor);
  const st::SectionState d = free.bdf2_step(now, now, with_anchor, kDtau);
  EXPECT_LT((c.q - d.q).norm() + (c.q_rate - d.q_rate).norm(), 1e-14);
  EXPECT_NE(c.q(2), anchor.beta);  // the flap is not put at the anchor
}
