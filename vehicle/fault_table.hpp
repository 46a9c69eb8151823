#pragma once
#include <string>
#include <vector>

#include "engine/sim_time.hpp"

namespace msh::config {
class Node;
}

namespace msh::vehicle {

/// Component a fault applies to.
enum class FaultComponent : std::uint8_t { kRotor, kBattery, kEstimator, kLrf, kCamera };
/// Kind of failure (PX4 failure_injection_manager's vocabulary plus an offset bias).
enum class FaultType : std::uint8_t { kOff, kStuck, kDegraded, kNoisy, kDelayed, kOffset };

/// One scheduled fault. What `magnitude` means depends on (component, type):
///  - rotor off: the motor stops. stuck: speed frozen at onset. degraded: thrust (and torque)
///    lose `magnitude` (fraction 0..1). noisy: speed jitter, sigma = magnitude * speed.
///  - battery off: `magnitude` series cells lost (>= 1, rounded). degraded: capacity drops by
///    `magnitude` (fraction). stuck: voltage/SoC telemetry frozen. noisy: voltage telemetry
///    noise sigma = magnitude [V].
///  - estimator off: output invalid. stuck: output frozen. degraded: divergence, error grows
///    at `magnitude` [m/s]. noisy: extra position noise sigma = magnitude [m]. delayed: output
///    late by `magnitude` [s].
///  - lrf off: no readings. stuck: last reading repeated. degraded: dropout probability =
///    magnitude. noisy: extra noise sigma = magnitude [m]. offset: bias = magnitude [m].
///    delayed: reading late by `magnitude` [s].
///  - camera off: no frames. stuck: the last frame repeated. degraded: hole probability =
///    magnitude. noisy: depth noise multiplied by (1 + magnitude).
struct Fault {
  FaultComponent component = FaultComponent::kRotor;
  FaultType type = FaultType::kOff;
  int index = -1;  // rotor index; -1 = every instance
  engine::SimTime onset;
  engine::SimTime end = engine::SimTime::max();  // the fault clears at `end`
  double magnitude = 0.0;
};

/// Pure data: the faults of one trial. Models ask it what applies to them now; the table never
/// acts on anything itself.
class FaultTable {
 public:
  FaultTable() = default;
  /// Adds a fault; throws std::invalid_argument for a (component, type) no model implements,
  /// a magnitude out of range, or end <= onset.
  void add(const Fault& fault);
  /// The first fault of (component, type) active at `now` for instance `index`, or nullptr.
  [[nodiscard]] const Fault* active(FaultComponent component, FaultType type, int index,
                                    engine::SimTime now) const;
  /// True if any fault of the component is active at now.
  [[nodiscard]] bool any_active(FaultComponent component, int index, engine::SimTime now) const;
  [[nodiscard]] const std::vector<Fault>& faults() const { return faults_; }
  [[nodiscard]] bool empty() const { return faults_.empty(); }
  /// Whether a model implements (component, type).
  [[nodiscard]] static bool supported(FaultComponent component, FaultType type);
  /// Parses "rotor", "battery", "estimator", "lrf", "camera"; throws std::invalid_argument.
  static FaultComponent parse_component(const std::string& s);
  /// Parses "off", "stuck", "degraded", "noisy", "delayed", "offset"; throws std::invalid_argument.
  static FaultType parse_type(const std::string& s);
  [[nodiscard]] static const char* name(FaultComponent c);
  [[nodiscard]] static const char* name(FaultType t);

  /// Parses a YAML list of faults, e.g.
  ///   - {component: rotor, type: off, index: 2, onset: 30.0, magnitude: 0.0}
  ///   - {component: lrf, type: offset, onset: 12.5, end: 20.0, magnitude: 0.4}
  /// (onset / end in seconds of simulation time; index only for rotors; end optional).
  /// Bad input throws config::InputError "file:line:col: what"; unknown keys are errors.
  static FaultTable parse(const config::Node& list);

 private:
  std::vector<Fault> faults_;
};

}  // namespace msh::vehicle
