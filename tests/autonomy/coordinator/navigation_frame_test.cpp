// NavigationFrame (dead reckoning once the position estimate is not trusted) on its own, and
// inside the Coordinator: a diverging estimate with a good velocity, the vehicle still lands
// where the autonomy means.
#include "autonomy/navigation_frame.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "autonomy/coordinator.hpp"
#include "autonomy/lsd/landing_site.hpp"
#include "autonomy/testing/fake_connector.hpp"
#include "autonomy/testing/plans.hpp"

namespace msh::autonomy {
namespace {

using testing::FakeConnector;

constexpr TimeNs kMs = 1'000'000;
constexpr TimeNs kS = 1'000 * kMs;
const std::string kConfig = std::string(MSH_SOURCE_DIR) + "/autonomy/data/autonomy.yaml";

// Scripted telemetry: truth flies east at 1 m/s at 10 m; from drift_from the estimate drifts
// north at 1 m/s; from untrusted_from its confidence is 0.2. The velocity estimate is truth.
struct Script {
  TimeNs drift_from = 10 * kS;
  TimeNs untrusted_from = 12 * kS;
  bool armed = true;
  [[nodiscard]] Eigen::Vector3d truth(TimeNs t) const {
    return {static_cast<double>(t) * 1e-9, 0.0, 10.0};
  }
  [[nodiscard]] Eigen::Vector3d drift(TimeNs t) const {
    return {0.0, t > drift_from ? static_cast<double>(t - drift_from) * 1e-9 : 0.0, 0.0};
  }
  void apply(FakeConnector* c, TimeNs t) const {
    c->advance_to(t);
    VehicleTelemetry& tm = c->mutable_telemetry();
    tm.armed = armed;
    tm.estimate.valid = true;
    tm.estimate.p_W = truth(t) + drift(t);
    tm.estimate.v_W = {1.0, 0.0, 0.0};
    tm.estimate.position_sigma = 0.1;
    tm.estimate.confidence = t >= untrusted_from ? 0.2 : 0.95;
  }
};

/// Steps the script and the frame at 20 Hz over [from, to]; returns the last stamp.
TimeNs run(const Script& s, FakeConnector* fc, NavigationFrame* nav, TimeNs from, TimeNs to) {
  TimeNs last = from;
  for (TimeNs t = from; t <= to; t += 50 * kMs) {
    s.apply(fc, t);
    nav->update();
    last = t;
  }
  return last;
}

DeadReckoningConfig defaults() {
  return DeadReckoningConfig{};
}

TEST(NavigationFrame, PassesThroughWhileTrusted) {
  FakeConnector fc;
  NavigationFrame nav(fc, defaults(), 0.5);
  const Script s;
  run(s, &fc, &nav, 0, 11 * kS - 50 * kMs);
  EXPECT_FALSE(nav.dead_reckoning());
  EXPECT_FALSE(nav.telemetry().estimate.dead_reckoned);
  // The drift that started at 10 s is not known yet: the estimate is passed as it is.
  EXPECT_EQ(nav.telemetry().estimate.p_W, fc.telemetry().estimate.p_W);
  Setpoint sp;
  sp.p_W = {5.0, 5.0, 10.0};
  nav.send_setpoint(sp);
  EXPECT_EQ(fc.last_setpoint().p_W, sp.p_W);
}

TEST(NavigationFrame, DeadReckonsOnVelocityAndShiftsSetpointsWithTheDrift) {
  FakeConnector fc;
  NavigationFrame nav(fc, defaults(), 0.5);
  const Script s;
  TimeNs t = 0;
  for (; t <= 30 * kS; t += 50 * kMs) {
    s.apply(&fc, t);
    nav.update();
    if (t == s.untrusted_from) {
      EXPECT_TRUE(nav.switched());
    } else {
      EXPECT_FALSE(nav.switched()) << t;
    }
  }
  t -= 50 * kMs;
  ASSERT_TRUE(nav.dead_reckoning());
  EXPECT_EQ(nav.switched_at(), s.untrusted_from);
  const PoseEstimate& e = nav.telemetry().estimate;
  EXPECT_TRUE(e.dead_reckoned);
  EXPECT_DOUBLE_EQ(e.confidence, 0.2);  // the estimator's own, unchanged
  // p_dr = the estimate at the switch (2 m of drift already in it) + the true motion since.
  const Eigen::Vector3d expected = s.truth(t) + s.drift(s.untrusted_from);
  EXPECT_NEAR((e.p_W - expected).norm(), 0.0, 1e-6);
  EXPECT_NEAR(e.position_sigma, 0.1 + 0.05 * 18.0, 1e-9);
  // The offset is the drift since the switch: 18 m north.
  EXPECT_NEAR((nav.offset() - Eigen::Vector3d(0.0, 18.0, 0.0)).norm(), 0.0, 1e-6);

  // A position setpoint in the navigation frame reaches the flight controller shifted by the
  // drift since the switch; a velocity setpoint's velocity is unchanged.
  Setpoint sp;
  sp.type = Setpoint::Type::kPositionXyVelocityZ;
  sp.p_W = {5.0, 5.0, 10.0};
  sp.v_W = {0.0, 0.0, -1.2};
  nav.send_setpoint(sp);
  EXPECT_NEAR((fc.last_setpoint().p_W - Eigen::Vector3d(5.0, 23.0, 10.0)).norm(), 0.0, 1e-6);
  EXPECT_EQ(fc.last_setpoint().v_W, sp.v_W);
  // One second later the drift is 1 m larger, and so is the shift of the same target.
  run(s, &fc, &nav, t + 50 * kMs, 31 * kS);
  nav.send_setpoint(sp);
  EXPECT_NEAR((fc.last_setpoint().p_W - Eigen::Vector3d(5.0, 24.0, 10.0)).norm(), 0.0, 1e-6);
}

TEST(NavigationFrame, RePosesDepthFramesAndDropsThoseFromBeforeTheSwitch) {
  FakeConnector fc;
  NavigationFrame nav(fc, defaults(), 0.5);
  const Script s;
  const TimeNs t = run(s, &fc, &nav, 0, 20 * kS);
  const Eigen::Vector3d cam(0.1, 0.0, -0.05);
  DepthFrame before;
  before.stamp = s.untrusted_from - 100 * kMs;
  before.p_WC = s.truth(before.stamp) + s.drift(before.stamp) + cam;
  DepthFrame late;  // taken 1 s ago: re-posed with the offset of then, not of now
  late.stamp = t - kS;
  late.p_WC = s.truth(late.stamp) + s.drift(late.stamp) + cam;
  DepthFrame fresh;
  fresh.stamp = t;
  fresh.p_WC = s.truth(t) + s.drift(t) + cam;
  fc.push_depth_frame(before);
  fc.push_depth_frame(late);
  fc.push_depth_frame(fresh);
  DepthFrame f;
  ASSERT_TRUE(nav.poll_depth_frame(&f));
  EXPECT_EQ(f.stamp, late.stamp);  // `before` was dropped
  const Eigen::Vector3d d_sw = s.drift(s.untrusted_from);
  EXPECT_NEAR((f.p_WC - (s.truth(late.stamp) + d_sw + cam)).norm(), 0.0, 1e-6);
  ASSERT_TRUE(nav.poll_depth_frame(&f));
  EXPECT_EQ(f.stamp, fresh.stamp);
  EXPECT_NEAR((f.p_WC - (s.truth(t) + d_sw + cam)).norm(), 0.0, 1e-6);
  EXPECT_FALSE(nav.poll_depth_frame(&f));
}

TEST(NavigationFrame, BudgetEndsTheTrust) {
  FakeConnector fc;
  DeadReckoningConfig c;
  c.max_s = 20.0;
  NavigationFrame nav(fc, c, 0.5);
  const Script s;
  run(s, &fc, &nav, 0, 32 * kS);
  EXPECT_TRUE(nav.telemetry().estimate.dead_reckoned);  // 20 s after the switch at 12 s
  s.apply(&fc, 32 * kS + 50 * kMs);
  nav.update();
  EXPECT_FALSE(nav.telemetry().estimate.dead_reckoned);
  EXPECT_TRUE(nav.dead_reckoning());  // still the frame the map and setpoints are in
}

TEST(NavigationFrame, AnInvalidEstimateEndsTheTrustForGood) {
  FakeConnector fc;
  NavigationFrame nav(fc, defaults(), 0.5);
  const Script s;
  const TimeNs t = run(s, &fc, &nav, 0, 15 * kS) + 50 * kMs;
  ASSERT_TRUE(nav.telemetry().estimate.dead_reckoned);
  const Eigen::Vector3d held = nav.telemetry().estimate.p_W;
  fc.advance_to(t);
  fc.mutable_telemetry().estimate.valid = false;
  nav.update();
  EXPECT_FALSE(nav.telemetry().estimate.valid);
  run(s, &fc, &nav, t + 50 * kMs, 18 * kS);
  EXPECT_FALSE(nav.telemetry().estimate.dead_reckoned);
  EXPECT_EQ(nav.telemetry().estimate.p_W, held);  // nothing integrated over the gap
}

TEST(NavigationFrame, NeverSwitchesWhenDisabledOrDisarmed) {
  for (const bool enabled : {false, true}) {
    FakeConnector fc;
    DeadReckoningConfig c;
    c.enabled = enabled;
    NavigationFrame nav(fc, c, 0.5);
    Script s;
    s.armed = enabled ? false : true;  // enabled but disarmed, or armed but disabled
    run(s, &fc, &nav, 0, 20 * kS);
    EXPECT_FALSE(nav.dead_reckoning()) << enabled;
    EXPECT_EQ(nav.telemetry().estimate.p_W, fc.telemetry().estimate.p_W);
  }
}

// ---- inside the Coordinator --------------------------------------------------------------

MissionPlan make_plan() {
  return testing::line_plan("dr", 10.0, {{40.0, 0.0}});
}

struct Transitions : CoordinatorObserver {
  void on_transition(const fsm::TransitionRecord& r) override {
    if (r.outcome != fsm::EventOutcome::kTransition) return;
    log.push_back(std::string(r.from_name) + ">" + std::string(r.event_name) + ">" +
                  std::string(r.to_name));
  }
  std::vector<std::string> log;
};

// The estimate starts to drift north at 1 m/s mid-mission and loses confidence 1.5 s later (the
// drift is then 1.5 m); the Healthguard raises StateEstimatorFailure. A fallback site is known
// 6 m ahead. Returns where the vehicle really landed.
Eigen::Vector3d fly_diverging(bool dead_reckoning, Transitions* trace, bool* finished) {
  FakeConnector fc;
  ParameterServer params = Coordinator::default_parameters(kConfig);
  params.set("autonomy.lsd.enabled", false);
  params.set("autonomy.dead_reckoning.enabled", dead_reckoning);
  Coordinator co(kConfig, fc, params, make_plan());
  co.set_observer(trace);
  lsd::LandingSite site;
  site.id = 3;
  site.position = {16.0, 0.0, 0.0};
  site.confidence = 0.9;
  co.blackboard().set("landing_sites", std::vector<lsd::LandingSite>{site});
  TimeNs drift_from = -1;
  Eigen::Vector3d drift = Eigen::Vector3d::Zero();
  for (TimeNs t = 0; t <= 400 * kS && !co.finished(); t += 10 * kMs) {
    fc.advance_to(t);
    VehicleTelemetry& tm = fc.mutable_telemetry();
    if (drift_from < 0 && co.current_state() == "Mission" && tm.estimate.p_W.x() > 10.0)
      drift_from = t;
    if (drift_from >= 0 && tm.armed) {
      // The fake vehicle flies on its estimate: adding the drift here moves truth the other way.
      const Eigen::Vector3d step(0.0, 0.01, 0.0);  // 1 m/s over 10 ms
      tm.estimate.p_W += step;
      drift += step;
      if (t - drift_from >= 1500 * kMs) tm.estimate.confidence = 0.2;
    }
    co.step(t);
  }
  *finished = co.finished();
  return fc.telemetry().estimate.p_W - drift;  // truth
}

TEST(NavigationFrame, CoordinatorLandsOnTheSiteDespiteADivergingEstimate) {
  Transitions trace;
  bool finished = false;
  const Eigen::Vector3d truth = fly_diverging(true, &trace, &finished);
  std::string all;
  for (const auto& l : trace.log)
    all += l + "\n";
  ASSERT_TRUE(finished) << all;
  ASSERT_GE(trace.log.size(), 2U) << all;
  EXPECT_EQ(trace.log[trace.log.size() - 2], "Mission>StateEstimatorFailure>EmergencyLand") << all;
  EXPECT_EQ(trace.log.back(), "EmergencyLand>Success>Terminate");
  // The site was known in the frame of before the drift; dead reckoning started 1.5 m of drift
  // later, so it lands 1.5 m south of the site (the map built before the switch is off by the
  // same amount: that is why the Coordinator drops it when the LSD runs), not 20+ m away as
  // the growing drift would carry it.
  EXPECT_NEAR(truth.x(), 16.0, 0.6) << all;
  EXPECT_NEAR(truth.y(), -1.5, 0.3);
}

TEST(NavigationFrame, WithoutDeadReckoningTheSameFlightDescendsInPlace) {
  Transitions trace;
  bool finished = false;
  const Eigen::Vector3d truth = fly_diverging(false, &trace, &finished);
  ASSERT_TRUE(finished);
  EXPECT_EQ(trace.log.back(), "EmergencyLand>Success>Terminate");
  EXPECT_GT(std::abs(truth.x() - 16.0), 2.0);  // never went to the site
}

TEST(NavigationFrame, CoordinatorClearsTheLandingSiteMapAtTheSwitch) {
  FakeConnector fc;
  ParameterServer params = Coordinator::default_parameters(kConfig);
  Coordinator co(kConfig, fc, params, make_plan());
  co.blackboard().set("landing_sites", std::vector<lsd::LandingSite>(1));
  const Script s;
  for (TimeNs t = 0; t <= 13 * kS; t += 50 * kMs) {
    s.apply(&fc, t);
    co.step(t);
    if (t < s.untrusted_from) {
      EXPECT_FALSE(co.navigation().dead_reckoning());
    }
  }
  EXPECT_TRUE(co.navigation().dead_reckoning());
  const auto* sites = co.blackboard().get_ptr<std::vector<lsd::LandingSite>>("landing_sites");
  ASSERT_NE(sites, nullptr);
  EXPECT_TRUE(sites->empty());
}

}  // namespace
}  // namespace msh::autonomy
