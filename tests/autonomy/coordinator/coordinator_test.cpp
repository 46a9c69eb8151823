// The Coordinator with the shipped configuration, driven through the FakeConnector: whole
// missions end in Terminate by the paths the paper describes.
#include "autonomy/coordinator.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "autonomy/lsd/landing_site.hpp"
#include "autonomy/testing/fake_connector.hpp"
#include "autonomy/testing/plans.hpp"

namespace msh::autonomy {
namespace {

using testing::FakeConnector;

constexpr TimeNs kMs = 1'000'000;
constexpr TimeNs kS = 1'000 * kMs;
const std::string kConfig = std::string(MSH_SOURCE_DIR) + "/autonomy/data/autonomy.yaml";

MissionPlan make_plan() {
  MissionPlan plan = testing::line_plan("test", 5.0, {{20.0, 0.0}, {20.0, 20.0}});
  Waypoint& a = plan.waypoints[1];
  Task science;
  science.id = "look";
  science.payload = ScienceTask{"outcrop", 2.0, std::nullopt};
  a.tasks.push_back(science);
  Task gated;  // human-guided: only when the operator approved it (never here)
  gated.id = "gated";
  gated.payload = ScienceTask{"extra", 100.0, std::nullopt};
  gated.condition = Condition{"operator.approved", Condition::Op::kEq, true};
  a.tasks.push_back(gated);
  return plan;
}

// Records transitions as "From>Event>To" and counts BT status changes.
class Trace : public CoordinatorObserver {
 public:
  void on_transition(const fsm::TransitionRecord& r) override {
    if (r.outcome != fsm::EventOutcome::kTransition) return;
    states.emplace_back(r.to_name);
    log.push_back(std::string(r.from_name) + ">" + std::string(r.event_name) + ">" +
                  std::string(r.to_name));
  }
  void on_bt_status(std::string_view, const bt::StatusChange&) override { ++bt_changes; }
  std::vector<std::string> states;
  std::vector<std::string> log;
  long bt_changes = 0;
};

struct Rig {
  FakeConnector vehicle;
  ParameterServer params = Coordinator::default_parameters(kConfig);
  std::unique_ptr<Coordinator> coordinator;
  Trace trace;

  explicit Rig(bool lsd = false) {
    params.set("autonomy.lsd.enabled", lsd);
    coordinator = std::make_unique<Coordinator>(kConfig, vehicle, params, make_plan());
    coordinator->set_observer(&trace);
  }
  void publish_site(const Eigen::Vector3d& p, int id = 7, double confidence = 0.9) {
    lsd::LandingSite s;
    s.id = id;
    s.position = p;
    s.confidence = confidence;
    coordinator->blackboard().set("landing_sites", std::vector<lsd::LandingSite>{s});
  }
  // Runs at 100 Hz until finished or `limit`; `each` runs before every step.
  template <class F>
  void run(TimeNs limit, F&& each) {
    for (TimeNs t = vehicle.now(); t <= limit && !coordinator->finished(); t += 10 * kMs) {
      vehicle.advance_to(t);
      each(t);
      coordinator->step(t);
    }
  }
  void run(TimeNs limit) {
    run(limit, [](TimeNs) {});
  }
};

TEST(Coordinator, WholeMissionReachesTerminateAtTheLandingSite) {
  Rig rig;
  rig.publish_site({22.0, 18.0, 0.0});
  rig.run(300 * kS);
  ASSERT_TRUE(rig.coordinator->finished()) << rig.coordinator->current_state();
  const std::vector<std::string> expected = {">>Idle",
                                             "Idle>Success>Init",
                                             "Init>Success>PreChecks",
                                             "PreChecks>Success>Takeoff",
                                             "Takeoff>Success>Mission",
                                             "Mission>Success>Land",
                                             "Land>Success>Terminate"};
  EXPECT_EQ(rig.trace.log, expected);
  const VehicleTelemetry& tm = rig.vehicle.telemetry();
  EXPECT_EQ(tm.landed, LandedState::kOnGround);
  EXPECT_FALSE(tm.armed);
  EXPECT_NEAR(tm.estimate.p_W.x(), 22.0, 0.6);  // landed at the site, not where Land began
  EXPECT_NEAR(tm.estimate.p_W.y(), 18.0, 0.6);
  EXPECT_GT(rig.trace.bt_changes, 20);
  EXPECT_EQ(rig.coordinator->transitions().size(), 7U);
  // The gated task (not approved) was skipped: the mission took far less than its 100 s.
  EXPECT_LT(rig.vehicle.now(), 100 * kS);
}

TEST(Coordinator, BatteryCriticalMidMissionGivesEmergencyLandThenTerminate) {
  Rig rig;
  rig.publish_site({22.0, 18.0, 0.0});
  Eigen::Vector3d at_event = Eigen::Vector3d::Zero();
  bool posted = false;
  rig.run(300 * kS, [&](TimeNs t) {
    if (!posted && rig.coordinator->current_state() == "Mission" &&
        rig.vehicle.telemetry().estimate.p_W.x() > 10.0) {
      Event e;
      e.name = events::kBatteryCritical;
      e.source = EventSource::kInjected;
      e.stamp = t;
      rig.coordinator->post_event(e);
      at_event = rig.vehicle.telemetry().estimate.p_W;
      posted = true;
    }
  });
  ASSERT_TRUE(posted);
  ASSERT_TRUE(rig.coordinator->finished());
  const auto& log = rig.trace.log;
  ASSERT_GE(log.size(), 2U);
  EXPECT_EQ(log[log.size() - 2], "Mission>BatteryCritical>EmergencyLand");
  EXPECT_EQ(log.back(), "EmergencyLand>Success>Terminate");
  // Rapid descent where it was, gliding ahead (east: the heading) only while above the 4 m
  // flare height, at 1 m/s, so the camera sees new ground; no site came within reach.
  const double ahead = rig.vehicle.telemetry().estimate.p_W.x() - at_event.x();
  EXPECT_GT(ahead, 0.3);
  EXPECT_LT(ahead, 2.0);
  EXPECT_NEAR(rig.vehicle.telemetry().estimate.p_W.y(), at_event.y(), 0.5);
  EXPECT_EQ(rig.vehicle.telemetry().landed, LandedState::kOnGround);
  EXPECT_FALSE(rig.vehicle.telemetry().armed);
}

TEST(Coordinator, HealthguardBatteryCrossingDrivesTheTransition) {
  // The state of charge collapses mid-mission: the Healthguard raises BatteryLow,
  // BatteryCritical and EmergencyBattery (after their debounce); the most urgent wins.
  Rig rig;
  rig.publish_site({22.0, 18.0, 0.0});
  bool dropped = false;
  rig.run(300 * kS, [&](TimeNs) {
    if (!dropped && rig.coordinator->current_state() == "Mission") {
      rig.vehicle.mutable_telemetry().battery.state_of_charge = 0.02;
      dropped = true;
    }
  });
  ASSERT_TRUE(rig.coordinator->finished());
  bool saw_emergency = false;
  for (const auto& l : rig.trace.log)
    if (l.rfind("Mission>", 0) == 0) {
      EXPECT_NE(l.find(">EmergencyLand"), std::string::npos) << l;
      saw_emergency = true;
    }
  EXPECT_TRUE(saw_emergency);
  EXPECT_EQ(rig.trace.states.back(), "Terminate");
}

TEST(Coordinator, BatteryLowLandsWithASiteSearchAndNoSiteMeansEmergencyLand) {
  Rig rig;  // no site published, no LSD: the search cannot find one
  bool posted = false;
  rig.run(900 * kS, [&](TimeNs t) {
    if (!posted && rig.coordinator->current_state() == "Mission") {
      Event e;
      e.name = events::kBatteryLow;
      e.stamp = t;
      rig.coordinator->post_event(e);
      posted = true;
    }
  });
  ASSERT_TRUE(rig.coordinator->finished());
  const auto& log = rig.trace.log;
  ASSERT_GE(log.size(), 3U);
  EXPECT_EQ(log[log.size() - 3], "Mission>BatteryLow>Land");
  EXPECT_EQ(log[log.size() - 2], "Land>LandingSiteSearchFailed>EmergencyLand");
  EXPECT_EQ(log.back(), "EmergencyLand>Success>Terminate");
}

TEST(Coordinator, SearchFindsASiteThenLandsAtTheMostConfident) {
  Rig rig;
  bool posted = false;
  rig.run(900 * kS, [&](TimeNs t) {
    if (!posted && rig.coordinator->current_state() == "Land") {
      // A site shows up while the pattern is flown.
      if (rig.vehicle.telemetry().estimate.p_W.z() < 8.5) {
        lsd::LandingSite a;
        a.id = 1;
        a.position = {5.0, 5.0, 0.0};
        a.confidence = 0.4;
        lsd::LandingSite b;
        b.id = 2;
        b.position = {15.0, 10.0, 0.0};
        b.confidence = 0.95;
        rig.coordinator->blackboard().set("landing_sites", std::vector<lsd::LandingSite>{a, b});
        posted = true;
      }
    }
    (void)t;
  });
  ASSERT_TRUE(posted);
  ASSERT_TRUE(rig.coordinator->finished());
  EXPECT_EQ(rig.trace.log.back(), "Land>Success>Terminate");
  EXPECT_NEAR(rig.vehicle.telemetry().estimate.p_W.x(), 15.0, 0.6);
  EXPECT_NEAR(rig.vehicle.telemetry().estimate.p_W.y(), 10.0, 0.6);
}

TEST(Coordinator, RefusedArmingFailsThePreChecks) {
  // PreChecks' rotor spin-up test arms first: a vehicle that will not arm never takes off.
  Rig rig;
  rig.vehicle.set_refuse_arm(true);
  rig.run(120 * kS);
  ASSERT_TRUE(rig.coordinator->finished());
  EXPECT_EQ(rig.trace.log.back(), "PreChecks>Failure>Terminate");
}

TEST(Coordinator, RefusedArmingAbortsTheTakeoffAndTerminates) {
  // Arming passes the spin-up test, then is refused once Takeoff asks for it.
  Rig rig;
  rig.run(120 * kS, [&](TimeNs) {
    if (rig.coordinator->current_state() == "Takeoff") rig.vehicle.set_refuse_arm(true);
  });
  ASSERT_TRUE(rig.coordinator->finished());
  EXPECT_EQ(rig.trace.log.back(), "Takeoff>TakeoffAborted>Terminate");
}

TEST(Coordinator, TakeoffTimeoutComesFromSpeedAndDistance) {
  // Climb limited to 0.2 m/s: 5 m take 25 s, beyond the computed 2 * 5 / 1 + 5 = 15 s.
  testing::FakeVehicleConfig slow;
  slow.max_speed_up = 0.2;
  FakeConnector vehicle(slow);
  ParameterServer params = Coordinator::default_parameters(kConfig);
  params.set("autonomy.lsd.enabled", false);
  Coordinator c(kConfig, vehicle, params, make_plan());
  Trace trace;
  c.set_observer(&trace);
  TimeNs takeoff_entered = -1;
  TimeNs takeoff_left = -1;
  for (TimeNs t = 0; t <= 200 * kS && !c.finished(); t += 10 * kMs) {
    vehicle.advance_to(t);
    c.step(t);
    if (takeoff_entered < 0 && c.current_state() == "Takeoff") takeoff_entered = t;
    if (takeoff_entered >= 0 && takeoff_left < 0 && c.current_state() != "Takeoff")
      takeoff_left = t;
  }
  ASSERT_GE(takeoff_left, 0);
  // The Timeout (15 s after arming) fired, the abort descended and landed: TakeoffAborted.
  EXPECT_EQ(trace.log.back(), "Takeoff>TakeoffAborted>Terminate");
  EXPECT_GT(takeoff_left - takeoff_entered, 15 * kS);
}

TEST(Coordinator, UnknownPostedEventIsReportedAndDropped) {
  Rig rig;
  struct Seen : CoordinatorObserver {
    void on_event(const Event& e, bool known) override {
      if (!known) unknown.push_back(e.name);
    }
    std::vector<std::string> unknown;
  } seen;
  rig.coordinator->set_observer(&seen);
  Event e;
  e.name = "NotAnEvent";
  rig.coordinator->post_event(e);
  rig.coordinator->step(0);
  ASSERT_EQ(seen.unknown.size(), 1U);
  EXPECT_EQ(seen.unknown[0], "NotAnEvent");
  for (const auto& r : rig.coordinator->transitions())
    EXPECT_NE(r.event_name, "NotAnEvent");
}

TEST(Coordinator, SameInputsSameTransitions) {
  auto run_once = [] {
    Rig rig;
    rig.publish_site({22.0, 18.0, 0.0});
    std::vector<std::string> seq;  // "time from->to on event", every transition
    rig.run(300 * kS);
    for (const auto& r : rig.coordinator->transitions()) {
      seq.push_back(std::to_string(r.time) + " " + std::string(r.from_name) + "->" +
                    std::string(r.to_name) + " on " + std::string(r.event_name));
    }
    return seq;
  };
  const auto first = run_once();
  ASSERT_GE(first.size(), 6U);  // the whole nominal chain, Idle to Terminate
  EXPECT_NE(first.back().find("->Terminate"), std::string::npos) << first.back();
  EXPECT_EQ(first, run_once());
}

}  // namespace
}  // namespace msh::autonomy
