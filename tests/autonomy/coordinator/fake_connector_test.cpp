// The scripted FakeConnector behaves like PX4 where the mission nodes rely on it.
#include "autonomy/testing/fake_connector.hpp"

#include <gtest/gtest.h>

namespace msh::autonomy::testing {
namespace {

constexpr TimeNs kS = 1'000'000'000;

TEST(FakeConnector, OffboardNeedsASetpointStreamAndArmingNeedsTheGround) {
  FakeConnector c;
  c.request_mode(FlightMode::kOffboard);
  EXPECT_EQ(c.telemetry().mode, FlightMode::kPosition);  // no stream yet
  Setpoint sp;
  sp.type = Setpoint::Type::kPositionXyVelocityZ;
  sp.v_W.z() = 1.0;
  c.send_setpoint(sp);
  c.request_mode(FlightMode::kOffboard);
  EXPECT_EQ(c.telemetry().mode, FlightMode::kOffboard);
  c.arm();
  EXPECT_TRUE(c.telemetry().armed);
  c.advance(3 * kS);
  EXPECT_NEAR(c.telemetry().estimate.p_W.z(), 3.0, 1e-6);  // 1 m/s for 3 s
  EXPECT_EQ(c.telemetry().landed, LandedState::kInAir);
  c.disarm();
  EXPECT_TRUE(c.telemetry().armed);  // refused in the air
}

TEST(FakeConnector, PositionSetpointsAreFollowedWithinTheSpeedLimit) {
  FakeVehicleConfig cfg;
  cfg.max_speed_h = 2.0;
  FakeConnector c(cfg);
  c.mutable_telemetry().estimate.p_W.z() = 5.0;
  Setpoint sp;
  sp.p_W = {100.0, 0.0, 5.0};
  c.send_setpoint(sp);
  c.request_mode(FlightMode::kOffboard);
  c.mutable_telemetry().armed = true;
  c.advance(10 * kS);
  EXPECT_NEAR(c.telemetry().estimate.p_W.x(), 20.0, 1e-6);  // capped at 2 m/s
}

TEST(FakeConnector, AutoLandDescendsLandsAndDisarms) {
  FakeConnector c;
  c.mutable_telemetry().estimate.p_W = {3.0, 4.0, 1.4};
  c.mutable_telemetry().armed = true;
  c.mutable_telemetry().landed = LandedState::kInAir;
  c.request_mode(FlightMode::kAutoLand);
  c.advance(1 * kS);
  EXPECT_NEAR(c.telemetry().estimate.p_W.z(), 0.7, 1e-6);  // 0.7 m/s (MPC_LAND_SPEED)
  EXPECT_EQ(c.telemetry().landed, LandedState::kLanding);
  c.advance(2 * kS);
  EXPECT_EQ(c.telemetry().landed, LandedState::kOnGround);
  EXPECT_TRUE(c.telemetry().armed);
  c.advance(2 * kS);
  EXPECT_FALSE(c.telemetry().armed);  // auto-disarm after 2 s on the ground
  EXPECT_DOUBLE_EQ(c.telemetry().estimate.p_W.x(), 3.0);
}

TEST(FakeConnector, ScriptedActionsRunAtTheirTime) {
  FakeConnector c;
  c.at(2 * kS, [](FakeConnector& f) { f.mutable_telemetry().battery.state_of_charge = 0.1; });
  c.advance(1 * kS);
  EXPECT_DOUBLE_EQ(c.telemetry().battery.state_of_charge, 1.0);
  c.advance(1 * kS);
  EXPECT_DOUBLE_EQ(c.telemetry().battery.state_of_charge, 0.1);
  c.set_refuse_arm(true);
  c.arm();
  EXPECT_FALSE(c.telemetry().armed);
  ASSERT_EQ(c.command_log().size(), 1U);
  EXPECT_EQ(c.command_log()[0], "arm");
}

}  // namespace
}  // namespace msh::autonomy::testing
