// The Euler aerodynamic model coupled to the typical section (engine/simulation/euler_aero_model.hpp),
// on the coarse mesh: with negligible air loads the coupled response oscillates at the structure's
// natural frequencies (eig M^-1 K); at M 0.3 its growth rate has Theodorsen's sign well below and
// well above Theodorsen's flutter speed; the explicit (paper) and dual-time schemes give the same
// response; kinds response and flutter run with aero_model euler.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "engine/analysis/flutter_boundary.hpp"
#include "engine/case/case_section.hpp"
#include "engine/case/presets.hpp"
#include "engine/core/errors.hpp"
#include "engine/flow/euler_solver.hpp"
#include "engine/runs/closed_loop.hpp"
#include "engine/runs/flutter.hpp"
#include "engine/runs/response.hpp"
#include "engine/runs/run_case.hpp"
#include "engine/simulation/coupled_run.hpp"
#include "engine/simulation/euler_aero_model.hpp"

namespace sim = flutterlab::simulation;
namespace runs = flutterlab::runs;
namespace st = flutterlab::structure;
namespace an = flutterlab::analysis;
using flutterlab::pi;

namespace {

/// The paper's 64A006 open-loop section (preset open_loop_64a006) with Euler aerodynamics on the
/// coarse mesh.
sim::Case coarse_euler_64a006(double mach, double ubar, sim::TimeScheme scheme) {
  sim::Case c = sim::find_preset("open_loop_64a006")->value;
  c.kind = sim::CaseKind::response;
  c.flow.aero_model = sim::AeroModel::euler;
  c.mesh.preset = "coarse";
  c.flow.mach = mach;
  c.speed.ubar = ubar;
  c.numerics.scheme = scheme;
  c.output.history_stride = 1;
  return c;
}

/// Mean frequency (per tau) of a signal from its upward and downward zero crossings.
double zero_crossing_frequency(const std::vector<double>& tau, const std::vector<double>& y) {
  std::vector<double> crossings;
  for (std::size_t k = 1; k < y.size(); ++k)
    if ((y[k - 1] < 0.0) != (y[k] < 0.0))
      crossings.push_back(tau[k - 1] + (tau[k] - tau[k - 1]) * y[k - 1] / (y[k - 1] - y[k]));
  if (crossings.size() < 3) return std::nan("");
  return pi * static_cast<double>(crossings.size() - 1) / (crossings.back() - crossings.front());
}

}  // namespace

TEST(EulerCoupling, WithNegligibleAirLoadsTheResponseOscillatesAtTheStructuresNaturalFrequencies) {
  for (sim::TimeScheme scheme : {sim::TimeScheme::explicit_rk, sim::TimeScheme::dual_time}) {
    sim::Case c = coarse_euler_64a006(0.5, 0.5, scheme);
    c.structure.mu = 1e9;  // loads (Ubar^2 / (pi mu)) C ~ 1e-11: the structure alone
    c.numerics.steps_per_tbar = 100;
    c.numerics.subiterations = 5;
    c.initial.xi = 0.02;
    c.initial.alpha_deg = 1.0;
    c.initial.beta_deg = 1.0;
    sim::CoupledRunOptions o;
    o.tbar_end = 8.0;
    sim::CoupledRun run(sim::make_aerodynamic_model(c, st::FlapMode::free), o);
    ASSERT_EQ(run.model().name(), "euler");
    run.initialize(sim::initial_state(c));
    run.advance_to_end();
    const sim::TimeHistory& h = run.history();

    // Modal coordinates eta = Phi^T M q (Phi^T M Phi = I) each oscillate at one natural frequency.
    const st::SectionDynamics& d = run.model().section();
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix3d> eig(d.K(), d.M());
    ASSERT_EQ(eig.info(), Eigen::Success);
    const Eigen::Matrix3d project = eig.eigenvectors().transpose() * d.M();
    std::vector<double> tau(h.tbar.size());
    std::vector<std::vector<double>> eta(3, std::vector<double>(h.tbar.size()));
    for (std::size_t k = 0; k < h.tbar.size(); ++k) {
      tau[k] = 2.0 * pi * h.tbar[k];
      const Eigen::Vector3d q(h.xi[k], h.alpha_deg[k] * pi / 180, h.beta_deg[k] * pi / 180);
      const Eigen::Vector3d m = project * q;
      for (int i = 0; i < 3; ++i) eta[i][k] = m(i);
    }
    for (int i = 0; i < 3; ++i) {
      const double exact = std::sqrt(eig.eigenvalues()(i));
      const double measured = zero_crossing_frequency(tau, eta[i]);
      std::printf("%s: mode %d omega/omega_alpha eig %.5f, Euler-coupled response %.5f (%+.3f %%)\n",
                  scheme == sim::TimeScheme::explicit_rk ? "explicit" : "dual_time", i, exact, measured,
                  100.0 * (measured / exact - 1.0));
      // zero-crossing estimate over 8 tbar: resolution about 0.3 % of the lowest mode
      EXPECT_NEAR(measured / exact, 1.0, 5e-3) << "mode " << i;
    }
  }
}

// Below flutter (0.7 x Theodorsen's flutter speed, M 0.3): the Euler response decays like
// Theodorsen's. Above flutter see tests/validation/euler_coupling_low_mach_test.cpp (explicit scheme:
// the dual-time coupling is numerically unstable there, see euler_aero_model.hpp).
TEST(EulerCoupling, AtLowMachBelowTheodorsensFlutterSpeedTheResponseDecaysLikeTheodorsens) {
  sim::Case c = coarse_euler_64a006(0.3, 2.5, sim::TimeScheme::dual_time);
  const double ubar_theodorsen = an::compute_theodorsen_flutter(sim::section_parameters(c), false).exact.ubar;
  c.timeline.tbar_end = 5.0;
  c.numerics.steps_per_tbar = 60;
  c.numerics.subiterations = 15;
  const double ubar = 0.7 * ubar_theodorsen;
  sim::Case t = c;
  t.flow.aero_model = sim::AeroModel::theodorsen;
  const an::ResponseEstimate theodorsen = runs::response_estimate(t, ubar);
  const an::ResponseEstimate euler = runs::response_estimate(c, ubar);
  std::printf(
      "M 0.3, Ubar %.4f (0.7 x Theodorsen's flutter speed %.4f): growth per tbar Euler %+.5f "
      "(frequency ratio %.4f, confidence %.3f), Theodorsen %+.5f (%.4f)\n",
      ubar, ubar_theodorsen, euler.growth_rate_per_tbar, euler.frequency_ratio, euler.confidence,
      theodorsen.growth_rate_per_tbar, theodorsen.frequency_ratio);
  ASSERT_LT(theodorsen.growth_rate_per_tbar, 0.0);
  EXPECT_LT(euler.growth_rate_per_tbar, 0.0);
  EXPECT_GT(euler.confidence, 0.9);
  // compressibility (M 0.3), 6 % thickness and the coarse mesh: within 20 % in damping, 5 % in frequency
  EXPECT_NEAR(euler.growth_rate_per_tbar / theodorsen.growth_rate_per_tbar, 1.0, 0.2);
  EXPECT_NEAR(euler.frequency_ratio / theodorsen.frequency_ratio, 1.0, 0.05);
}

TEST(EulerCoupling, ExplicitAndDualTimeSchemesGiveTheSameResponse) {
  std::vector<sim::TimeHistory> histories;
  for (sim::TimeScheme scheme : {sim::TimeScheme::explicit_rk, sim::TimeScheme::dual_time}) {
    sim::Case c = coarse_euler_64a006(0.5, 2.0, scheme);
    c.numerics.steps_per_tbar = 60;
    c.numerics.subiterations = 20;
    sim::CoupledRunOptions o;
    o.tbar_end = 2.0;
    o.dtau = 2.0 * pi / 60.0;  // the same output instants; explicit splits each into stable sub-steps
    sim::CoupledRun run(sim::make_aerodynamic_model(c, st::FlapMode::free), o);
    run.initialize(sim::initial_state(c));
    run.advance_to_end();
    histories.push_back(run.take_history());
  }
  const sim::TimeHistory& e = histories[0];
  const sim::TimeHistory& d = histories[1];
  ASSERT_EQ(e.tbar.size(), d.tbar.size());
  double amplitude = 0.0, difference = 0.0, cl_amplitude = 0.0, cl_difference = 0.0;
  for (std::size_t k = 0; k < e.tbar.size(); ++k) {
    amplitude = std::max(amplitude, std::abs(e.alpha_deg[k]));
    difference = std::max(difference, std::abs(e.alpha_deg[k] - d.alpha_deg[k]));
    cl_amplitude = std::max(cl_amplitude, std::abs(e.cl[k]));
    cl_difference = std::max(cl_difference, std::abs(e.cl[k] - d.cl[k]));
  }
  std::printf(
      "explicit vs dual time over 2 tbar (M 0.5, Ubar 2): max |d alpha| %.3e deg of %.3f deg (%.2f %%), "
      "max |d Cl| %.3e of %.4f (%.2f %%)\n",
      difference, amplitude, 100.0 * difference / amplitude, cl_difference, cl_amplitude,
      100.0 * cl_difference / cl_amplitude);
  EXPECT_LT(difference, 0.03 * amplitude);
}

// The paper's light flap (r_beta^2 = 0.0036) at mu 26.4885, M 0.3, Ubar 3.0: plain Gauss-Seidel
// sub-iterations diverged here within the first step (the flap angle flipped sign and grew ~1.5x per
// sub-iteration, the flow failing at tbar ~1). With the measured predictor the dual-time response
// runs and grows smoothly at the bending-torsion frequency, like Theodorsen's above its flutter speed,
// and at the default inner drop as with a 6-order one. The record runs until the pitch passes the
// trial's stop angle (10 deg, at tbar 2.78): the fit of the first 2 tbar alone is ill-conditioned here
// (two modes; inner iterations that moved the pitch history by 0.04 % of its peak moved that fit's
// growth rate from 0.93 to 0.31, where the whole record gives 0.97 for both).
TEST(EulerCoupling, DualTimeSubiterationsConvergeOnTheLightFlapAboveFlutter) {
  sim::Case c = coarse_euler_64a006(0.3, 3.0, sim::TimeScheme::dual_time);
  c.structure.mu = 26.4885;
  c.timeline.tbar_end = 4.0;
  const an::ResponseEstimate euler = runs::response_estimate(c, 3.0);
  sim::Case tight = c;
  tight.numerics.subiteration_drop_orders = 6.0;
  tight.numerics.subiterations = 200;
  const an::ResponseEstimate converged = runs::response_estimate(tight, 3.0);
  std::printf("growth per tbar at the default inner drop %+.4f, at 6 orders %+.4f\n",
              euler.growth_rate_per_tbar, converged.growth_rate_per_tbar);
  EXPECT_NEAR(euler.growth_rate_per_tbar, converged.growth_rate_per_tbar,
              0.02 * converged.growth_rate_per_tbar);
  sim::Case t = c;
  t.flow.aero_model = sim::AeroModel::theodorsen;
  const an::ResponseEstimate theodorsen = runs::response_estimate(t, 3.0);
  std::printf(
      "M 0.3, Ubar 3.0, mu 26.4885: growth per tbar Euler %+.4f (frequency ratio %.4f), Theodorsen %+.4f "
      "(%.4f)\n",
      euler.growth_rate_per_tbar, euler.frequency_ratio, theodorsen.growth_rate_per_tbar,
      theodorsen.frequency_ratio);
  EXPECT_GT(euler.growth_rate_per_tbar, 0.5 * theodorsen.growth_rate_per_tbar);
  EXPECT_LT(euler.growth_rate_per_tbar, 1.5 * theodorsen.growth_rate_per_tbar);
  EXPECT_NEAR(euler.frequency_ratio / theodorsen.frequency_ratio, 1.0, 0.1);
}

// The predictor's q_about is the pose the iterate's loads belong to (simulation::iterate_coordinates).
// A model flow whose loads are linear in the pose its iterate reflects, Q = J q_iterate: U_n reflects
// q_n, the extrapolation 2 U_n - U_n-1 reflects 2 q_n - q_n-1, an iterate after sub-iterations the
// last estimate. With the exact J the first structural solve from any of them is then the monolithic
// BDF2 step (J moved to the left), over generated states and Jacobians; taking q_about = q_n for the
// extrapolated start (what the model did before 24 December 2026) misses it by J (q_n - q_n-1).
TEST(EulerCoupling, PredictorAboutTheIteratesPoseMakesTheFirstSubiterationTheMonolithicStep) {
  sim::Case c = sim::find_preset("open_loop_64a006")->value;
  const st::SectionDynamics d(sim::section_parameters(c), 2.5, st::FlapMode::free);
  const double dtau = 2.0 * pi / 40.0;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto vec = [&](double scale) { return Eigen::Vector3d(scale * u(rng), scale * u(rng), scale * u(rng)); };
  double worst = 0.0, old_choice_smallest = 1e300;
  for (int k = 0; k < 50; ++k) {
    st::SectionState now, previous, last;
    now.q = vec(0.02);
    now.q_rate = vec(0.01);
    previous.q = now.q - dtau * now.q_rate + vec(1e-4);
    previous.q_rate = now.q_rate + vec(1e-3);
    last.q = now.q + dtau * now.q_rate + vec(1e-4);
    flutterlab::Mat3 J;
    for (int i = 0; i < 3; ++i) J.col(i) = vec(0.5);
    st::LoadPredictor exact;
    exact.J = J;  // q_about 0 with a zero load: the monolithic equations
    const st::SectionState mono = d.bdf2_step(now, previous, Eigen::Vector3d::Zero(), dtau, nullptr, &exact);
    for (flutterlab::flow::IterateOrigin origin :
         {flutterlab::flow::IterateOrigin::previous_level, flutterlab::flow::IterateOrigin::extrapolation,
          flutterlab::flow::IterateOrigin::iterated}) {
      const Eigen::Vector3d reflected = origin == flutterlab::flow::IterateOrigin::previous_level ? now.q
                                        : origin == flutterlab::flow::IterateOrigin::extrapolation
                                            ? Eigen::Vector3d(2.0 * now.q - previous.q)
                                            : last.q;
      st::LoadPredictor p;
      p.J = J;
      p.q_about = sim::iterate_coordinates(origin, now, previous, last);
      const st::SectionState first = d.bdf2_step(now, previous, J * reflected, dtau, nullptr, &p);
      worst = std::max(worst, (first.q - mono.q).norm() / mono.q.norm());
      if (origin == flutterlab::flow::IterateOrigin::extrapolation) {
        p.q_about = now.q;
        const st::SectionState old = d.bdf2_step(now, previous, J * reflected, dtau, nullptr, &p);
        old_choice_smallest = std::min(old_choice_smallest, (old.q - mono.q).norm() / mono.q.norm());
      }
    }
  }
  std::printf("first sub-iteration against the monolithic step: worst %.2e (q_about = q_n: at least %.2e)\n",
              worst, old_choice_smallest);
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(old_choice_smallest, 1e-6);  // the model problem tells the two choices apart
}

// A steady start shared by runs of one case at other speeds (the trials of a flutter search): the
// first run fills the cache; a run at another Ubar started from it is bit for bit the run that solves
// its own start; a run at another initial pose does not take it.
TEST(SteadyStartCache, SharedStartGivesTheSameRunAsItsOwn) {
  sim::Case c = coarse_euler_64a006(0.85, 2.0, sim::TimeScheme::dual_time);
  c.timeline.tbar_end = 0.5;
  sim::SteadyStartCache start;
  runs::run_response(c, {}, &start);
  ASSERT_TRUE(start.flow != nullptr);
  sim::Case other = c;
  other.speed.ubar = 2.3;
  const runs::ResponseResult shared = runs::run_response(other, {}, &start);
  const runs::ResponseResult own = runs::run_response(other, {});
  ASSERT_EQ(shared.history->size(), own.history->size());
  for (std::size_t i = 0; i < own.history->size(); ++i) {
    EXPECT_EQ(shared.history->alpha_deg[i], own.history->alpha_deg[i]);
    EXPECT_EQ(shared.history->cl[i], own.history->cl[i]);
  }
  sim::Case moved = other;
  moved.initial.alpha_deg = 2.0 * c.initial.alpha_deg + 0.5;
  const runs::ResponseResult moved_shared = runs::run_response(moved, {}, &start);
  const runs::ResponseResult moved_own = runs::run_response(moved, {});
  EXPECT_EQ(moved_shared.history->cl.front(), moved_own.history->cl.front());
  EXPECT_NE(moved_own.history->cl.front(), own.history->cl.front());
}

// A run whose steady start stopped short of its drop says so, and so does a run that takes that
// start from the shared cache; a converged start adds no note.
TEST(SteadyStartCache, AnUnconvergedStartIsNotedOnEveryRunThatUsesIt) {
  sim::Case c = coarse_euler_64a006(0.85, 2.0, sim::TimeScheme::dual_time);
  c.timeline.tbar_end = 0.2;
  auto start_note = [](const std::vector<std::string>& notes) {
    for (const std::string& n : notes)
      if (n.find("steady start's density residual fell") != std::string::npos) return true;
    return false;
  };
  EXPECT_FALSE(start_note(runs::run_response(c, {}).notes));
  c.numerics.max_iterations = 10;  // the start stops after 10 cycles, short of its 6 orders
  sim::SteadyStartCache start;
  EXPECT_TRUE(start_note(runs::run_response(c, {}, &start).notes));
  ASSERT_TRUE(start.flow != nullptr);
  sim::Case other = c;
  other.speed.ubar = 2.3;
  EXPECT_TRUE(start_note(runs::run_response(other, {}, &start).notes));
}

// The same for closed loops that differ in the controller and actuator (a suppression map's runs):
// a run from the shared start is bit for bit the run that solves its own.
TEST(SteadyStartCache, ClosedLoopsOfAMapShareTheStart) {
  sim::Case c = sim::find_preset("fig4")->value;
  c.mesh.preset = "coarse";
  c.timeline.tbar_end = 1.0;  // into the learning period: the flap moves, the flow answers
  sim::SteadyStartCache start;
  runs::run_closed_loop(c, {}, {&start});
  ASSERT_TRUE(start.flow != nullptr);
  sim::Case other = c;
  other.actuator.beta_max_deg = 4.0;
  other.controller.sample_period_tau = 0.8 * flutterlab::pi;
  other.controller.seed = 7;
  const runs::ClosedLoopResult shared = runs::run_closed_loop(other, {}, {&start});
  const runs::ClosedLoopResult own = runs::run_closed_loop(other, {});
  ASSERT_EQ(shared.history->size(), own.history->size());
  double moved = 0.0;
  for (std::size_t i = 0; i < own.history->size(); ++i) {
    EXPECT_EQ(shared.history->alpha_deg[i], own.history->alpha_deg[i]);
    EXPECT_EQ(shared.history->cl[i], own.history->cl[i]);
    moved = std::max(moved, std::abs(own.history->beta_deg[i]));
  }
  EXPECT_GT(moved, 0.1);  // the learning motion ran
}
