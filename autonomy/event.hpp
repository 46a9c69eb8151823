#pragma once
#include <cstdint>
#include <string>

#include "autonomy/connector.hpp"

namespace msh::autonomy {

/// Who raised an event.
enum class EventSource : std::uint8_t {
  kBehaviorTree,        // internal: a state's BT finished (Success / Failure) or asked for it
  kHealthguard,         // external: a health monitor crossed a threshold
  kLandingSiteManager,  // external: LSD results (NoLandingSitesFound, LandingSiteCheckFailed)
  kLink,                // external: link to the flight controller
  kOperator,            // external: ground station / human
  kInjected,            // external: injected by a test or the simulator's campaign
};

/// An event routed by the Coordinator to the FSM. Names are the transition table's keys.
struct Event {
  std::string name;  // e.g. "BatteryLow"
  EventSource source = EventSource::kOperator;
  TimeNs stamp = 0;          // when it was raised, Connector clock [ns]
  double measurement = 0.0;  // the value that caused it (SoC, sigma, ...)
  std::string detail;        // human-readable context
};

/// Names of the events the shipped autonomy knows. The transition table may only use these
/// (plus any it declares itself); the verifier checks this.
namespace events {
inline constexpr const char* kSuccess = "Success";
inline constexpr const char* kFailure = "Failure";
inline constexpr const char* kBatteryLow = "BatteryLow";
inline constexpr const char* kBatteryCritical = "BatteryCritical";
inline constexpr const char* kEmergencyBattery = "EmergencyBattery";
inline constexpr const char* kStateEstimatorFailure = "StateEstimatorFailure";
inline constexpr const char* kActuatorFailure = "ActuatorFailure";
inline constexpr const char* kAltimeterInconsistent = "AltimeterInconsistent";
inline constexpr const char* kLinkLost = "LinkLost";
inline constexpr const char* kNoLandingSitesFound = "NoLandingSitesFound";
inline constexpr const char* kLandingSiteCheckFailed = "LandingSiteCheckFailed";
inline constexpr const char* kLandingSiteSearchFailed = "LandingSiteSearchFailed";
}  // namespace events

}  // namespace msh::autonomy
