// The coupled loop: wind-off energy, Theodorsen growth equal to the state matrix's eigenvalue, a
// driven flap that replays a free flap's motion, sample hooks, perturbations, the history contract.
#include "engine/simulation/coupled_run.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>

#include "engine/control/actuator.hpp"
#include "engine/core/errors.hpp"
#include "engine/linear_aero/wagner_finite_state.hpp"

namespace sim = flutterlab::simulation;
namespace st = flutterlab::structure;
namespace la = flutterlab::linear_aero;
using flutterlab::pi;

namespace {
st::SectionParameters paper_64a006(double mu) {
  st::SectionParameters s;  // defaults are the paper's 64A006 section
  s.mu = mu;
  return s;
}
double max_real_eigenvalue(const Eigen::MatrixXd& A) {
  Eigen::EigenSolver<Eigen::MatrixXd> eig(A);
  return eig.eigenvalues().real().maxCoeff();
}
}  // namespace

TEST(CoupledRun, WindOffEnergyIsConservedOverHundredPeriods) {
  sim::CoupledRunOptions o;
  o.tbar_end = 100.0;
  o.record_history = false;
  sim::CoupledRun run(sim::make_wind_off_model(paper_64a006(60.0), st::FlapMode::free), o);
  st::SectionState s0;
  s0.q << 0.02, 2.0 * pi / 180, -1.0 * pi / 180;
  s0.q_rate << 0.0, 0.01, 0.03;
  run.initialize(s0);
  const st::SectionDynamics& d = run.model().section();
  const double e0 = d.kinetic_energy(run.state()) + d.strain_energy(run.state());
  run.advance_to_end();
  const double e1 = d.kinetic_energy(run.state()) + d.strain_energy(run.state());
  EXPECT_NEAR(run.tbar(), 100.0, 1e-9);
  EXPECT_NEAR(e1 / e0 - 1.0, 0.0, 1e-10);
}

TEST(CoupledRun, TheodorsenGrowthEqualsLeastStableEigenvalue) {
  const st::SectionParameters s = paper_64a006(60.0);
  const double ubar = 3.0;
  const la::JonesSectionSystem sys(s, ubar, st::FlapMode::free);
  const double sigma = max_real_eigenvalue(sys.A());
  sim::CoupledRunOptions o;
  o.tbar_end = 60.0;
  sim::CoupledRun run(sim::make_theodorsen_model(s, ubar, st::FlapMode::free), o);
  st::SectionState s0;
  s0.q(1) = 1.0 * pi / 180;
  run.initialize(s0);
  // energy-like amplitude over late windows: ln(A2/A1)/dtau -> sigma
  run.advance_to(40.0);
  double peak1 = 0.0;
  while (run.tbar() < 45.0 - 1e-12) {
    run.step();
    peak1 = std::max(peak1, std::abs(run.state().alpha()));
  }
  run.advance_to(55.0);
  double peak2 = 0.0;
  while (run.tbar() < 60.0 - 1e-12) {
    run.step();
    peak2 = std::max(peak2, std::abs(run.state().alpha()));
  }
  const double measured = std::log(peak2 / peak1) / (2.0 * pi * 15.0);
  EXPECT_NEAR(measured, sigma, 2e-3 * std::abs(sigma) + 2e-4);
}

TEST(CoupledRun, DrivenFlapReplayingFreeFlapMotionReproducesTheResponse) {
  const st::SectionParameters s = paper_64a006(60.0);
  const double ubar = 2.0;
  sim::CoupledRunOptions o;
  o.tbar_end = 5.0;
  o.dtau = 2.0 * pi / 400.0;
  sim::CoupledRun free_run(sim::make_theodorsen_model(s, ubar, st::FlapMode::free), o);
  st::SectionState s0;
  s0.q << 0.01, 1.0 * pi / 180, 2.0 * pi / 180;
  free_run.initialize(s0);
  std::vector<st::FlapMotion> flap{{s0.q(2), s0.q_rate(2), free_run.state().q_accel(2)}};
  while (!free_run.is_finished()) {
    free_run.step();
    flap.push_back({free_run.state().q(2), free_run.state().q_rate(2), free_run.state().q_accel(2)});
  }
  sim::CoupledRun driven(sim::make_theodorsen_model(s, ubar, st::FlapMode::driven), o);
  long n = 0;
  driven.set_flap_drive([&](double, double, double) { return flap[n++]; });
  st::SectionState d0 = s0;
  d0.q_accel(2) = flap[0].beta_accel;
  driven.initialize(d0);
  driven.advance_to_end();
  const sim::TimeHistory& a = free_run.history();
  const sim::TimeHistory& b = driven.history();
  ASSERT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, std::abs(a.alpha_deg[i] - b.alpha_deg[i]));
  EXPECT_LT(worst, 1e-4);  // of a 1 deg response: the quadratic replay is third-order accurate
  EXPECT_NEAR(a.ch.back(), b.ch.back(), 1e-5);
}

TEST(CoupledRun, SampleHookRunsAtEachSampleInstantAndStepsAlign) {
  sim::CoupledRunOptions o;
  o.tbar_end = 2.0;
  sim::CoupledRun run(sim::make_theodorsen_model(paper_64a006(60.0), 2.0, st::FlapMode::driven), o);
  std::vector<double> sample_tau;
  const double te = 0.4 * pi;
  run.set_sample_hook(te, [&](sim::CoupledRun& r, long k) {
    sample_tau.push_back(r.tau());
    EXPECT_EQ(static_cast<long>(sample_tau.size()) - 1, k);
    r.set_flap_command(0.01 * static_cast<double>(k % 2));
  });
  run.set_flap_drive([](double, double, double cmd) { return st::FlapMotion{cmd, 0.0, 0.0}; });
  run.initialize({});
  run.advance_to_end();
  ASSERT_EQ(sample_tau.size(), 10u);  // 5 samples per tbar at Te = 0.4 pi
  for (std::size_t k = 0; k < sample_tau.size(); ++k) EXPECT_NEAR(sample_tau[k], te * k, 1e-12);
  EXPECT_NEAR(std::fmod(te / run.dtau(), 1.0), 0.0, 1e-9);
}

TEST(CoupledRun, PlungeVelocityStepChangesOnlyThePlungeRate) {
  sim::CoupledRunOptions o;
  o.tbar_end = 1.0;
  sim::CoupledRun run(sim::make_theodorsen_model(paper_64a006(60.0), 2.0, st::FlapMode::free), o);
  run.schedule_plunge_velocity_step(0.5, -0.01);
  run.initialize({});
  run.advance_to(0.5 - 1e-3);
  EXPECT_DOUBLE_EQ(run.state().q_rate(0), 0.0);
  run.step();  // the step starting at or after tbar 0.5 applies it
  EXPECT_LT(run.state().q_rate(0), -0.005);
  EXPECT_GT(std::abs(run.state().alpha()), 0.0);
}

TEST(CoupledRun, HistoryColumnsFollowTheContract) {
  sim::CoupledRunOptions o;
  o.tbar_end = 1.0;
  o.sensor_x_over_c = 0.5;
  const st::SectionParameters s = paper_64a006(60.0);
  sim::CoupledRun run(sim::make_theodorsen_model(s, 2.5, st::FlapMode::free), o);
  st::SectionState s0;
  s0.q_rate(2) = 0.05;
  run.initialize(s0);
  run.advance_to_end();
  const sim::TimeHistory& h = run.history();
  ASSERT_EQ(h.size(), 101u);
  EXPECT_DOUBLE_EQ(h.tbar.front(), 0.0);
  EXPECT_NEAR(h.tbar.back(), 1.0, 1e-12);
  for (const auto& [name, column] : h.columns()) EXPECT_EQ(column->size(), h.size()) << name;
  // power = ch d(beta)/d(tbar), beta in rad
  const double beta_rate_tbar = 2.0 * pi * run.state().q_rate(2);
  EXPECT_NEAR(h.power_coefficient.back(), h.ch.back() * beta_rate_tbar, 1e-15);
  // sensor at midchord: xi'' + (0 - a_h) alpha''
  const st::SectionState& x = run.state();
  EXPECT_NEAR(h.sensor.back(), x.q_accel(0) + 0.2 * x.q_accel(1), 1e-14);
}

// A rate-limited actuator slewing to random targets: its rate jumps at step boundaries (a slew that
// starts at a command) and within steps (one that arrives). The power's trapezoid over the history is
// the trapezoid of Ch d(beta) over the steps (to round-off; the first row's half weight aside), over
// an ensemble of actuators, targets and time steps. A power with the rate of the step before alone
// misses it by the size of the jumps.
TEST(CoupledRun, DrivenFlapPowerIntegratesToTheHingeMomentsWorkOverTheSteps) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 12; ++trial) {
    sim::CoupledRunOptions o;
    o.tbar_end = 3.0;
    o.dtau = 2.0 * pi / (20.0 + 100.0 * unit(rng));
    sim::CoupledRun run(sim::make_theodorsen_model(paper_64a006(60.0), 2.5, st::FlapMode::driven), o);
    flutterlab::control::Actuator actuator({2.0 * pi / 180, (0.5 + 3.0 * unit(rng)) * pi / 180, 0.0});
    const int steps_per_command = 3 + static_cast<int>(10 * unit(rng));
    long n = 0;
    double target = 0.0;
    run.set_flap_drive([&](double, double dtau, double) {
      if (n++ % steps_per_command == 0) target = (4.0 * unit(rng) - 2.0) * pi / 180;
      const double beta0 = actuator.position();
      return st::FlapMotion{beta0, (actuator.advance(target, dtau) - beta0) / dtau, 0.0};
    });
    run.initialize({});
    run.advance_to_end();
    const sim::TimeHistory& h = run.history();
    double power = 0.0, work = 0.0, scale = 0.0, one_sided = 0.0;
    for (std::size_t i = 0; i + 1 < h.size(); ++i) {
      const double dtbar = h.tbar[i + 1] - h.tbar[i];
      const double dbeta = (h.beta_deg[i + 1] - h.beta_deg[i]) * pi / 180;
      power += 0.5 * (h.power_coefficient[i] + h.power_coefficient[i + 1]) * dtbar;
      work += 0.5 * (h.ch[i] + h.ch[i + 1]) * dbeta;
      one_sided += h.ch[i + 1] * dbeta;
      scale += std::abs(h.ch[i + 1] * dbeta);
    }
    // the first row's rate is half the first step's (the flap starts from rest): the trapezoid of
    // the power gives its Ch half the weight of that of Ch d(beta)
    const double first = 0.5 * (h.tbar[1] - h.tbar[0]) * h.power_coefficient[0];
    EXPECT_NEAR(power + first, work, 1e-12 * scale) << "trial " << trial;
    EXPECT_GT(std::abs(one_sided - work), 1e-3 * scale)
        << "trial " << trial << ": the test must tell them apart";
  }
}

// The memory bound: a run of more steps than CoupledRunOptions::max_history_rows keeps every k-th
// step (k = ceil(steps / limit)) and the last, the same rows as the full history's.
TEST(CoupledRun, AHistoryBeyondItsRowLimitKeepsEveryKthStepAndTheLast) {
  for (long limit : {50L, 41L, 7L}) {
    sim::CoupledRunOptions o;
    o.tbar_end = 1.0;
    auto response = [&](long rows) {
      o.max_history_rows = rows;
      sim::CoupledRun run(sim::make_theodorsen_model(paper_64a006(60.0), 2.5, st::FlapMode::free), o);
      st::SectionState s0;
      s0.q(1) = 0.02;
      run.initialize(s0);
      run.advance_to_end();
      return run.take_history();
    };
    const sim::TimeHistory full = response(1'000'000), kept = response(limit);
    ASSERT_EQ(full.step_stride, 1);
    const long steps = static_cast<long>(full.size()) - 1;
    const long k = (steps + limit - 1) / limit;
    EXPECT_EQ(kept.step_stride, k) << "limit " << limit;
    std::vector<long> rows;
    for (long i = 0; i <= steps; ++i)
      if (i % k == 0 || i == steps) rows.push_back(i);
    ASSERT_EQ(kept.size(), rows.size()) << "limit " << limit;
    EXPECT_LE(static_cast<long>(kept.size()), limit + 2);
    for (std::size_t j = 0; j < rows.size(); ++j) {
      EXPECT_EQ(kept.tbar[j], full.tbar[static_cast<std::size_t>(rows[j])]);
      EXPECT_EQ(kept.alpha_deg[j], full.alpha_deg[static_cast<std::size_t>(rows[j])]);
    }
  }
}

// FlapMode::spring_driven: the actuator anchors the hinge spring. Wind off, with the anchor held at
// 2 deg from rest at 0, the flap oscillates about the static equilibrium q = (0, 0, beta_a) (K is
// diagonal), overshooting it; the same with air (Theodorsen) the hinge moment moves the flap away
// from the anchor, unlike a driven (angle) flap which sits at it.
TEST(CoupledRun, SpringDrivenFlapOscillatesAboutItsAnchor) {
  const double anchor = 2.0 * flutterlab::deg_to_rad;
  sim::CoupledRunOptions o;
  o.tbar_end = 40.0;
  sim::CoupledRun run(sim::make_wind_off_model(paper_64a006(60.0), st::FlapMode::spring_driven), o);
  run.set_flap_drive([&](double, double, double) { return st::FlapMotion{anchor, 0.0, 0.0}; });
  run.initialize(st::SectionState{});
  run.advance_to_end();
  const sim::TimeHistory& h = run.history();
  double mean_beta = 0.0, mean_alpha = 0.0, peak_beta = 0.0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    mean_beta += h.beta_deg[i] / h.size();
    mean_alpha += h.alpha_deg[i] / h.size();
    peak_beta = std::max(peak_beta, h.beta_deg[i]);
  }
  EXPECT_NEAR(mean_beta, 2.0, 0.05);
  EXPECT_NEAR(mean_alpha, 0.0, 0.02);
  EXPECT_GT(peak_beta, 3.0);  // a step on a spring overshoots (to ~2 x without coupling)

  for (st::FlapMode mode : {st::FlapMode::driven, st::FlapMode::spring_driven}) {
    sim::CoupledRunOptions oa;
    oa.tbar_end = 5.0;
    sim::CoupledRun air(sim::make_theodorsen_model(paper_64a006(60.0), 2.0, mode), oa);
    air.set_flap_drive([&](double, double, double) { return st::FlapMotion{anchor, 0.0, 0.0}; });
    st::SectionState s0;
    s0.q(2) = anchor;
    air.initialize(s0);
    air.advance_to_end();
    const double beta_end = air.history().beta_deg.back();
    if (mode == st::FlapMode::driven)
      EXPECT_DOUBLE_EQ(beta_end, 2.0);
    else
      EXPECT_GT(std::abs(beta_end - 2.0), 0.01) << "the hinge moment must move a spring-driven flap";
  }
}

namespace {
// A model whose "flow" fails, as an Euler solution does at large angles, once |alpha| passes
// `fails_beyond`: Theodorsen's otherwise.
class FailingAtLargePitch : public sim::AerodynamicModel {
 public:
  FailingAtLargePitch(std::unique_ptr<sim::AerodynamicModel> inner, double fails_beyond)
      : inner_(std::move(inner)), fails_beyond_(fails_beyond) {}
  std::string_view name() const override { return inner_->name(); }
  const st::SectionDynamics& section() const override { return inner_->section(); }
  double preferred_dtau() const override { return inner_->preferred_dtau(); }
  void initialize(const st::SectionState& state) override { inner_->initialize(state); }
  void step(double dtau, const st::FlapTrajectory* flap) override {
    inner_->step(dtau, flap);
    if (std::abs(inner_->section_state().alpha()) > fails_beyond_)
      throw flutterlab::DivergenceError("the flow failed");
  }
  void set_section_rates(const Eigen::Vector3d& q_rate) override { inner_->set_section_rates(q_rate); }
  const st::SectionState& section_state() const override { return inner_->section_state(); }
  st::AeroCoefficients loads() const override { return inner_->loads(); }

 private:
  std::unique_ptr<sim::AerodynamicModel> inner_;
  double fails_beyond_;
};

/// A coupled run that ended early: its outputs and why it stopped.
struct EndedRun : sim::RunOutputs {
  sim::RunStop stop;
};

EndedRun run_failing_flutter(double stop_alpha_deg, double& failed_at_tbar) {
  const st::SectionParameters s = paper_64a006(35.05);  // the preset's: fluttering at Ubar 3.5
  sim::CoupledRunOptions o;
  o.tbar_end = 200.0;
  o.stop_alpha_rad = stop_alpha_deg * pi / 180;
  sim::CoupledRun run(std::make_unique<FailingAtLargePitch>(
                          sim::make_theodorsen_model(s, 3.5, st::FlapMode::free), 6.0 * pi / 180),
                      o);
  st::SectionState s0;
  s0.q(1) = 0.5 * pi / 180;
  run.initialize(s0);
  run.advance_to_end();
  failed_at_tbar = run.tbar();
  EndedRun r;
  r.history = run.take_history();
  r.stop = run.record_amplitude_stop(r.notes);
  return r;
}
}  // namespace

// A flow that fails once the flutter has grown past half of timeline.stop_alpha_deg ends the run at
// the last step that succeeded, with the history so far; below that the failure is the run's error.
TEST(CoupledRun, FlowFailureBeyondHalfTheStopAngleEndsTheRunWithItsHistory) {
  double tbar = 0.0;
  const EndedRun r = run_failing_flutter(10.0, tbar);
  EXPECT_TRUE(r.stop.by_divergence);
  EXPECT_FALSE(r.stop.by_amplitude);
  EXPECT_LT(tbar, 200.0);
  ASSERT_TRUE(r.history.has_value());
  EXPECT_NEAR(r.history->tbar.back(), tbar, 1e-12);
  double peak = 0.0;
  for (double a : r.history->alpha_deg) {
    EXPECT_TRUE(std::isfinite(a));
    peak = std::max(peak, std::abs(a));
  }
  EXPECT_GT(peak, 5.0);  // the flutter had grown beyond half of 10 deg
  EXPECT_LE(peak, 6.0);  // and the failed step is not in the history
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes.back().find("the flow failed"), std::string::npos);

  EXPECT_THROW(run_failing_flutter(20.0, tbar), flutterlab::DivergenceError);  // fails below 10 deg
  EXPECT_THROW(run_failing_flutter(0.0, tbar), flutterlab::DivergenceError);   // no stop angle
}

namespace {
// A model whose state stops being numbers (as an overflowing linear model's or a broken flow's
// would) once |alpha| passes `breaks_beyond`: Theodorsen's otherwise.
class NonFiniteAtLargePitch : public sim::AerodynamicModel {
 public:
  NonFiniteAtLargePitch(std::unique_ptr<sim::AerodynamicModel> inner, double breaks_beyond)
      : inner_(std::move(inner)), breaks_beyond_(breaks_beyond) {}
  std::string_view name() const override { return inner_->name(); }
  const st::SectionDynamics& section() const override { return inner_->section(); }
  double preferred_dtau() const override { return inner_->preferred_dtau(); }
  void initialize(const st::SectionState& state) override {
    inner_->initialize(state);
    state_ = inner_->section_state();
  }
  void step(double dtau, const st::FlapTrajectory* flap) override {
    inner_->step(dtau, flap);
    state_ = inner_->section_state();
    if (std::abs(state_.alpha()) > breaks_beyond_) state_.q_rate(1) = std::numeric_limits<double>::infinity();
  }
  void set_section_rates(const Eigen::Vector3d& q_rate) override { inner_->set_section_rates(q_rate); }
  const st::SectionState& section_state() const override { return state_; }
  st::AeroCoefficients loads() const override { return inner_->loads(); }

 private:
  std::unique_ptr<sim::AerodynamicModel> inner_;
  double breaks_beyond_;
  st::SectionState state_;
};

EndedRun run_breaking_flutter(double stop_alpha_deg, double& ended_at_tbar) {
  sim::CoupledRunOptions o;
  o.tbar_end = 200.0;
  o.stop_alpha_rad = stop_alpha_deg * pi / 180;
  sim::CoupledRun run(
      std::make_unique<NonFiniteAtLargePitch>(
          sim::make_theodorsen_model(paper_64a006(35.05), 3.5, st::FlapMode::free), 6.0 * pi / 180),
      o);
  st::SectionState s0;
  s0.q(1) = 0.5 * pi / 180;
  run.initialize(s0);
  run.advance_to_end();
  ended_at_tbar = run.tbar();
  EndedRun r;
  r.history = run.take_history();
  r.stop = run.record_amplitude_stop(r.notes);
  return r;
}
}  // namespace

// A state that is no longer finite is the run's error, naming what and when, like a flow that fails;
// beyond half the stop angle it ends the run at the last good step, by the same rule.
TEST(CoupledRun, StateThatStopsBeingNumbersFailsNamingWhatAndWhenOrEndsBeyondHalfTheStopAngle) {
  double tbar = 0.0;
  try {
    run_breaking_flutter(0.0, tbar);
    FAIL() << "expected a DivergenceError";
  } catch (const flutterlab::DivergenceError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("alpha rate (inf)"), std::string::npos) << m;
    EXPECT_NE(m.find("became non-finite in the step from tbar "), std::string::npos) << m;
  }
  EXPECT_THROW(run_breaking_flutter(20.0, tbar), flutterlab::DivergenceError);  // breaks below 10 deg

  const EndedRun r = run_breaking_flutter(10.0, tbar);
  EXPECT_TRUE(r.stop.by_divergence);
  EXPECT_FALSE(r.stop.by_amplitude);
  ASSERT_TRUE(r.history.has_value());
  EXPECT_NEAR(r.history->tbar.back(), tbar, 1e-12);
  for (const auto& [name, column] : r.history->columns())
    for (double x : *column) ASSERT_TRUE(std::isfinite(x)) << name;
  double peak = 0.0;
  for (double a : r.history->alpha_deg) peak = std::max(peak, std::abs(a));
  EXPECT_GT(peak, 5.0);
  EXPECT_LE(peak, 6.0);  // the broken step is not in the history
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes.back().find("the coupled state failed"), std::string::npos) << r.notes.back();
  EXPECT_NE(r.notes.back().find("alpha rate (inf)"), std::string::npos) << r.notes.back();
}

// A controller (the sample hook) that fails is the run's error with the run's tbar.
TEST(CoupledRun, SampleHookDivergenceFailsWithTheTbar) {
  sim::CoupledRunOptions o;
  o.tbar_end = 10.0;
  sim::CoupledRun run(sim::make_theodorsen_model(paper_64a006(60.0), 2.0, st::FlapMode::driven), o);
  run.set_sample_hook(0.4 * pi, [](sim::CoupledRun&, long k) {
    if (k == 7) throw flutterlab::DivergenceError("the estimate failed");
  });
  run.initialize(st::SectionState{});
  try {
    run.advance_to_end();
    FAIL() << "expected a DivergenceError";
  } catch (const flutterlab::DivergenceError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("the estimate failed (coupled run at tbar 1.4"), std::string::npos) << m;
  }
}

// The closed loops of either model stop at the default 15 deg; Theodorsen responses run to the end
// (their growth rate is the answer), Euler responses stop there too.
TEST(CoupledRun, DefaultStopAngleHoldsForEveryClosedLoopAndForEulerResponses) {
  sim::Case c;
  for (sim::AeroModel m : {sim::AeroModel::euler, sim::AeroModel::theodorsen}) {
    c.flow.aero_model = m;
    EXPECT_NEAR(sim::stop_alpha_rad(c, sim::StoppingRun::closed_loop), 15.0 * pi / 180, 1e-15);
    c.timeline.stop_alpha_deg = 40.0;
    EXPECT_NEAR(sim::stop_alpha_rad(c, sim::StoppingRun::closed_loop), 40.0 * pi / 180, 1e-15);
    EXPECT_NEAR(sim::stop_alpha_rad(c, sim::StoppingRun::response), 40.0 * pi / 180, 1e-15);
    c.timeline.stop_alpha_deg = 0.0;
  }
  c.flow.aero_model = sim::AeroModel::euler;
  EXPECT_NEAR(sim::stop_alpha_rad(c, sim::StoppingRun::response), 15.0 * pi / 180, 1e-15);
  c.flow.aero_model = sim::AeroModel::theodorsen;
  EXPECT_EQ(sim::stop_alpha_rad(c, sim::StoppingRun::response), 0.0);
}
