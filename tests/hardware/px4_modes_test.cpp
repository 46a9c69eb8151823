// The one PX4 mode and landed-state codec (hardware/mavlink/px4_modes.hpp), both directions,
// as the companion's connector and the SITL endpoint use it.
#include "hardware/mavlink/px4_modes.hpp"

#include <gtest/gtest.h>

#include "autonomy/connector.hpp"

namespace msh::mavlink {
namespace {

using autonomy::FlightMode;
using autonomy::LandedState;

constexpr FlightMode kFlown[] = {FlightMode::kManual,   FlightMode::kPosition,
                                 FlightMode::kOffboard, FlightMode::kAutoTakeoff,
                                 FlightMode::kAutoLand, FlightMode::kAutoLoiter};

TEST(Px4Modes, EveryFlownModeRoundTripsEitherWay) {
  for (const FlightMode m : kFlown) {
    const auto px4 = px4_mode_for(m);
    ASSERT_TRUE(px4.has_value());
    EXPECT_EQ(flight_mode_from<FlightMode>(*px4, Px4Decode::kCommanded), m);
    EXPECT_EQ(flight_mode_from<FlightMode>(*px4, Px4Decode::kReported), m);
    EXPECT_EQ(flight_mode_from<FlightMode>(Px4Mode::from_custom_mode(px4->custom_mode()),
                                           Px4Decode::kReported),
              m);
  }
  EXPECT_FALSE(px4_mode_for(FlightMode::kUnknown).has_value());
}

TEST(Px4Modes, CustomModeWordsAsPx4Writes) {
  // px4_custom_mode.h: custom_mode = main << 16 | sub << 24.
  EXPECT_EQ(px4_mode::kOffboard.custom_mode(), 0x00060000U);
  EXPECT_EQ(px4_mode::kPosctl.custom_mode(), 0x00030000U);
  EXPECT_EQ(px4_mode::kAutoLand.custom_mode(), 0x06040000U);
  EXPECT_EQ(px4_mode::kAutoLoiter.custom_mode(), 0x03040000U);
  EXPECT_EQ(px4_mode::kAutoTakeoff.custom_mode(), 0x02040000U);
}

TEST(Px4Modes, WhatAVehicleReportsIsMoreThanWhatItMayBeCommanded) {
  const Px4Mode precland = Px4Mode::from_custom_mode(0x09040000U);
  const Px4Mode altctl{px4_main_mode::kAltctl, 0};
  const Px4Mode mission = Px4Mode::from_custom_mode(0x04040000U);
  EXPECT_EQ(flight_mode_from<FlightMode>(precland, Px4Decode::kReported), FlightMode::kAutoLand);
  EXPECT_EQ(flight_mode_from<FlightMode>(altctl, Px4Decode::kReported), FlightMode::kManual);
  EXPECT_EQ(flight_mode_from<FlightMode>(precland, Px4Decode::kCommanded), FlightMode::kUnknown);
  EXPECT_EQ(flight_mode_from<FlightMode>(altctl, Px4Decode::kCommanded), FlightMode::kUnknown);
  EXPECT_EQ(flight_mode_from<FlightMode>(mission, Px4Decode::kReported), FlightMode::kUnknown);
  EXPECT_EQ(flight_mode_from<FlightMode>(Px4Mode{0, 0}, Px4Decode::kReported),
            FlightMode::kUnknown);
}

TEST(Px4Modes, LandedStateRoundTripsAndUnknownValuesAreUnknown) {
  for (const LandedState s : {LandedState::kOnGround, LandedState::kTakingOff, LandedState::kInAir,
                              LandedState::kLanding}) {
    EXPECT_EQ(landed_state_from<LandedState>(mav_landed_state_of(s)), s);
  }
  EXPECT_EQ(mav_landed_state_of(LandedState::kUnknown), mav_landed_state::kUndefined);
  EXPECT_EQ(mav_landed_state_of(LandedState::kInAir), 2);  // MAV_LANDED_STATE_IN_AIR
  EXPECT_EQ(landed_state_from<LandedState>(0), LandedState::kUnknown);
  EXPECT_EQ(landed_state_from<LandedState>(5), LandedState::kUnknown);  // undefined in MAVLink
  EXPECT_EQ(landed_state_from<LandedState>(255), LandedState::kUnknown);
}

}  // namespace
}  // namespace msh::mavlink
