#pragma once
#include <cstdint>
#include <optional>

#include "hardware/mavlink/enums.hpp"

namespace msh::mavlink {

/// PX4's custom flight modes (PX4-Autopilot src/modules/commander/px4_custom_mode.h):
/// HEARTBEAT.custom_mode = (main_mode << 16) | (sub_mode << 24); MAV_CMD_DO_SET_MODE takes
/// param1 = MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, param2 = main_mode, param3 = sub_mode.
struct Px4Mode {
  std::uint8_t main_mode = 0;
  std::uint8_t sub_mode = 0;

  /// Equal main and sub mode.
  friend constexpr bool operator==(const Px4Mode&, const Px4Mode&) = default;

  /// The HEARTBEAT.custom_mode word.
  [[nodiscard]] constexpr std::uint32_t custom_mode() const {
    return (static_cast<std::uint32_t>(main_mode) << 16U) |
           (static_cast<std::uint32_t>(sub_mode) << 24U);
  }
  /// Main and sub mode of a HEARTBEAT.custom_mode word.
  [[nodiscard]] static constexpr Px4Mode from_custom_mode(std::uint32_t custom_mode) {
    return Px4Mode{static_cast<std::uint8_t>((custom_mode >> 16U) & 0xFFU),
                   static_cast<std::uint8_t>((custom_mode >> 24U) & 0xFFU)};
  }
};

/// PX4_CUSTOM_MAIN_MODE values.
namespace px4_main_mode {
inline constexpr std::uint8_t kManual = 1;
inline constexpr std::uint8_t kAltctl = 2;
inline constexpr std::uint8_t kPosctl = 3;
inline constexpr std::uint8_t kAuto = 4;
inline constexpr std::uint8_t kAcro = 5;
inline constexpr std::uint8_t kOffboard = 6;
inline constexpr std::uint8_t kStabilized = 7;
}  // namespace px4_main_mode

/// PX4_CUSTOM_SUB_MODE_AUTO values (sub modes of main mode AUTO).
namespace px4_auto_sub_mode {
inline constexpr std::uint8_t kReady = 1;
inline constexpr std::uint8_t kTakeoff = 2;
inline constexpr std::uint8_t kLoiter = 3;
inline constexpr std::uint8_t kMission = 4;
inline constexpr std::uint8_t kRtl = 5;
inline constexpr std::uint8_t kLand = 6;
inline constexpr std::uint8_t kFollowTarget = 8;
inline constexpr std::uint8_t kPrecland = 9;
}  // namespace px4_auto_sub_mode

/// The PX4 modes msh commands or recognises.
namespace px4_mode {
inline constexpr Px4Mode kManual{px4_main_mode::kManual, 0};
inline constexpr Px4Mode kPosctl{px4_main_mode::kPosctl, 0};
inline constexpr Px4Mode kOffboard{px4_main_mode::kOffboard, 0};
inline constexpr Px4Mode kAutoTakeoff{px4_main_mode::kAuto, px4_auto_sub_mode::kTakeoff};
inline constexpr Px4Mode kAutoLoiter{px4_main_mode::kAuto, px4_auto_sub_mode::kLoiter};
inline constexpr Px4Mode kAutoLand{px4_main_mode::kAuto, px4_auto_sub_mode::kLand};
}  // namespace px4_mode

/// The PX4 mode of a flight-mode enum with the enumerators kManual, kPosition, kOffboard,
/// kAutoTakeoff, kAutoLand, kAutoLoiter and kUnknown (the autonomy's and the simulated flight
/// controller's FlightMode: one mapping for the companion and the SITL endpoint, without this
/// library depending on either); nullopt for kUnknown.
template <class FlightModeEnum>
[[nodiscard]] constexpr std::optional<Px4Mode> px4_mode_for(FlightModeEnum mode) {
  switch (mode) {
    case FlightModeEnum::kManual:
      return px4_mode::kManual;
    case FlightModeEnum::kPosition:
      return px4_mode::kPosctl;
    case FlightModeEnum::kOffboard:
      return px4_mode::kOffboard;
    case FlightModeEnum::kAutoTakeoff:
      return px4_mode::kAutoTakeoff;
    case FlightModeEnum::kAutoLand:
      return px4_mode::kAutoLand;
    case FlightModeEnum::kAutoLoiter:
      return px4_mode::kAutoLoiter;
    case FlightModeEnum::kUnknown:
      break;
  }
  return std::nullopt;
}

/// How a PX4 mode is decoded: as a command (DO_SET_MODE: only the modes msh flies, the rest
/// kUnknown, i.e. unsupported), or as a vehicle reports it (HEARTBEAT: PX4's other manual
/// modes ALTCTL, ACRO and STABILIZED are a pilot flying, kManual; PRECLAND is a landing,
/// kAutoLand).
enum class Px4Decode : std::uint8_t { kCommanded, kReported };

/// The flight-mode enum value of a PX4 mode: the inverse of px4_mode_for for the modes it
/// produces (flight_mode_from(*px4_mode_for(m)) == m), kUnknown for the rest (see Px4Decode).
template <class FlightModeEnum>
[[nodiscard]] constexpr FlightModeEnum flight_mode_from(Px4Mode mode, Px4Decode decode) {
  const bool reported = decode == Px4Decode::kReported;
  switch (mode.main_mode) {
    case px4_main_mode::kManual:
      return FlightModeEnum::kManual;
    case px4_main_mode::kAltctl:
    case px4_main_mode::kAcro:
    case px4_main_mode::kStabilized:
      return reported ? FlightModeEnum::kManual : FlightModeEnum::kUnknown;
    case px4_main_mode::kPosctl:
      return FlightModeEnum::kPosition;
    case px4_main_mode::kOffboard:
      return FlightModeEnum::kOffboard;
    case px4_main_mode::kAuto:
      switch (mode.sub_mode) {
        case px4_auto_sub_mode::kTakeoff:
          return FlightModeEnum::kAutoTakeoff;
        case px4_auto_sub_mode::kLoiter:
          return FlightModeEnum::kAutoLoiter;
        case px4_auto_sub_mode::kLand:
          return FlightModeEnum::kAutoLand;
        case px4_auto_sub_mode::kPrecland:
          return reported ? FlightModeEnum::kAutoLand : FlightModeEnum::kUnknown;
        default:
          return FlightModeEnum::kUnknown;
      }
    default:
      return FlightModeEnum::kUnknown;
  }
}

/// EXTENDED_SYS_STATE.landed_state (MAV_LANDED_STATE) of a landed-state enum with the
/// enumerators kUnknown, kOnGround, kTakingOff, kInAir, kLanding (the autonomy's and the
/// simulated flight controller's LandedState).
template <class LandedStateEnum>
[[nodiscard]] constexpr std::uint8_t mav_landed_state_of(LandedStateEnum s) {
  switch (s) {
    case LandedStateEnum::kOnGround:
      return mav_landed_state::kOnGround;
    case LandedStateEnum::kInAir:
      return mav_landed_state::kInAir;
    case LandedStateEnum::kTakingOff:
      return mav_landed_state::kTakeoff;
    case LandedStateEnum::kLanding:
      return mav_landed_state::kLanding;
    case LandedStateEnum::kUnknown:
      break;
  }
  return mav_landed_state::kUndefined;
}

/// The inverse of mav_landed_state_of; kUnknown for MAV_LANDED_STATE_UNDEFINED and values
/// MAVLink does not define.
template <class LandedStateEnum>
[[nodiscard]] constexpr LandedStateEnum landed_state_from(std::uint8_t mav_landed) {
  switch (mav_landed) {
    case mav_landed_state::kOnGround:
      return LandedStateEnum::kOnGround;
    case mav_landed_state::kInAir:
      return LandedStateEnum::kInAir;
    case mav_landed_state::kTakeoff:
      return LandedStateEnum::kTakingOff;
    case mav_landed_state::kLanding:
      return LandedStateEnum::kLanding;
    default:
      return LandedStateEnum::kUnknown;
  }
}

}  // namespace msh::mavlink
