#pragma once
#include <cstdint>
#include <optional>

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

}  // namespace msh::mavlink
