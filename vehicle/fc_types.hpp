#pragma once
#include <cstdint>

#include <Eigen/Core>

namespace msh::vehicle {

/// Flight modes of the simulated flight controller, named as PX4 names them (mirrors the
/// autonomy's FlightMode one to one; the SimConnector maps between the two).
enum class FlightMode : std::uint8_t {
  kUnknown,
  kManual,
  kPosition,  // position hold (POSCTL with centred sticks)
  kOffboard,
  kAutoTakeoff,
  kAutoLand,
  kAutoLoiter,  // AUTO.LOITER / Hold
};

/// Why the flight controller refused a command (FlightController::last_reject_reason); the
/// SITL endpoint maps each to a MAV_RESULT by a table.
enum class RejectReason : std::uint8_t {
  kNone,
  kCrashed,           // the vehicle crashed: nothing is accepted any more
  kNoSetpointStream,  // OFFBOARD without a setpoint stream above the minimum rate
  kNoValidEstimate,   // the mode or arming needs a valid position estimate
  kLowConfidence,     // arming: the estimate's confidence is below the limit
  kBatteryLow,        // arming: battery invalid or below the arming charge
  kNotLanded,         // arming in the air
  kWrongMode,         // arming in a mode that cannot take off (AUTO.LAND, MANUAL)
  kModeNotAvailable,  // a mode this flight controller does not fly
  kInAir,             // disarming in the air
};

/// Landed state as PX4's land detector reports it (MAV_LANDED_STATE).
enum class LandedState : std::uint8_t { kUnknown, kOnGround, kTakingOff, kInAir, kLanding };

/// OFFBOARD setpoint (SET_POSITION_TARGET_LOCAL_NED, in ENU here).
struct Setpoint {
  enum class Type : std::uint8_t { kPosition, kVelocity, kPositionXyVelocityZ };
  Type type = Type::kPosition;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // [m]
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  // [m/s]
  double yaw = 0.0;                               // ENU heading, 0 = east, CCW [rad]
};

/// Name of a mode as PX4 prints it ("OFFBOARD", "AUTO.LAND", ...).
const char* mode_name(FlightMode mode);
/// Name of a landed state ("ON_GROUND", "IN_AIR", ...).
const char* landed_name(LandedState state);

}  // namespace msh::vehicle
