// TerrainHold (autonomy/nodes/flight_nodes.hpp): the altitude setpoint of terrain-referenced
// flight from the range finder alone (no landing-site map).
#include "autonomy/nodes/flight_nodes.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace msh::autonomy::nodes {
namespace {

constexpr TimeNs kTick = 50'000'000;  // the 20 Hz BT tick [ns]

/// In flight at height z (estimate frame) with the range finder reading `agl` (invalid if < 0).
VehicleTelemetry at(double z, double agl) {
  VehicleTelemetry tm;
  tm.estimate.valid = true;
  tm.estimate.p_W = {0.0, 0.0, z};
  tm.range.valid = agl >= 0.0;
  tm.range.agl = agl;
  tm.range.distance = agl;
  return tm;
}

TEST(TerrainHold, RisingGroundRaisesTheSetpointAtOnce) {
  TerrainHold h;
  h.start(12.0, 0);
  EXPECT_DOUBLE_EQ(h.setpoint_z(at(12.0, 12.0), nullptr, {0, 0}, 0), 12.0);
  // The ground comes up 3 m under the vehicle (range 9 m at z 12): the setpoint is 15 m.
  EXPECT_DOUBLE_EQ(h.setpoint_z(at(12.0, 9.0), nullptr, {0, 0}, kTick), 15.0);
  EXPECT_TRUE(h.ground_seen());
  EXPECT_DOUBLE_EQ(*h.ground_z(), 3.0);
}

TEST(TerrainHold, FallingGroundIsFollowedWithItsTimeConstant) {
  TerrainHold h;
  h.start(12.0, 0);
  (void)h.setpoint_z(at(12.0, 12.0), nullptr, {0, 0}, 0);
  // The ground drops 4 m and stays there: after one time constant the setpoint has come down
  // by 1 - 1/e of it, never below the held height over the new ground.
  double sp = 0.0;
  TimeNs t = 0;
  const auto ticks = static_cast<int>(TerrainHold::kGroundFallTimeConstantS * 1e9 / kTick);
  for (int k = 1; k <= ticks; ++k) {
    t = k * kTick;
    sp = h.setpoint_z(at(12.0, 16.0), nullptr, {0, 0}, t);
  }
  EXPECT_NEAR(sp, 12.0 - 4.0 * (1.0 - std::exp(-1.0)), 1e-9);
  EXPECT_GT(sp, 8.0);
}

TEST(TerrainHold, WithoutAReadingItKeepsTheLastGroundThenClimbs) {
  TerrainHold h;
  h.start(10.0, 0);
  (void)h.setpoint_z(at(10.0, 10.0), nullptr, {0, 0}, 0);  // ground at 0
  // Out of range / invalid: the last ground is kept (no descent) ...
  EXPECT_DOUBLE_EQ(h.setpoint_z(at(10.0, -1.0), nullptr, {0, 0}, kTick), 10.0);
  EXPECT_FALSE(h.ground_seen());
  // ... and once blind for kGroundLostAfterS the setpoint climbs at kLostClimbRateMps, by at
  // most kLostClimbMarginM.
  double sp = 0.0;
  double prev = 10.0;
  for (int k = 2; k <= 200; ++k) {
    sp = h.setpoint_z(at(10.0, -1.0), nullptr, {0, 0}, k * kTick);
    EXPECT_GE(sp, prev);  // never down
    prev = sp;
  }
  EXPECT_DOUBLE_EQ(sp, 10.0 + TerrainHold::kLostClimbMarginM);
  // A reading again: the hold is back over the ground it sees.
  EXPECT_DOUBLE_EQ(h.setpoint_z(at(15.0, 14.0), nullptr, {0, 0}, 201 * kTick), 11.0);
}

TEST(TerrainHold, BlindFromTheStartItHoldsTheCurrentAltitude) {
  TerrainHold h;
  h.start(10.0, 0);
  EXPECT_DOUBLE_EQ(h.setpoint_z(at(17.0, -1.0), nullptr, {0, 0}, 0), 17.0);
}

}  // namespace
}  // namespace msh::autonomy::nodes
