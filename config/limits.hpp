#pragma once
// Sizes every module agrees on, the simulator and the flight software alike (std only).

namespace msh::config {

/// The most rotors a vehicle may have: vehicle presets are refused beyond it, and every rotor
/// array (motor model, flight controller mixer, telemetry, the Healthguard's actuator monitor,
/// the companion's ESC_STATUS reading) is this long. Eight covers an octocopter and a coaxial
/// octo-quad; MAVLink's ESC_STATUS carries four a message, so two messages.
inline constexpr int kMaxRotors = 8;

}  // namespace msh::config
