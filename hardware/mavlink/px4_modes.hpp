#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <utility>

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

/// The flight modes msh flies and their PX4 modes, for a flight-mode enum with the enumerators
/// kManual, kPosition, kOffboard, kAutoTakeoff, kAutoLand, kAutoLoiter and kUnknown (the
/// autonomy's and the simulated flight controller's FlightMode: one mapping for the companion
/// and the SITL endpoint, without this library depending on either). px4_mode_for and
/// flight_mode_from both read it.
template <class FlightModeEnum>
inline constexpr std::array<std::pair<FlightModeEnum, Px4Mode>, 6> kPx4Modes = {{
    {FlightModeEnum::kManual, px4_mode::kManual},
    {FlightModeEnum::kPosition, px4_mode::kPosctl},
    {FlightModeEnum::kOffboard, px4_mode::kOffboard},
    {FlightModeEnum::kAutoTakeoff, px4_mode::kAutoTakeoff},
    {FlightModeEnum::kAutoLand, px4_mode::kAutoLand},
    {FlightModeEnum::kAutoLoiter, px4_mode::kAutoLoiter},
}};

/// The PX4 mode of a flight mode (kPx4Modes); nullopt for kUnknown.
template <class FlightModeEnum>
[[nodiscard]] constexpr std::optional<Px4Mode> px4_mode_for(FlightModeEnum mode) {
  for (const auto& [m, px4] : kPx4Modes<FlightModeEnum>) {
    if (m == mode) return px4;
  }
  return std::nullopt;
}

/// How a PX4 mode is decoded: as a command (DO_SET_MODE: only the modes msh flies, the rest
/// kUnknown, i.e. unsupported), or as a vehicle reports it (HEARTBEAT: PX4's other manual
/// modes ALTCTL, ACRO and STABILIZED are a pilot flying, kManual; PRECLAND is a landing,
/// kAutoLand).
enum class Px4Decode : std::uint8_t { kCommanded, kReported };

/// The flight-mode enum value of a PX4 mode: the inverse of px4_mode_for for the modes it
/// produces (flight_mode_from(*px4_mode_for(m)) == m; the sub mode counts in main mode AUTO
/// only), kUnknown for the rest (see Px4Decode).
template <class FlightModeEnum>
[[nodiscard]] constexpr FlightModeEnum flight_mode_from(Px4Mode mode, Px4Decode decode) {
  const bool is_auto = mode.main_mode == px4_main_mode::kAuto;
  for (const auto& [m, px4] : kPx4Modes<FlightModeEnum>) {
    if (px4.main_mode == mode.main_mode && (!is_auto || px4.sub_mode == mode.sub_mode)) return m;
  }
  if (decode == Px4Decode::kReported) {
    switch (mode.main_mode) {
      case px4_main_mode::kAltctl:
      case px4_main_mode::kAcro:
      case px4_main_mode::kStabilized:
        return FlightModeEnum::kManual;
      case px4_main_mode::kAuto:
        if (mode.sub_mode == px4_auto_sub_mode::kPrecland) return FlightModeEnum::kAutoLand;
        break;
      default:
        break;
    }
  }
  return FlightModeEnum::kUnknown;
}

/// The landed states and their EXTENDED_SYS_STATE.landed_state (MAV_LANDED_STATE), for a
/// landed-state enum with the enumerators kUnknown, kOnGround, kTakingOff, kInAir, kLanding
/// (the autonomy's and the simulated flight controller's LandedState). mav_landed_state_of and
/// landed_state_from both read it.
template <class LandedStateEnum>
inline constexpr std::array<std::pair<LandedStateEnum, std::uint8_t>, 4> kMavLandedStates = {{
    {LandedStateEnum::kOnGround, mav_landed_state::kOnGround},
    {LandedStateEnum::kInAir, mav_landed_state::kInAir},
    {LandedStateEnum::kTakingOff, mav_landed_state::kTakeoff},
    {LandedStateEnum::kLanding, mav_landed_state::kLanding},
}};

/// MAV_LANDED_STATE of a landed state (kMavLandedStates); UNDEFINED for kUnknown.
template <class LandedStateEnum>
[[nodiscard]] constexpr std::uint8_t mav_landed_state_of(LandedStateEnum s) {
  for (const auto& [state, mav] : kMavLandedStates<LandedStateEnum>) {
    if (state == s) return mav;
  }
  return mav_landed_state::kUndefined;
}

/// The inverse of mav_landed_state_of; kUnknown for MAV_LANDED_STATE_UNDEFINED and values
/// MAVLink does not define.
template <class LandedStateEnum>
[[nodiscard]] constexpr LandedStateEnum landed_state_from(std::uint8_t mav_landed) {
  for (const auto& [state, mav] : kMavLandedStates<LandedStateEnum>) {
    if (mav == mav_landed) return state;
  }
  return LandedStateEnum::kUnknown;
}

}  // namespace msh::mavlink
