#pragma once
// Healthguard: turns telemetry into discrete health events for the Coordinator (paper,
// "Mission Autonomy": the Healthguard monitors battery, actuators and estimator confidence and
// notifies the Autonomy).
//
// Every monitor is the same small state machine over one scalar signal:
//
//   Nominal --(signal past `trip` at a sample)--> Pending
//   Pending --(still past `trip` for >= debounce_s)--> Tripped   [event emitted once, here]
//   Pending --(back inside `trip`)--> Nominal                    [a rejected transient]
//   Tripped --(past `clear` (hysteresis) for >= recover_s)--> Nominal  [re-armed]
//
// so a spike shorter than the debounce never fires, noise around `trip` cannot chatter (the
// monitor only re-arms after recovering past `clear`), and each real crossing gives exactly
// one event carrying the measurement at emission. Debounce and recovery are measured on the
// caller's clock (`now`), sample to sample; the condition start is the first sample at which
// the signal was past `trip` (the detection latency is emission time minus that).
//
// Monitors (parameter prefix `healthguard.<key>`, event):
//   battery.energy_margin    usable energy less what a landing-site search and landing
//                            need, below [Wh] (EnergyModel; in the air)   BatteryLow
//   battery.soc_low          SoC below trip; only without an energy model (a fixed level
//                            is the fallback, disabled by default)   BatteryLow
//   battery.soc_critical     SoC below trip                  BatteryCritical
//   battery.soc_emergency    SoC below trip                  EmergencyBattery
//   battery.voltage          pack voltage under load below   BatteryCritical (sag backstop
//                                                             for a wrong SoC estimate)
//   battery.current          discharge current above         BatteryCritical (drain beyond
//                                                             the pack's rating)
//   battery.soc_deficit      SoC below what the charge drawn says, above   BatteryLow (a pack
//                            that lost capacity; see below)
//   estimator.sigma          position_sigma above            StateEstimatorFailure
//   estimator.confidence     confidence below (invalid = 0)  StateEstimatorFailure
//   estimator.innovation     normalised innovation above     StateEstimatorFailure
//   actuator.speed_error     worst rotor shortfall (cmd-meas)/max(|cmd|, min_command) above,
//                            low-passed over actuator.error_time_constant, rotors within 2 %
//                            of the fastest excused (a shared voltage ceiling, not a
//                            failure), not judged on the ground or below actuator.min_agl
//                                                              ActuatorFailure
//   actuator.asymmetry       worst rotor's lagged command above the mean of the others,
//                            relative, in the air (see below)  ActuatorFailure
//   link.heartbeat_age       heartbeat age above (disconnected = +inf age)  LinkLost
//   altimeter.residual       see below                       AltimeterInconsistent
//   altimeter.map_residual   |z - agl - h_map| above, h_map the terrain height the landing-site
//                            map holds where the range finder's beam met the ground (under a
//                            tilted vehicle that is beside it: RangeReading::ground_offset_W;
//                            set_map_ground; the camera saw that ground a few seconds earlier
//                            in the same estimated frame)
//                                                            AltimeterInconsistent
//   ground.clearance         range-finder AGL below, in flight (see below)
//                                                            AltimeterInconsistent
//
// Ground clearance. The range finder's tilt-corrected height above ground, judged only while
// the vehicle flies where it means to stay above the ground: in the air (land detector), out of
// PX4's AUTO.LAND, and armed by a climb above `ground.arm_agl` since the last ground contact
// (Takeoff's first metres are not judged). A descent that carries the vehicle below arm_agl
// (vertical speed below -`ground.descent_rate`: Land's and EmergencyLand's descents, the
// takeoff abort) disarms it until the next climb above arm_agl: there the ground comes close
// on purpose. Flight into rising ground (level or climbing) keeps it armed, and the event fires
// once the AGL has stayed below trip for the debounce. The reaction is AltimeterInconsistent:
// the paper's FSM has no ground-proximity event, and this one already means "the height above
// ground is not what the flight expects" with the reaction wanted here (Takeoff and Mission go
// to Land; Land and EmergencyLand, which descend to the ground anyway, ignore it). The detail's
// monitor=ground.clearance tells it from the altimeter monitors.
//
// Rotor asymmetry. A rotor that lost thrust (damaged blade, weak motor) still reaches the speed
// it is commanded, so speed_error cannot see it; the attitude controller instead commands it
// faster than the others to balance the moments (a thrust loss m needs about 1/sqrt(1-m) the
// speed: +8 % for m = 0.15). With c_i each rotor's command through a first-order low-pass of
// `actuator.asymmetry_time_constant` (manoeuvres and gusts average out), the signal is
//     a = max_i (c_i - mean_{j != i, j ~ i} c_j) / max(mean_{j != i, j ~ i} c_j, min_command),
// where j ~ i are the rotors of i's spin direction (`actuator.asymmetry_alternating_spin`:
// even / odd index; yaw is commanded by speeding one direction up against the other, and the
// MSH hexacopter's heading changes demand it for many seconds),
// evaluated after `actuator.asymmetry_settle_s` airborne (liftoff corrections are not a fault)
// with at least 4 rotors; on the ground (idle, spool-up, touchdown) the filter is reset.
//
// SoC deficit. A pack that loses capacity in flight (a failing cell group, a connector) keeps
// the charge already drawn, so its true SoC drops at once and then falls faster than the
// charge drawn says. The fuel gauge does not know the loss; only its voltage correction under
// load pulls its SoC down. With (s0, q0) the gauge's SoC and consumed charge at the first usable
// sample, q the consumed charge now and C the gauge's full-charge capacity, the signal is
//     deficit = (s0 - (q - q0) / C) - soc,
// how far the reported SoC has fallen below pure coulomb counting from the start. A healthy
// pack keeps it within the gauge's own error (its voltage gain error moves the voltage-implied
// SoC by a few per cent on the flat middle of the Li-ion curve); a lost capacity f at SoC s
// opens it by (1 - s) f / (1 - f) at once and by f / (1 - f) of every charge drawn after. C is
// the telemetry's full-charge capacity, else `battery.capacity_ah` (PX4's BAT1_CAPACITY);
// without either, or without a consumed count, the monitor has no input.
//
// Altimeter consistency. With z the estimate's height (ENU, above the takeoff point) and agl
// the laser range finder's height above the ground below, d = z - agl is the terrain
// elevation under the vehicle relative to the takeoff point. Terrain varies, so d itself is
// not checked: over a sliding window of `altimeter.window_s`, d may change by at most
// `altimeter.max_slope` x the horizontal distance flown in the window (terrain can rise no
// faster than its steepest slope). The residual
//     r = |d(now) - d(now - W)| - max_slope * |p_xy(now) - p_xy(now - W)|
// is the monitored signal. A range-finder fault (dropout, stuck value) or a vertical estimate
// drift faster than trip/window_s while hovering shows up as r > trip; flying over a cliff
// steeper than max_slope would too (set max_slope for the terrain). The takeoff offset
// cancels in the difference. History is a fixed ring of kAltimeterSlots samples spaced
// window_s / kAltimeterSlots apart (no allocation); invalid LRF / estimate samples, or AGL
// below `altimeter.min_agl` (range finder minimum range, also on the ground), restart it.
//
// Samples whose input is invalid (battery.valid false, no rotors, invalid range) leave a
// monitor's state as it is (they neither advance nor cancel a debounce).
//
// No heap allocation per step unless an event is emitted (the Event strings).
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "autonomy/connector.hpp"
#include "autonomy/event.hpp"
#include "autonomy/healthguard/energy_model.hpp"
#include "autonomy/params.hpp"
#include "config/limits.hpp"

namespace msh::autonomy {

/// The Healthguard's monitors, in the order they are evaluated (and events emitted) each step.
enum class MonitorId : std::uint8_t {
  kBatteryEnergyMargin,
  kBatterySocLow,
  kBatterySocCritical,
  kBatterySocEmergency,
  kBatteryVoltage,
  kBatteryCurrent,
  kBatterySocDeficit,
  kEstimatorSigma,
  kEstimatorConfidence,
  kEstimatorInnovation,
  kActuatorSpeedError,
  kActuatorAsymmetry,
  kLinkHeartbeatAge,
  kAltimeterResidual,
  kAltimeterMapResidual,
  kGroundClearance,
};
inline constexpr std::size_t kMonitorCount = 16;

/// Where a monitor is in its Nominal -> Pending -> Tripped -> (recovering) -> Nominal cycle.
enum class MonitorPhase : std::uint8_t { kDisabled, kNominal, kPending, kTripped, kRecovering };

/// Name of a phase ("disabled", "nominal", "pending", "tripped", "recovering").
[[nodiscard]] const char* monitor_phase_name(MonitorPhase phase);

/// Thresholds of one monitor (parameters `healthguard.<key>.{enabled,trip,clear,debounce_s,
/// recover_s}`).
struct MonitorConfig {
  bool enabled = true;
  double trip = 0.0;        // the condition is "signal past trip" (below or above, per monitor)
  double clear = 0.0;       // re-arm only once the signal is back past clear (hysteresis)
  double debounce_s = 0.0;  // condition must hold this long before the event [s]
  double recover_s = 0.0;   // recovery must hold this long before re-arming [s]
};

/// All Healthguard settings; normally built from a ParameterServer.
struct HealthguardConfig {
  std::array<MonitorConfig, kMonitorCount> monitors{};
  double actuator_min_command = 50.0;  // floor of |cmd| in the relative speed error [rad/s]
  // Motor response the error is measured against: the measured speed is compared with the
  // command passed through a first-order lag of this time constant (0: the raw command), so a
  // healthy motor that is still spinning up is not an actuator failure [s].
  double actuator_time_constant = 0.0;
  // Low-pass of each rotor's signed relative speed error before the shortfall is judged [s]:
  // 10 telemetry samples at 20 Hz, so a command that changed between samples averages out.
  double actuator_error_time_constant = 0.5;
  // Below this range-finder height (and on the ground) rotor speeds are not judged: the gear's
  // contact saturates the attitude loop before touchdown is detected [m].
  double actuator_min_agl = 1.0;
  double asymmetry_time_constant = 2.0;  // low-pass of the rotor commands for asymmetry [s]
  double asymmetry_settle_s = 3.0;       // airborne this long before asymmetry counts [s]
  // Rotors alternate spin direction by index (the MSH hexacopter preset): each rotor is compared
  // with the others of its spin group, so a sustained yaw demand (CW vs CCW) is not a fault.
  bool asymmetry_alternating_spin = true;
  double altimeter_window_s = 2.0;   // residual window W [s]
  double altimeter_max_slope = 1.0;  // steepest terrain slope expected, tan(angle) [-]
  double altimeter_min_agl = 0.5;    // LRF readings below this are not used [m]
  // Full-charge capacity the SoC deficit counts against when the telemetry reports none
  // (PX4's BAT1_CAPACITY) [Ah]; 0: unknown.
  double battery_capacity_ah = 0.0;
  EnergyConfig energy;  // healthguard.energy.*: the energy margin's model
  // Ground clearance is judged once the range finder has read above this since the last ground
  // contact: the guard's 6 m clear level, so a takeoff is judged from where its climb could
  // first come back down to the trip [m].
  double ground_arm_agl = 6.0;
  // A descent below arm_agl faster than this is a landing, not flight into terrain: below the
  // slowest commanded descent (Descend's 0.7 m/s, PX4's MPC_LAND_SPEED default) and well above
  // the vertical speed of level flight over rough ground [m/s].
  double ground_descent_rate = 0.3;

  /// The defaults (the same values declare_parameters declares).
  [[nodiscard]] static HealthguardConfig defaults();
  /// Declares every `healthguard.*` parameter with its default, range and description.
  static void declare_parameters(ParameterServer* params);
  /// Reads the configuration (declare_parameters must have run). Throws std::invalid_argument
  /// naming the parameters and where they were set when a `clear` is on the wrong side of its
  /// `trip`.
  [[nodiscard]] static HealthguardConfig from_params(const ParameterServer& params);
};

/// Per-monitor state, for the trace and the reports.
struct MonitorStatus {
  MonitorId id = MonitorId::kBatterySocLow;
  const char* key = "";    // parameter key, e.g. "battery.soc_low"
  const char* event = "";  // event name it emits, e.g. events::kBatteryLow
  MonitorPhase phase = MonitorPhase::kNominal;
  double value = 0.0;            // latest signal value
  bool input_valid = false;      // whether the latest sample was usable
  TimeNs condition_since = -1;   // first sample of the current Pending/Tripped episode [ns]
  TimeNs recovering_since = -1;  // first sample of the current recovery [ns]
  TimeNs last_emitted = -1;      // time of the latest event [ns]
  std::uint32_t events = 0;      // events emitted so far
  std::uint32_t transients_rejected = 0;  // conditions that cleared before the debounce
};

/// One emitted event, kept for detection-latency analysis.
struct Detection {
  MonitorId monitor = MonitorId::kBatterySocLow;
  const char* event = "";
  TimeNs condition_since = 0;  // first sample at which the condition held [ns]
  TimeNs emitted = 0;          // when the event was emitted [ns]
  double first_value = 0.0;    // signal at condition_since
  double measurement = 0.0;    // signal at emission (Event::measurement)
};

/// The Healthguard: feed it telemetry at each step, collect the events.
class Healthguard {
 public:
  /// Number of altimeter history slots (window_s / kAltimeterSlots apart).
  static constexpr std::size_t kAltimeterSlots = 16;

  /// A Healthguard with the given thresholds (all monitors Nominal).
  explicit Healthguard(const HealthguardConfig& config = HealthguardConfig::defaults());

  /// Evaluates all monitors on `tm` at time `now` and appends any events to `out` (not
  /// cleared). Event::source is kHealthguard, stamp is `now`, measurement is the signal at
  /// emission, detail is "monitor=<key> value=<v> trip=<t> since_ns=<t0> latency_ns=<dt>".
  /// `now` must not decrease.
  void step(TimeNs now, const VehicleTelemetry& tm, std::vector<Event>* out);
  /// Terrain height under the vehicle from the landing-site map for the next step(), or nullopt
  /// (no map there): the reference of altimeter.map_residual.
  void set_map_ground(std::optional<double> ground_z) { map_ground_z_ = ground_z; }

  /// Current state of every monitor, indexed by MonitorId.
  [[nodiscard]] std::span<const MonitorStatus> status() const { return status_; }
  /// State of one monitor.
  [[nodiscard]] const MonitorStatus& status(MonitorId id) const {
    return status_[static_cast<std::size_t>(id)];
  }
  /// Every event emitted so far, in order.
  [[nodiscard]] const std::vector<Detection>& detections() const { return detections_; }
  /// The configuration in use.
  [[nodiscard]] const HealthguardConfig& config() const { return config_; }
  /// The energy model the energy margin uses (also the PreChecks' energy check's).
  [[nodiscard]] const EnergyModel& energy_model() const { return energy_; }
  /// The measured electrical power, low-passed (0 before the first airborne sample) [W].
  [[nodiscard]] double measured_power_w() const { return power_w_; }

  /// Back to the initial state (all monitors Nominal, counters and history cleared).
  void reset();

 private:
  struct AltSample {
    TimeNs t = 0;
    double d = 0.0;  // z - agl [m]
    double x = 0.0;  // [m]
    double y = 0.0;  // [m]
  };

  void update(MonitorId id, TimeNs now, bool valid, double value, std::vector<Event>* out);
  [[nodiscard]] double altimeter_residual(TimeNs now, const VehicleTelemetry& tm, bool* valid);
  [[nodiscard]] double rotor_asymmetry(const VehicleTelemetry& tm, double dt, bool* valid);
  [[nodiscard]] double soc_deficit(const BatteryStatus& b, bool* valid);
  void step_battery(TimeNs now, const VehicleTelemetry& tm, std::vector<Event>* out);
  [[nodiscard]] double energy_margin(TimeNs now, const VehicleTelemetry& tm, bool* valid);
  void step_estimator(TimeNs now, const PoseEstimate& est, std::vector<Event>* out);
  void step_actuators(TimeNs now, const VehicleTelemetry& tm, std::vector<Event>* out);
  void step_ground(TimeNs now, const VehicleTelemetry& tm, std::vector<Event>* out);

  HealthguardConfig config_;
  EnergyModel energy_;
  double power_w_ = 0.0;  // measured power, low-passed [W]
  TimeNs last_power_ = 0;
  bool have_power_ = false;
  std::array<MonitorStatus, kMonitorCount> status_{};
  std::array<double, kMonitorCount> first_value_{};
  std::vector<Detection> detections_;
  std::array<AltSample, kAltimeterSlots> alt_ring_{};
  std::size_t alt_count_ = 0;                                // samples stored (<= kAltimeterSlots)
  std::size_t alt_head_ = 0;                                 // index of the newest sample
  std::array<double, config::kMaxRotors> expected_speed_{};  // lagged commands [rad/s]
  std::array<double, config::kMaxRotors> speed_error_{};     // low-passed relative errors [-]
  std::array<double, config::kMaxRotors> smoothed_command_{};  // for asymmetry [rad/s]
  bool have_smoothed_ = false;
  std::optional<double> map_ground_z_;
  double airborne_s_ = 0.0;  // time in the air since the last ground contact [s]
  TimeNs last_actuator_ = 0;
  bool have_actuator_ = false;
  bool seen_estimate_ = false;       // a valid estimate has arrived at least once
  bool have_soc_reference_ = false;  // (soc_reference_, consumed_reference_) set
  double soc_reference_ = 0.0;       // gauge SoC at the first usable sample [0..1]
  double consumed_reference_ = 0.0;  // consumed charge then [Ah]
  bool seen_link_ = false;           // the link has been up at least once
  bool ground_armed_ = false;        // ground clearance judged (climbed above arm_agl)
};

}  // namespace msh::autonomy
