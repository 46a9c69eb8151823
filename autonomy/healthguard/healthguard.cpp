#include "autonomy/healthguard/healthguard.hpp"
#include "config/limits.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace msh::autonomy {

namespace {

constexpr double kNsPerS = 1e9;

/// Static description of one monitor: key, event, direction, default thresholds, range.
struct MonitorDef {
  MonitorId id;
  const char* key;
  const char* event;
  bool above;  // condition is "signal > trip" (else "signal < trip")
  MonitorConfig defaults;
  double min;  // range of trip/clear
  double max;
  const char* what;  // signal description for the docs
};

// Defaults. Thresholds are engineering defaults for an MSH-class vehicle, not physical
// constants; each vehicle/scenario sets its own through the ParameterServer.
//  - Energy margin 0 Wh for 2 s (clear 10 Wh, ~10 s of hover): BatteryLow as soon as what is
//    left above BatteryCritical's level no longer covers a search and a landing with their
//    reserve (PX4's remaining-flight-time RTL, COM_FLTT_LOW_ACT, with the return leg replaced
//    by the Land state); the 2 s debounce rides out the measured power's manoeuvre peaks.
//  - SoC levels 30 / 15 / 7 %: land with margin / land now / land here; clear 5 points above.
//    The fixed 30 % only stands in for the energy margin when no energy model is configured.
//  - Pack voltage: Ingenuity's pack is six Li-ion cells in series (Balaram et al., "Mars
//    Helicopter Technology Demonstrator", AIAA 2018-0023); 3.3 V per cell under load, i.e.
//    19.8 V, keeps a margin above the 2.5 V discharge cut-off of Sony 18650 Li-ion cells
//    (Sony US18650VTC4 datasheet). Debounced 2 s because manoeuvres sag the pack briefly.
//  - Current 40 A: above the pack's continuous rating a landing is due; 2 s debounce.
//  - SoC deficit 7 points for 5 s: above the healthy packs' largest deficit (3.8 points in
//    paper-health, 5 in 40 synthetic flights of the gauge: its voltage gain error on the flat
//    middle of the curve), below what a 30 % capacity loss opens (9 points after a fifth of
//    the charge, on top of the jump).
//  - Estimator: 2 m 1-sigma position, confidence 0.3, 5-sigma normalised innovation.
//  - Actuator: 20 % relative speed shortfall for 0.3 s (a failing or stuck rotor); 7 %
//    command asymmetry within a spin group for 2 s over a 2 s low-pass: a thrust loss of 13 %
//    needs +7 % speed (T ~ w^2), while a healthy hexacopter in steady flight or wind commands
//    the rotors of one spin direction alike (5 % seen in nominal trials, from manoeuvres).
//  - Link: 3 s = three missed HEARTBEATs at MAVLink's nominal 1 Hz rate (MAVLink heartbeat
//    protocol, mavlink.io/en/services/heartbeat.html).
//  - Altimeter residual 2 m over a 2 s window; against the map's ground 2 m for 1 s (the map's
//    coarse cells are 0.8 m wide: rocks and slopes inside one move the spot reading by
//    decimetres, a range-finder offset by metres).
//  - Ground clearance 4 m for 0.3 s, clear at 6 m: at 5 m/s into a 14 % grade (8 deg) the
//    ground closes 0.7 m/s, and Land's reaction (fly to the closest site at the current height,
//    then AUTO.LAND) needs a few seconds of it: triggered at 3 m it touched the slope still
//    moving (crash, tests/scenarios/data/slope-home.yaml), at 4 m it landed safely; the
//    shipped 8 m searches keep 4 m for terrain above home. No event in the 200 nominal trials
//    at 4 or 5 m. EmergencyLand's 3 m search height is reached by a descent, which disarms the
//    monitor (healthguard.hpp).
constexpr std::array<MonitorDef, kMonitorCount> kDefs = {{
    {MonitorId::kBatteryEnergyMargin,
     "battery.energy_margin",
     events::kBatteryLow,
     false,
     {true, 0.0, 10.0, 2.0, 10.0},
     -1.0e6,
     1.0e6,
     "usable energy less a landing-site search and landing's [Wh]"},
    {MonitorId::kBatterySocLow,
     "battery.soc_low",
     events::kBatteryLow,
     false,
     {true, 0.30, 0.35, 1.0, 2.0},
     0.0,
     1.0,
     "battery state of charge [0..1]"},
    {MonitorId::kBatterySocCritical,
     "battery.soc_critical",
     events::kBatteryCritical,
     false,
     {true, 0.15, 0.20, 1.0, 2.0},
     0.0,
     1.0,
     "battery state of charge [0..1]"},
    {MonitorId::kBatterySocEmergency,
     "battery.soc_emergency",
     events::kEmergencyBattery,
     false,
     {true, 0.07, 0.10, 0.5, 2.0},
     0.0,
     1.0,
     "battery state of charge [0..1]"},
    {MonitorId::kBatteryVoltage,
     "battery.voltage",
     events::kBatteryCritical,
     false,
     {true, 19.8, 20.4, 2.0, 2.0},
     0.0,
     1000.0,
     "pack voltage under load [V]"},
    {MonitorId::kBatteryCurrent,
     "battery.current",
     events::kBatteryCritical,
     true,
     {true, 40.0, 35.0, 2.0, 2.0},
     0.0,
     10000.0,
     "discharge current [A]"},
    {MonitorId::kBatterySocDeficit,
     "battery.soc_deficit",
     events::kBatteryLow,
     true,
     {true, 0.07, 0.04, 5.0, 10.0},
     0.0,
     1.0,
     "SoC below coulomb counting from the first sample [0..1]"},
    {MonitorId::kEstimatorSigma,
     "estimator.sigma",
     events::kStateEstimatorFailure,
     true,
     {true, 2.0, 1.0, 0.5, 2.0},
     0.0,
     1000.0,
     "1-sigma horizontal position uncertainty [m]"},
    {MonitorId::kEstimatorConfidence,
     "estimator.confidence",
     events::kStateEstimatorFailure,
     false,
     {true, 0.3, 0.5, 0.5, 2.0},
     0.0,
     1.0,
     "estimator confidence [0..1], invalid = 0"},
    {MonitorId::kEstimatorInnovation,
     "estimator.innovation",
     events::kStateEstimatorFailure,
     true,
     {true, 5.0, 3.0, 0.5, 2.0},
     0.0,
     1000.0,
     "normalised innovation [-]"},
    {MonitorId::kActuatorSpeedError,
     "actuator.speed_error",
     events::kActuatorFailure,
     true,
     {true, 0.20, 0.10, 0.3, 1.0},
     0.0,
     100.0,
     "worst rotor relative speed error [-]"},
    {MonitorId::kActuatorAsymmetry,
     "actuator.asymmetry",
     events::kActuatorFailure,
     true,
     {true, 0.07, 0.04, 2.0, 2.0},
     0.0,
     100.0,
     "worst rotor's smoothed command above its spin group's mean [-]"},
    {MonitorId::kLinkHeartbeatAge,
     "link.heartbeat_age",
     events::kLinkLost,
     true,
     {true, 3.0, 1.0, 0.0, 1.0},
     0.0,
     3600.0,
     "heartbeat age [s], disconnected = inf"},
    {MonitorId::kAltimeterResidual,
     "altimeter.residual",
     events::kAltimeterInconsistent,
     true,
     {true, 2.0, 1.0, 0.5, 2.0},
     0.0,
     1000.0,
     "altimeter residual [m] (see healthguard.hpp)"},
    {MonitorId::kAltimeterMapResidual,
     "altimeter.map_residual",
     events::kAltimeterInconsistent,
     true,
     {true, 2.0, 1.0, 1.0, 2.0},
     0.0,
     1000.0,
     "|height - range-finder AGL - map ground| [m]"},
    {MonitorId::kGroundClearance,
     "ground.clearance",
     events::kAltimeterInconsistent,
     false,
     {true, 4.0, 6.0, 0.3, 2.0},
     0.0,
     1000.0,
     "range-finder height above ground in flight [m] (see healthguard.hpp)"},
}};

// kDefs is indexed by MonitorId.
constexpr bool defs_in_id_order() {
  for (std::size_t i = 0; i < kDefs.size(); ++i)
    if (static_cast<std::size_t>(kDefs[i].id) != i) return false;
  return true;
}
static_assert(defs_in_id_order(), "kDefs must list the monitors in MonitorId order");

std::string fmt(double v) {
  char buf[32];
  auto [p, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  return {buf, ec == std::errc() ? p : buf};
}

std::string prefix(const MonitorDef& d) {
  return std::string("healthguard.") + d.key;
}

/// The ground-clearance settings besides the monitor's own (healthguard.ground.*).
void declare_ground_parameters(const HealthguardConfig& c, ParameterServer* params) {
  params->declare("healthguard.ground.arm_agl", c.ground_arm_agl, 0.0, 1000.0,
                  "ground clearance is judged after a climb above this height [m]");
  params->declare("healthguard.ground.descent_rate", c.ground_descent_rate, 0.0, 100.0,
                  "a descent below arm_agl faster than this disarms the ground clearance [m/s]");
}

void read_ground_parameters(const ParameterServer& params, HealthguardConfig* c) {
  c->ground_arm_agl = params.get<double>("healthguard.ground.arm_agl");
  c->ground_descent_rate = params.get<double>("healthguard.ground.descent_rate");
}

}  // namespace

const char* monitor_phase_name(MonitorPhase phase) {
  switch (phase) {
    case MonitorPhase::kDisabled:
      return "disabled";
    case MonitorPhase::kNominal:
      return "nominal";
    case MonitorPhase::kPending:
      return "pending";
    case MonitorPhase::kTripped:
      return "tripped";
    case MonitorPhase::kRecovering:
      return "recovering";
  }
  return "?";
}

HealthguardConfig HealthguardConfig::defaults() {
  HealthguardConfig c;
  for (const auto& d : kDefs)
    c.monitors[static_cast<std::size_t>(d.id)] = d.defaults;
  return c;
}

void HealthguardConfig::declare_parameters(ParameterServer* params) {
  const HealthguardConfig c = defaults();
  for (const auto& d : kDefs) {
    const std::string p = prefix(d);
    const std::string dir = d.above ? "above" : "below";
    params->declare(p + ".enabled", d.defaults.enabled,
                    std::string("monitor ") + d.what + " -> " + d.event);
    params->declare(p + ".trip", d.defaults.trip, d.min, d.max,
                    std::string("condition: ") + d.what + " " + dir + " this -> " + d.event);
    params->declare(p + ".clear", d.defaults.clear, d.min, d.max,
                    "re-arm only once the signal is back " +
                        std::string(d.above ? "below" : "above") + " this (hysteresis)");
    params->declare(p + ".debounce_s", d.defaults.debounce_s, 0.0, 3600.0,
                    "condition must persist this long before the event [s]");
    params->declare(p + ".recover_s", d.defaults.recover_s, 0.0, 3600.0,
                    "recovery must persist this long before re-arming [s]");
  }
  params->declare("healthguard.battery.capacity_ah", c.battery_capacity_ah, 0.0, 1.0e5,
                  "full-charge capacity the SoC deficit counts against when the telemetry "
                  "reports none (PX4's BAT1_CAPACITY), 0 = unknown [Ah]");
  EnergyConfig::declare_parameters(params);
  params->declare("healthguard.actuator.min_command", c.actuator_min_command, 0.001, 1.0e5,
                  "floor of |commanded| in the relative rotor speed error [rad/s]");
  params->declare("healthguard.actuator.time_constant", c.actuator_time_constant, 0.0, 10.0,
                  "first-order motor lag the measured rotor speed is compared against [s]");
  params->declare(
      "healthguard.actuator.error_time_constant", c.actuator_error_time_constant, 0.0, 10.0,
      "low-pass of each rotor's relative speed error before it is judged (0: none) [s]");
  params->declare("healthguard.actuator.min_agl", c.actuator_min_agl, 0.0, 1000.0,
                  "rotor speeds are not judged with the range finder below this height [m]");
  params->declare("healthguard.actuator.asymmetry_time_constant", c.asymmetry_time_constant, 0.0,
                  60.0, "low-pass of the rotor commands the asymmetry is computed on [s]");
  params->declare("healthguard.actuator.asymmetry_alternating_spin", c.asymmetry_alternating_spin,
                  "rotors alternate spin direction by index: compare each with its spin group");
  params->declare("healthguard.actuator.asymmetry_settle_s", c.asymmetry_settle_s, 0.0, 600.0,
                  "time airborne before the rotor asymmetry is judged [s]");
  params->declare("healthguard.altimeter.window_s", c.altimeter_window_s, 0.01, 600.0,
                  "altimeter residual window [s]");
  params->declare("healthguard.altimeter.max_slope", c.altimeter_max_slope, 0.0, 100.0,
                  "steepest terrain slope expected, tan(angle) [-]");
  params->declare("healthguard.altimeter.min_agl", c.altimeter_min_agl, 0.0, 1000.0,
                  "range finder readings below this height are not used [m]");
  declare_ground_parameters(c, params);
}

HealthguardConfig HealthguardConfig::from_params(const ParameterServer& params) {
  HealthguardConfig c;
  for (const auto& d : kDefs) {
    const std::string p = prefix(d);
    MonitorConfig& m = c.monitors[static_cast<std::size_t>(d.id)];
    m.enabled = params.get<bool>(p + ".enabled");
    m.trip = params.get<double>(p + ".trip");
    m.clear = params.get<double>(p + ".clear");
    m.debounce_s = params.get<double>(p + ".debounce_s");
    m.recover_s = params.get<double>(p + ".recover_s");
    const bool wrong_side = d.above ? (m.clear > m.trip) : (m.clear < m.trip);
    if (wrong_side) {
      throw std::invalid_argument(params.origin(p + ".clear") + ": parameter '" + p + ".clear' (" +
                                  fmt(m.clear) + ") must be " + (d.above ? "<=" : ">=") + " '" + p +
                                  ".trip' (" + fmt(m.trip) + ", from " +
                                  params.origin(p + ".trip") + ")");
    }
  }
  c.battery_capacity_ah = params.get<double>("healthguard.battery.capacity_ah");
  c.energy = EnergyConfig::from_params(params);
  c.actuator_min_command = params.get<double>("healthguard.actuator.min_command");
  c.actuator_time_constant = params.get<double>("healthguard.actuator.time_constant");
  c.actuator_error_time_constant = params.get<double>("healthguard.actuator.error_time_constant");
  c.actuator_min_agl = params.get<double>("healthguard.actuator.min_agl");
  c.asymmetry_time_constant = params.get<double>("healthguard.actuator.asymmetry_time_constant");
  c.asymmetry_settle_s = params.get<double>("healthguard.actuator.asymmetry_settle_s");
  c.asymmetry_alternating_spin =
      params.get<bool>("healthguard.actuator.asymmetry_alternating_spin");
  c.altimeter_window_s = params.get<double>("healthguard.altimeter.window_s");
  c.altimeter_max_slope = params.get<double>("healthguard.altimeter.max_slope");
  c.altimeter_min_agl = params.get<double>("healthguard.altimeter.min_agl");
  read_ground_parameters(params, &c);
  return c;
}

Healthguard::Healthguard(const HealthguardConfig& config)
    : config_(config), energy_(config.energy) {
  for (const auto& d : kDefs) {
    const MonitorConfig& m = config_.monitors[static_cast<std::size_t>(d.id)];
    if (d.above ? (m.clear > m.trip) : (m.clear < m.trip)) {
      throw std::invalid_argument(std::string("healthguard.") + d.key +
                                  ": clear is on the wrong side of trip");
    }
  }
  detections_.reserve(64);
  reset();
}

void Healthguard::reset() {
  for (const auto& d : kDefs) {
    const auto i = static_cast<std::size_t>(d.id);
    MonitorStatus s;
    s.id = d.id;
    s.key = d.key;
    s.event = d.event;
    s.phase = config_.monitors[i].enabled ? MonitorPhase::kNominal : MonitorPhase::kDisabled;
    status_[i] = s;
    first_value_[i] = 0.0;
  }
  detections_.clear();
  expected_speed_.fill(0.0);
  speed_error_.fill(0.0);
  smoothed_command_.fill(0.0);
  have_smoothed_ = false;
  airborne_s_ = 0.0;
  have_actuator_ = false;
  seen_estimate_ = false;
  seen_link_ = false;
  have_soc_reference_ = false;
  power_w_ = 0.0;
  have_power_ = false;
  ground_armed_ = false;
  alt_count_ = 0;
  alt_head_ = 0;
}

void Healthguard::update(MonitorId id, TimeNs now, bool valid, double value,
                         std::vector<Event>* out) {
  const auto i = static_cast<std::size_t>(id);
  const MonitorDef& d = kDefs[i];
  const MonitorConfig& cfg = config_.monitors[i];
  MonitorStatus& s = status_[i];
  s.input_valid = valid;
  if (s.phase == MonitorPhase::kDisabled || !valid) return;
  s.value = value;
  const bool bad = d.above ? (value > cfg.trip) : (value < cfg.trip);
  const bool recovered = d.above ? (value < cfg.clear) : (value > cfg.clear);
  const auto debounce_ns = static_cast<TimeNs>(std::llround(cfg.debounce_s * kNsPerS));
  const auto recover_ns = static_cast<TimeNs>(std::llround(cfg.recover_s * kNsPerS));

  switch (s.phase) {
    case MonitorPhase::kNominal:
      if (!bad) break;
      s.phase = MonitorPhase::kPending;
      s.condition_since = now;
      first_value_[i] = value;
      [[fallthrough]];
    case MonitorPhase::kPending:
      if (!bad) {
        s.phase = MonitorPhase::kNominal;
        ++s.transients_rejected;
        break;
      }
      if (now - s.condition_since >= debounce_ns) {
        s.phase = MonitorPhase::kTripped;
        s.last_emitted = now;
        ++s.events;
        detections_.push_back({id, d.event, s.condition_since, now, first_value_[i], value});
        if (out != nullptr) {
          Event e;
          e.name = d.event;
          e.source = EventSource::kHealthguard;
          e.stamp = now;
          e.measurement = value;
          e.detail = std::string("monitor=") + d.key + " value=" + fmt(value) +
                     " trip=" + fmt(cfg.trip) + " since_ns=" + std::to_string(s.condition_since) +
                     " latency_ns=" + std::to_string(now - s.condition_since);
          out->push_back(std::move(e));
        }
      }
      break;
    case MonitorPhase::kTripped:
      if (!recovered) break;
      s.phase = MonitorPhase::kRecovering;
      s.recovering_since = now;
      [[fallthrough]];
    case MonitorPhase::kRecovering:
      if (!recovered) {
        s.phase = MonitorPhase::kTripped;
        break;
      }
      if (now - s.recovering_since >= recover_ns) {
        s.phase = MonitorPhase::kNominal;
        s.condition_since = -1;
      }
      break;
    case MonitorPhase::kDisabled:
      break;
  }
}

double Healthguard::altimeter_residual(TimeNs now, const VehicleTelemetry& tm, bool* valid) {
  *valid = false;
  if (!tm.estimate.valid || !tm.range.valid || !std::isfinite(tm.range.agl) ||
      tm.range.agl < config_.altimeter_min_agl) {
    alt_count_ = 0;  // the history must be contiguous
    return 0.0;
  }
  const AltSample cur{now, tm.estimate.p_W.z() - tm.range.agl, tm.estimate.p_W.x(),
                      tm.estimate.p_W.y()};
  const auto window_ns = static_cast<TimeNs>(std::llround(config_.altimeter_window_s * kNsPerS));
  const TimeNs slot_ns = std::max<TimeNs>(1, window_ns / static_cast<TimeNs>(kAltimeterSlots));
  if (alt_count_ == 0) {
    alt_ring_[0] = cur;
    alt_head_ = 0;
    alt_count_ = 1;
    return 0.0;
  }
  // Store a sample every slot_ns; the reference is the oldest stored sample, which is at most
  // window + one slot old.
  if (now - alt_ring_[alt_head_].t >= slot_ns) {
    alt_head_ = (alt_head_ + 1) % kAltimeterSlots;
    alt_ring_[alt_head_] = cur;
    alt_count_ = std::min(alt_count_ + 1, kAltimeterSlots);
  }
  const std::size_t oldest = (alt_head_ + kAltimeterSlots + 1 - alt_count_) % kAltimeterSlots;
  const AltSample& ref = alt_ring_[oldest];
  const double dxy = std::hypot(cur.x - ref.x, cur.y - ref.y);
  *valid = true;
  return std::abs(cur.d - ref.d) - config_.altimeter_max_slope * dxy;
}

double Healthguard::rotor_asymmetry(const VehicleTelemetry& tm, double dt, bool* valid) {
  *valid = false;
  const int n = std::clamp(tm.actuators.rotor_count, 0, config::kMaxRotors);
  if (n < 4 || tm.landed != LandedState::kInAir) {
    have_smoothed_ = false;
    airborne_s_ = 0.0;
    return 0.0;
  }
  airborne_s_ += dt;
  const double tau = config_.asymmetry_time_constant;
  const double alpha = (tau <= 0.0 || !have_smoothed_) ? 1.0 : 1.0 - std::exp(-dt / tau);
  // Group sums: one group, or two of alternating spin (even / odd index).
  const bool alternating = config_.asymmetry_alternating_spin && n % 2 == 0;
  std::array<double, 2> sum = {0.0, 0.0};
  for (int r = 0; r < n; ++r) {
    const auto ri = static_cast<std::size_t>(r);
    smoothed_command_[ri] += alpha * (tm.actuators.commanded[ri] - smoothed_command_[ri]);
    sum[alternating ? ri % 2 : 0] += smoothed_command_[ri];
  }
  have_smoothed_ = true;
  if (airborne_s_ < config_.asymmetry_settle_s) return 0.0;
  const int group_size = alternating ? n / 2 : n;
  double worst = 0.0;
  for (int r = 0; r < n; ++r) {
    const auto ri = static_cast<std::size_t>(r);
    const double c = smoothed_command_[ri];
    const double others = (sum[alternating ? ri % 2 : 0] - c) / static_cast<double>(group_size - 1);
    const double a = (c - others) / std::max(others, config_.actuator_min_command);
    if (std::isnan(a)) return std::numeric_limits<double>::infinity();
    worst = std::max(worst, a);
  }
  *valid = true;
  return worst;
}

double Healthguard::soc_deficit(const BatteryStatus& b, bool* valid) {
  const double capacity =
      std::isfinite(b.full_charge_ah) ? b.full_charge_ah : config_.battery_capacity_ah;
  *valid =
      b.valid && std::isfinite(b.state_of_charge) && std::isfinite(b.consumed_ah) && capacity > 0.0;
  if (!*valid) return 0.0;
  if (!have_soc_reference_) {
    have_soc_reference_ = true;
    soc_reference_ = b.state_of_charge;
    consumed_reference_ = b.consumed_ah;
  }
  return soc_reference_ - (b.consumed_ah - consumed_reference_) / capacity - b.state_of_charge;
}

double Healthguard::energy_margin(TimeNs now, const VehicleTelemetry& tm, bool* valid) {
  *valid = false;
  const BatteryStatus& b = tm.battery;
  if (!energy_.configured() || !b.valid) return 0.0;
  // Judged in the air only: on the ground PreChecks' CheckMissionEnergy decides, and a
  // landed vehicle has nothing left to land.
  if (tm.landed == LandedState::kOnGround) {
    have_power_ = false;
    return 0.0;
  }
  const double p = b.voltage * b.current;
  if (std::isfinite(p) && p > 0.0) {
    const double dt = have_power_ ? static_cast<double>(now - last_power_) / kNsPerS : 0.0;
    const double tau = config_.energy.power_time_constant_s;
    const double a = (!have_power_ || tau <= 0.0) ? 1.0 : 1.0 - std::exp(-dt / tau);
    power_w_ += a * (p - power_w_);
    last_power_ = now;
    have_power_ = true;
  }
  const EnergyEstimate e = energy_.estimate(0.0, true, power_w_, b, config_.battery_capacity_ah);
  if (!e.known) return 0.0;
  *valid = true;
  return e.available_wh - e.needed_wh;
}

void Healthguard::step_battery(TimeNs now, const VehicleTelemetry& tm, std::vector<Event>* out) {
  const BatteryStatus& b = tm.battery;
  const bool bat = b.valid;
  const double soc = b.state_of_charge;
  bool margin_valid = false;
  const double margin = energy_margin(now, tm, &margin_valid);
  update(MonitorId::kBatteryEnergyMargin, now, margin_valid, margin, out);
  // The fixed SoC level is BatteryLow's source only where no energy model can price a landing.
  const bool fixed_low = !energy_.configured();
  update(MonitorId::kBatterySocLow, now, fixed_low && bat && std::isfinite(soc), soc, out);
  update(MonitorId::kBatterySocCritical, now, bat && std::isfinite(soc), soc, out);
  update(MonitorId::kBatterySocEmergency, now, bat && std::isfinite(soc), soc, out);
  update(MonitorId::kBatteryVoltage, now, bat && std::isfinite(b.voltage), b.voltage, out);
  update(MonitorId::kBatteryCurrent, now, bat && std::isfinite(b.current), b.current, out);
  bool deficit_valid = false;
  const double deficit = soc_deficit(b, &deficit_valid);
  update(MonitorId::kBatterySocDeficit, now, deficit_valid, deficit, out);
}

void Healthguard::step_estimator(TimeNs now, const PoseEstimate& est, std::vector<Event>* out) {
  // An invalid estimate counts as zero confidence; sigma/innovation need a valid one.
  const double sigma = est.position_sigma;
  const double innov = est.innovation;
  update(MonitorId::kEstimatorSigma, now, est.valid && !std::isnan(sigma), sigma, out);
  const double conf = est.valid && std::isfinite(est.confidence) ? est.confidence : 0.0;
  // Before the first valid estimate (the estimator is still initialising, or its first message
  // has not arrived over the link) there is nothing to lose: judge confidence from then on.
  seen_estimate_ = seen_estimate_ || est.valid;
  update(MonitorId::kEstimatorConfidence, now, seen_estimate_, conf, out);
  update(MonitorId::kEstimatorInnovation, now, est.valid && !std::isnan(innov), innov, out);
}

void Healthguard::step_actuators(TimeNs now, const VehicleTelemetry& tm, std::vector<Event>* out) {
  // Worst relative speed error over the rotors, against the command passed through
  // the motor's first-order lag (exact discretisation, alpha = 1 - exp(-dt / tau)).
  const int n = std::clamp(tm.actuators.rotor_count, 0, config::kMaxRotors);
  const double dt = have_actuator_ ? static_cast<double>(now - last_actuator_) * 1e-9 : 0.0;
  const double tau = config_.actuator_time_constant;
  const double alpha = (tau <= 0.0 || !have_actuator_) ? 1.0 : 1.0 - std::exp(-dt / tau);
  last_actuator_ = now;
  have_actuator_ = true;
  // All rotors share one ceiling: the top speed the pack voltage allows. A rotor short of its
  // command while turning as fast as the fastest rotor is at that ceiling (a sagging pack, a
  // saturated manoeuvre), not failing; only a shortfall below it counts.
  double fastest = 0.0;
  for (int r = 0; r < n; ++r)
    fastest = std::max(fastest, tm.actuators.measured[static_cast<std::size_t>(r)]);
  constexpr double kCeilingBand = 0.02;  // within 2 % of the fastest rotor [-]
  // The error is averaged over actuator.error_time_constant before it is judged: the
  // telemetry samples a command the attitude loop changes many times between two samples, and
  // the lag filter above, fed with those samples, differs from what the motor really followed
  // by as much as the command moved; the difference averages out, a stopped motor does not.
  const double tau_e = config_.actuator_error_time_constant;
  const double beta = (tau_e <= 0.0 || dt <= 0.0) ? 1.0 : 1.0 - std::exp(-dt / tau_e);
  // On the ground, or with the range finder within actuator.min_agl of it, the gear's contact
  // drives the attitude loop into saturation before the land detector has said so: no rotor
  // is judged there (the spin-up test of PreChecks judges them before a takeoff).
  const bool near_ground = tm.landed == LandedState::kOnGround ||
                           (tm.range.valid && tm.range.agl < config_.actuator_min_agl);
  double worst = 0.0;
  for (int r = 0; r < n; ++r) {
    const auto ri = static_cast<std::size_t>(r);
    expected_speed_[ri] += alpha * (tm.actuators.commanded[ri] - expected_speed_[ri]);
    // Signed: a rotor turning faster than a falling command (spool-down at touchdown, a
    // commanded deceleration) offsets, down to -1, a sample that read it short.
    const double cmd = expected_speed_[ri];
    const bool at_ceiling = n > 1 && tm.actuators.measured[ri] >= (1.0 - kCeilingBand) * fastest;
    const double err =
        at_ceiling ? 0.0
                   : std::max(-1.0, (cmd - tm.actuators.measured[ri]) /
                                        std::max(std::abs(cmd), config_.actuator_min_command));
    speed_error_[ri] = near_ground ? 0.0 : speed_error_[ri] + beta * (err - speed_error_[ri]);
    // Only a shortfall counts: a rotor that cannot reach its (lagged) command is losing thrust.
    worst = std::isnan(speed_error_[ri]) ? std::numeric_limits<double>::infinity()
                                         : std::max(worst, speed_error_[ri]);
  }
  update(MonitorId::kActuatorSpeedError, now, n > 0, worst, out);
  bool asym_valid = false;
  const double asymmetry = rotor_asymmetry(tm, dt, &asym_valid);
  update(MonitorId::kActuatorAsymmetry, now, asym_valid, asymmetry, out);
}

void Healthguard::step_ground(TimeNs now, const VehicleTelemetry& tm, std::vector<Event>* out) {
  const RangeReading& r = tm.range;
  const bool reading = r.valid && std::isfinite(r.agl);
  // Disarmed on the ground (or not known to be in the air: re-armed by a climb) and by a
  // descent below arm_agl (a landing); armed by a climb above it.
  const bool in_air = tm.landed == LandedState::kInAir;
  const bool above_arm = reading && r.agl > config_.ground_arm_agl;
  const bool descending =
      reading && tm.estimate.valid && tm.estimate.v_W.z() < -config_.ground_descent_rate;
  if (!in_air || above_arm || descending) ground_armed_ = in_air && above_arm;
  const bool judged = ground_armed_ && reading && tm.landed == LandedState::kInAir &&
                      tm.mode != FlightMode::kAutoLand;
  // A debounce under way when judging stops (a landing began) is dropped, not resumed later.
  MonitorStatus& s = status_[static_cast<std::size_t>(MonitorId::kGroundClearance)];
  if (!judged && s.phase == MonitorPhase::kPending) s.phase = MonitorPhase::kNominal;
  update(MonitorId::kGroundClearance, now, judged, judged ? r.agl : 0.0, out);
}

void Healthguard::step(TimeNs now, const VehicleTelemetry& tm, std::vector<Event>* out) {
  step_battery(now, tm, out);
  step_estimator(now, tm.estimate, out);
  step_actuators(now, tm, out);

  // Link.
  const double age =
      tm.link.connected ? tm.link.heartbeat_age : std::numeric_limits<double>::infinity();
  // Likewise the link is only judged once it has been up (the first heartbeat).
  seen_link_ = seen_link_ || tm.link.connected;
  update(MonitorId::kLinkHeartbeatAge, now, seen_link_ && !std::isnan(age), age, out);

  // Altimeter consistency.
  bool alt_valid = false;
  const double residual = altimeter_residual(now, tm, &alt_valid);
  update(MonitorId::kAltimeterResidual, now, alt_valid, residual, out);

  // Altimeter against the landing-site map's ground where the range finder's beam met it.
  const bool map_valid = map_ground_z_.has_value() && tm.estimate.valid && tm.range.valid &&
                         std::isfinite(tm.range.agl) && tm.range.agl >= config_.altimeter_min_agl;
  const double map_residual =
      map_valid ? std::abs(tm.estimate.p_W.z() - tm.range.agl - *map_ground_z_) : 0.0;
  update(MonitorId::kAltimeterMapResidual, now, map_valid, map_residual, out);

  step_ground(now, tm, out);
}

}  // namespace msh::autonomy
