#include <cmath>

#include <gtest/gtest.h>

#include "sim_helpers.hpp"

namespace msh::vehicle {
namespace {

using engine::SimTime;
using testing::config;
using testing::Flyer;
using testing::preset;

TEST(FlightController, OffboardNeedsASetpointStream) {
  Flyer f(config(preset("ingenuity")));
  f.run(0.5);
  EXPECT_FALSE(f.sim->fc().request_mode(FlightMode::kOffboard));
  EXPECT_EQ(f.sim->fc().last_reject_reason(), RejectReason::kNoSetpointStream);
  EXPECT_NE(f.sim->fc().last_rejection().find("setpoint stream"), std::string::npos);
  f.sim->fc().send_setpoint(f.sp);
  f.run(0.1);
  EXPECT_FALSE(f.sim->fc().request_mode(FlightMode::kOffboard));  // one setpoint is no stream
  // 1 Hz is below PX4's 2 Hz minimum.
  for (int i = 0; i < 3; ++i) {
    f.sim->fc().send_setpoint(f.sp);
    f.run(1.0);
  }
  EXPECT_FALSE(f.sim->fc().request_mode(FlightMode::kOffboard));
  f.streaming = true;  // 20 Hz
  f.run(0.3);
  EXPECT_TRUE(f.sim->fc().request_mode(FlightMode::kOffboard));
  EXPECT_EQ(f.sim->fc().mode(), FlightMode::kOffboard);
}

TEST(FlightController, ArmingChecks) {
  {
    auto c = config(preset("ingenuity"));
    c.faults.add({FaultComponent::kEstimator, FaultType::kOff, -1, SimTime(), SimTime::max(), 0.0});
    Flyer f(c);
    f.run(0.5);
    EXPECT_FALSE(f.sim->fc().arm());
    EXPECT_EQ(f.sim->fc().last_reject_reason(), RejectReason::kNoValidEstimate);
    EXPECT_NE(f.sim->fc().last_rejection().find("estimate"), std::string::npos);
  }
  {
    Flyer f(config(preset("ingenuity", "battery: {initial_soc: 0.1}")));
    f.run(0.5);
    EXPECT_FALSE(f.sim->fc().arm());
    EXPECT_EQ(f.sim->fc().last_reject_reason(), RejectReason::kBatteryLow);
    EXPECT_NE(f.sim->fc().last_rejection().find("battery"), std::string::npos);
  }
  {
    Flyer f(config(preset("ingenuity")));
    f.run(0.5);
    ASSERT_TRUE(f.sim->fc().request_mode(FlightMode::kAutoLand));
    EXPECT_FALSE(f.sim->fc().arm());
    ASSERT_TRUE(f.sim->fc().request_mode(FlightMode::kPosition));
    EXPECT_TRUE(f.sim->fc().arm());
    EXPECT_TRUE(f.sim->fc().armed());
    f.run(1.0);  // POSCTL on the ground: stays down, rotors at idle
    EXPECT_EQ(f.sim->fc().landed_state(), LandedState::kOnGround);
    EXPECT_TRUE(f.sim->contact().in_contact);
  }
}

TEST(FlightController, OffboardLossHoldsThenLands) {
  auto c = config(preset("msh_hexacopter"));
  engine::Trace trace(true);
  Flyer f(c);
  f.sim->set_trace(&trace);
  ASSERT_TRUE(f.takeoff_offboard(f.sim->truth().p_W + Eigen::Vector3d(2.0, 0, 10.0)));
  f.run(15.0);
  const Eigen::Vector3d p_loss = f.sim->truth().p_W;
  f.streaming = false;
  const double t_loss = f.sim->now().seconds();
  f.run(0.9);
  EXPECT_EQ(f.sim->fc().mode(), FlightMode::kOffboard);  // COM_OF_LOSS_T = 1 s not yet over
  f.run(0.3);
  EXPECT_EQ(f.sim->fc().mode(), FlightMode::kPosition);
  EXPECT_TRUE(f.sim->fc().status().offboard_signal_lost);
  f.run(3.0);
  EXPECT_LT((f.sim->truth().p_W - p_loss).norm(), 0.3);  // holding
  f.run(2.0);
  EXPECT_EQ(f.sim->fc().mode(), FlightMode::kAutoLand);
  f.run(25.0);
  EXPECT_FALSE(f.sim->contact().crashed);
  EXPECT_EQ(f.sim->contact().touchdowns, 1);
  EXPECT_FALSE(f.sim->fc().armed());  // auto-disarmed after landing
  bool saw_failsafe = false;
  for (const auto& r : trace.records()) {
    if (r.name == "failsafe" && r.detail == "offboard_loss") {
      saw_failsafe = true;
      EXPECT_NEAR(r.t.seconds() - t_loss, 1.0, 0.05);
    }
  }
  EXPECT_TRUE(saw_failsafe);
}

TEST(FlightController, AutoLandTouchesDownGentlyAndDisarms) {
  Flyer f(config(preset("ingenuity")));
  ASSERT_TRUE(f.takeoff_offboard(f.sim->truth().p_W + Eigen::Vector3d(0, 0, 6.0)));
  f.run(12.0);
  ASSERT_TRUE(f.sim->fc().request_mode(FlightMode::kAutoLand));
  double vz_mid = 0.0;
  double t_landed = -1.0;
  double t = 0.0;
  f.run(20.0, [&] {
    t += 0.0025;
    if (std::fabs(t - 5.0) < 1e-9) vz_mid = f.sim->truth().v_W.z();
    if (t_landed < 0.0 && f.sim->fc().land_detector().landed()) t_landed = t;
  });
  EXPECT_NEAR(vz_mid, -0.7, 0.1);  // MPC_LAND_SPEED
  const auto& c = f.sim->contact();
  EXPECT_FALSE(c.crashed);
  EXPECT_EQ(c.touchdowns, 1);
  EXPECT_LT(-c.touchdown_v_W.z(), 0.9);
  EXPECT_LT(c.touchdown_tilt, 0.05);
  EXPECT_GT(t_landed, 0.0);
  EXPECT_FALSE(f.sim->fc().armed());
  EXPECT_EQ(f.sim->fc().landed_state(), LandedState::kOnGround);
}

TEST(FlightController, AutoTakeoffThenLoiter) {
  Flyer f(config(preset("ingenuity")));
  f.run(0.5);
  const double z0 = f.sim->estimate().p_W.z();
  ASSERT_TRUE(f.sim->fc().request_mode(FlightMode::kAutoTakeoff));
  ASSERT_TRUE(f.sim->fc().arm());
  f.run(1.0);
  EXPECT_EQ(f.sim->fc().landed_state(), LandedState::kTakingOff);
  f.run(9.0);
  EXPECT_EQ(f.sim->fc().mode(), FlightMode::kAutoLoiter);
  EXPECT_NEAR(f.sim->estimate().p_W.z() - z0, 2.5, 0.25);  // MIS_TAKEOFF_ALT
}

TEST(FlightController, VelocityAndMixedSetpoints) {
  Flyer f(config(preset("msh_hexacopter")));
  ASSERT_TRUE(f.takeoff_offboard(f.sim->truth().p_W + Eigen::Vector3d(0, 0, 8.0)));
  f.run(12.0);
  f.sp.type = Setpoint::Type::kVelocity;
  f.sp.v_W = Eigen::Vector3d(1.5, -0.5, 0.0);
  f.run(8.0);
  EXPECT_NEAR(f.sim->truth().v_W.x(), 1.5, 0.1);
  EXPECT_NEAR(f.sim->truth().v_W.y(), -0.5, 0.1);
  EXPECT_NEAR(f.sim->truth().v_W.z(), 0.0, 0.1);
  f.sp.type = Setpoint::Type::kPositionXyVelocityZ;
  f.sp.p_W = f.sim->estimate().p_W;
  f.sp.v_W = Eigen::Vector3d(0, 0, 0.5);
  f.run(8.0);
  EXPECT_NEAR(f.sim->truth().v_W.z(), 0.5, 0.05);
  EXPECT_LT(f.sim->truth().v_W.head<2>().norm(), 0.1);
  // Yaw setpoint.
  f.sp.type = Setpoint::Type::kPosition;
  f.sp.p_W = f.sim->estimate().p_W;
  f.sp.yaw = 1.0;
  f.run(10.0);
  const Eigen::Matrix3d r = f.sim->truth().q_WB.toRotationMatrix();
  EXPECT_NEAR(std::atan2(r(1, 0), r(0, 0)), 1.0, 0.03);
}

TEST(Crash, FreeFallImpactIsACrash) {
  auto c = config(preset("msh_hexacopter"));
  c.start_on_ground = false;
  c.start_p_W = Eigen::Vector3d(0, 0, 10.0);
  Flyer f(c);
  f.run(4.0);
  EXPECT_TRUE(f.sim->contact().crashed);
  EXPECT_EQ(f.sim->contact().crash_reason, "impact_speed");
  EXPECT_GT(-f.sim->contact().touchdown_v_W.z(), 7.0);  // sqrt(2 g 9.5) = 8.4 m/s
  EXPECT_FALSE(f.sim->fc().arm());
}

TEST(Crash, TiltedTouchdownIsACrash) {
  // Dropped from 10 cm: a gentle 0.9 m/s contact, but 0.5 rad of tilt (> 0.35 limit).
  auto c = config(preset("ingenuity"));
  c.start_on_ground = false;
  c.start_roll = 0.5;
  c.start_p_W = Eigen::Vector3d(0, 0, 0.2 * std::cos(0.5) + 0.25 * std::sin(0.5) + 0.03 + 0.1);
  Flyer f(c);
  f.run(1.0);
  EXPECT_TRUE(f.sim->contact().crashed);
  EXPECT_EQ(f.sim->contact().crash_reason, "touchdown_tilt");
  EXPECT_LT(-f.sim->contact().touchdown_v_W.z(), 1.5);
  EXPECT_NEAR(f.sim->contact().touchdown_tilt, 0.5, 0.01);
}

TEST(Crash, LevelSlowTouchdownIsNot) {
  auto c = config(preset("ingenuity"));
  c.start_on_ground = false;
  c.start_p_W = Eigen::Vector3d(0, 0, 0.2 + 0.03 + 0.1);
  Flyer f(c);
  f.run(1.0);
  EXPECT_FALSE(f.sim->contact().crashed);
  EXPECT_EQ(f.sim->contact().touchdowns, 1);
}

}  // namespace
}  // namespace msh::vehicle
