// Flight action/condition nodes: health, modes, arming, takeoff, descents and landing.
#include "autonomy/nodes/port_warning.hpp"  // first

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "autonomy/lsd/landing_site_manager.hpp"
#include "autonomy/nodes/flight_nodes.hpp"
#include "autonomy/nodes/node_base.hpp"

namespace msh::autonomy::nodes {

void TerrainHold::start(double agl, TimeNs now) {
  agl_ = agl;
  ground_z_.reset();
  lost_climb_ = 0.0;
  last_ = now;
  seen_at_ = now;
  seen_ = false;
}

std::optional<double> TerrainHold::measured_ground(const VehicleTelemetry& tm,
                                                   const lsd::LandingSiteManager* map,
                                                   const Eigen::Vector2d& ahead_xy) {
  std::optional<double> g;
  auto take = [&g](double z) { g = g ? std::max(*g, z) : z; };
  const RangeReading& r = tm.range;
  if (tm.estimate.valid && r.valid && std::isfinite(r.agl) && r.agl > kMinRangeAglM)
    take(tm.estimate.p_W.z() - r.agl);
  if (map != nullptr && tm.estimate.valid) {
    if (auto here = map->ground_height(tm.estimate.p_W.head<2>())) take(*here);
    if (auto ahead = map->ground_height(ahead_xy)) take(*ahead);
  }
  return g;
}

double TerrainHold::setpoint_z(const VehicleTelemetry& tm, const lsd::LandingSiteManager* map,
                               const Eigen::Vector2d& ahead_xy, TimeNs now) {
  const double dt = std::max(0.0, static_cast<double>(now - last_) / kNsPerS);
  last_ = now;
  const std::optional<double> g = measured_ground(tm, map, ahead_xy);
  seen_ = g.has_value();
  if (g) {
    seen_at_ = now;
    lost_climb_ = 0.0;
    if (!ground_z_ || *g >= *ground_z_) {
      ground_z_ = *g;  // rising ground (or the first reading): at once
    } else {
      *ground_z_ += (*g - *ground_z_) * (1.0 - std::exp(-dt / kGroundFallTimeConstantS));
    }
  } else {
    if (!ground_z_) ground_z_ = tm.estimate.p_W.z() - agl_;  // hold the altitude until seen
    if (static_cast<double>(now - seen_at_) / kNsPerS > kGroundLostAfterS)
      lost_climb_ = std::min(kLostClimbMarginM, lost_climb_ + kLostClimbRateMps * dt);
  }
  return *ground_z_ + agl_ + lost_climb_;
}

double TerrainHold::fly_towards(Connector& vehicle, const lsd::LandingSiteManager* map,
                                const Eigen::Vector2d& target_xy, double speed, double yaw,
                                const MissionNodeConfig& cfg, TimeNs now) {
  const VehicleTelemetry& tm = vehicle.telemetry();
  const Eigen::Vector2d p = tm.estimate.p_W.head<2>();
  const Eigen::Vector2d to = target_xy - p;
  const double dist_xy = to.norm();
  const Eigen::Vector2d dir = dist_xy > 0.0 ? Eigen::Vector2d(to / dist_xy) : Eigen::Vector2d();
  const Eigen::Vector2d ahead = p + dir * std::min(dist_xy, speed * kTerrainLookaheadS);
  const Eigen::Vector3d target(target_xy.x(), target_xy.y(), setpoint_z(tm, map, ahead, now));
  vehicle.send_setpoint(cruise_setpoint(tm.estimate.p_W, target, speed, cfg, yaw));
  return (target - tm.estimate.p_W).norm();
}

namespace {

bool parse_mode(const std::string& s, FlightMode* mode) {
  static const std::pair<const char*, FlightMode> kModes[] = {
      {"Offboard", FlightMode::kOffboard},       {"AutoLand", FlightMode::kAutoLand},
      {"Position", FlightMode::kPosition},       {"AutoLoiter", FlightMode::kAutoLoiter},
      {"AutoTakeoff", FlightMode::kAutoTakeoff}, {"Manual", FlightMode::kManual}};
  for (const auto& [name, m] : kModes)
    if (s == name) {
      *mode = m;
      return true;
    }
  return false;
}

/// HealthCheck: link up, estimate valid and confident, battery above min_soc.
class HealthCheck final : public bt::ConditionNode {
 public:
  HealthCheck(const std::string& name, const bt::NodeConfig& config, MissionContext* ctx)
      : bt::ConditionNode(name, config), ctx_(ctx) {}
  static PortsList provided_ports() {
    return {bt::optional_input_port<double>("min_soc", "minimum state of charge [-]"),
            bt::optional_input_port<double>("min_confidence", "minimum estimator confidence")};
  }

 private:
  NodeStatus on_tick() override {
    const VehicleTelemetry& t = ctx_->connector->telemetry();
    double min_soc = ctx_->config.min_soc;
    double min_conf = ctx_->config.min_confidence;
    get_input("min_soc", &min_soc);
    get_input("min_confidence", &min_conf);
    const bool ok = t.link.connected && t.estimate.valid && t.estimate.confidence >= min_conf &&
                    t.battery.valid && t.battery.state_of_charge >= min_soc;
    return ok ? NodeStatus::kSuccess : NodeStatus::kFailure;
  }
  MissionContext* ctx_;
};

/// True when the position estimate can be navigated on: valid and at least `min_confidence`,
/// or dead-reckoned within its budget (NavigationFrame: p_W is then the dead-reckoned position).
bool position_trusted(const VehicleTelemetry& t, double min_confidence) {
  return t.estimate.valid && (t.estimate.dead_reckoned || t.estimate.confidence >= min_confidence);
}

/// PositionTrusted [min_confidence]: the position estimate is valid and confident enough to
/// fly to a place (a fallback landing site) on it, or dead-reckoned within its budget.
class PositionTrusted final : public bt::ConditionNode {
 public:
  PositionTrusted(const std::string& name, const bt::NodeConfig& config, MissionContext* ctx)
      : bt::ConditionNode(name, config), ctx_(ctx) {}
  static PortsList provided_ports() {
    return {bt::optional_input_port<double>("min_confidence", "minimum estimator confidence")};
  }

 private:
  NodeStatus on_tick() override {
    double min_conf = ctx_->config.min_confidence;
    get_input("min_confidence", &min_conf);
    return position_trusted(ctx_->connector->telemetry(), min_conf) ? NodeStatus::kSuccess
                                                                    : NodeStatus::kFailure;
  }
  MissionContext* ctx_;
};

/// IsLanded: the land detector reports on-ground.
class IsLanded final : public bt::ConditionNode {
 public:
  IsLanded(const std::string& name, const bt::NodeConfig& config, MissionContext* ctx)
      : bt::ConditionNode(name, config), ctx_(ctx) {}

 private:
  NodeStatus on_tick() override {
    return ctx_->connector->telemetry().landed == LandedState::kOnGround ? NodeStatus::kSuccess
                                                                         : NodeStatus::kFailure;
  }
  MissionContext* ctx_;
};

/// WaitUntilReady: Running until the flight controller link is up (Idle state). The sensors
/// are Init's to wait for (WaitSensorsReady).
class WaitUntilReady final : public MissionAction {
 public:
  using MissionAction::MissionAction;

 private:
  NodeStatus on_start() override { return on_running(); }
  NodeStatus on_running() override {
    return tm().link.connected ? NodeStatus::kSuccess : NodeStatus::kRunning;
  }
};

/// WaitSensorsReady [max_innovation] (Init): Running until every preflight sensor has been
/// valid and consistent for `sensors_settle_s`: the link; the estimator past its
/// initialisation (valid, confidence at least `min_confidence`, innovation inside its gate);
/// the range finder seeing the ground under the gear (a valid reading within the last
/// kRangeMaxAge, at most `max_ground_agl`: single dropouts are normal and do not restart the
/// wait); the battery monitor; the land detector on the ground. It never fails by itself: the
/// tree's Timeout bounds it.
class WaitSensorsReady final : public MissionAction {
 public:
  using MissionAction::MissionAction;
  static PortsList provided_ports() {
    return {bt::optional_input_port<double>(
        "max_innovation", "estimator innovation gate [-] (default 5, a 5-sigma chi gate)")};
  }

 private:
  static constexpr TimeNs kRangeMaxAge = 250'000'000;  // [ns]
  NodeStatus on_start() override {
    ok_since_ = -1;
    range_ok_at_ = -1;
    max_innovation_ = 5.0;
    get_input("max_innovation", &max_innovation_);
    return on_running();
  }
  NodeStatus on_running() override {
    const VehicleTelemetry& t = tm();
    const TimeNs now = clock();
    if (t.range.valid && std::isfinite(t.range.agl) && t.range.agl <= cfg().max_ground_agl)
      range_ok_at_ = now;
    else if (t.range.valid)
      range_ok_at_ = -1;  // a valid reading that does not see the ground under the gear
    const bool estimator = t.estimate.valid && t.estimate.confidence >= cfg().min_confidence &&
                           t.estimate.innovation < max_innovation_;
    const bool range = range_ok_at_ >= 0 && now - range_ok_at_ <= kRangeMaxAge;
    const bool ok = t.link.connected && estimator && range && t.battery.valid &&
                    t.landed == LandedState::kOnGround;
    if (!ok) {
      ok_since_ = -1;
      return NodeStatus::kRunning;
    }
    if (ok_since_ < 0) ok_since_ = now;
    return static_cast<double>(now - ok_since_) >= cfg().sensors_settle_s * kNsPerS
               ? NodeStatus::kSuccess
               : NodeStatus::kRunning;
  }
  TimeNs ok_since_ = -1;
  TimeNs range_ok_at_ = -1;
  double max_innovation_ = 5.0;
};

/// RotorSpinUpTest (PreChecks): arms on the ground, holds the rotors at idle for
/// `spinup_time_s` (PX4's COM_SPOOLUP_TIME), then for `spinup_check_s` compares every rotor's
/// measured speed (ESC telemetry) with its command (or, on a link without commands, with the
/// rotors' mean); disarms, and succeeds if every rotor stayed within `spinup_tolerance`.
/// Failure (after disarming) when a rotor is out of tolerance or there is no ESC telemetry;
/// Failure when arming or disarming times out.
class RotorSpinUpTest final : public MissionAction {
 public:
  using MissionAction::MissionAction;

 private:
  enum class Phase : std::uint8_t { kArming, kSpooling, kChecking, kDisarming };
  NodeStatus on_start() override {
    phase_ = Phase::kArming;
    passed_ = true;
    start_clock();
    return on_running();
  }
  NodeStatus on_running() override {
    switch (phase_) {
      case Phase::kArming:
        if (tm().armed) {
          phase_ = Phase::kSpooling;
          start_clock();
          return NodeStatus::kRunning;
        }
        if (elapsed() > cfg().mode_timeout_s) return NodeStatus::kFailure;
        vehicle().arm();
        return NodeStatus::kRunning;
      case Phase::kSpooling:
        if (!tm().armed) return NodeStatus::kFailure;  // disarmed under us
        if (elapsed() >= cfg().spinup_time_s) {
          phase_ = Phase::kChecking;
          start_clock();
        }
        return NodeStatus::kRunning;
      case Phase::kChecking:
        if (!tm().armed || !rotors_agree()) {
          passed_ = false;
          return disarm_next();
        }
        if (elapsed() >= cfg().spinup_check_s) return disarm_next();
        return NodeStatus::kRunning;
      case Phase::kDisarming:
        if (!tm().armed) return passed_ ? NodeStatus::kSuccess : NodeStatus::kFailure;
        if (elapsed() > cfg().mode_timeout_s) return NodeStatus::kFailure;
        vehicle().disarm();
        return NodeStatus::kRunning;
    }
    return NodeStatus::kFailure;
  }
  NodeStatus disarm_next() {
    phase_ = Phase::kDisarming;
    start_clock();
    vehicle().disarm();
    return NodeStatus::kRunning;
  }
  /// Every rotor within tolerance of its command; where the link carries no commands (MAVLink's
  /// ESC_STATUS has measured speeds only) of the rotors' mean speed, which must be above zero:
  /// at idle every rotor is commanded alike.
  [[nodiscard]] bool rotors_agree() const {
    const ActuatorStatus& a = tm().actuators;
    if (a.rotor_count <= 0) return false;
    double mean = 0.0;
    for (int i = 0; i < a.rotor_count; ++i)
      mean += a.measured[static_cast<std::size_t>(i)] / a.rotor_count;
    for (int i = 0; i < a.rotor_count; ++i) {
      const double cmd = a.commanded[static_cast<std::size_t>(i)];
      const double ref = cmd > 0.0 ? cmd : mean;
      const double meas = a.measured[static_cast<std::size_t>(i)];
      if (!(ref > 0.0) || !(std::abs(meas - ref) <= cfg().spinup_tolerance * ref)) return false;
    }
    return true;
  }
  Phase phase_ = Phase::kArming;
  bool passed_ = true;
};

/// SetMode mode="Offboard|AutoLand|Position|...": requests the mode until telemetry shows it
/// (streaming a hold setpoint first for OFFBOARD, as PX4 requires); Failure after timeout.
class SetMode final : public MissionAction {
 public:
  using MissionAction::MissionAction;
  static PortsList provided_ports() {
    return {bt::input_port<std::string>("mode", "PX4 mode: Offboard, AutoLand, Position, ...")};
  }

 private:
  NodeStatus on_start() override {
    std::string name;
    if (!get_input("mode", &name) || !parse_mode(name, &mode_)) fail("unknown mode '" + name + "'");
    start_clock();
    hold_at_ = tm().estimate.p_W;
    return on_running();
  }
  NodeStatus on_running() override {
    if (tm().mode == mode_) return NodeStatus::kSuccess;
    if (elapsed() > cfg().mode_timeout_s) return NodeStatus::kFailure;
    if (mode_ == FlightMode::kOffboard) hold(hold_at_);
    vehicle().request_mode(mode_);
    return NodeStatus::kRunning;
  }
  FlightMode mode_ = FlightMode::kOffboard;
  Eigen::Vector3d hold_at_ = Eigen::Vector3d::Zero();
};

/// Arm: arms and waits for telemetry to show it (holding position); Failure after timeout.
class Arm final : public MissionAction {
 public:
  using MissionAction::MissionAction;

 private:
  NodeStatus on_start() override {
    start_clock();
    hold_at_ = tm().estimate.p_W;
    return on_running();
  }
  NodeStatus on_running() override {
    hold(hold_at_);
    if (tm().armed) return NodeStatus::kSuccess;
    if (elapsed() > cfg().mode_timeout_s) return NodeStatus::kFailure;
    vehicle().arm();
    return NodeStatus::kRunning;
  }
  Eigen::Vector3d hold_at_ = Eigen::Vector3d::Zero();
};

/// Disarm: Success once disarmed (at once if already); Failure after timeout (PX4 refuses
/// in the air).
class Disarm final : public MissionAction {
 public:
  using MissionAction::MissionAction;

 private:
  NodeStatus on_running() override {
    if (!tm().armed) return NodeStatus::kSuccess;
    if (elapsed() > cfg().mode_timeout_s) return NodeStatus::kFailure;
    vehicle().disarm();
    return NodeStatus::kRunning;
  }
};

/// The takeoff target altitude: port, else the plan's takeoff waypoint, else the parameter.
double takeoff_altitude(const bt::TreeNode& node, const MissionContext& ctx) {
  double alt = 0.0;
  if (node.get_input("altitude", &alt)) return alt;
  if (ctx.plan != nullptr)
    for (const Waypoint& wp : ctx.plan->waypoints)
      if (wp.kind == WaypointKind::kTakeoff) return wp.p_W.z();
  return ctx.config.takeoff_altitude;
}

/// ComputeTakeoffTimeout timeout_ms="{key}": the paper's dynamic takeoff timeout,
/// factor * |target - z| / climb_speed + slack, written for the Timeout above Takeoff.
class ComputeTakeoffTimeout final : public bt::SyncActionNode {
 public:
  ComputeTakeoffTimeout(const std::string& name, const bt::NodeConfig& config, MissionContext* ctx)
      : bt::SyncActionNode(name, config), ctx_(ctx) {}
  static PortsList provided_ports() {
    return {bt::optional_input_port<double>("altitude", "target altitude [m]"),
            bt::optional_input_port<double>("speed", "climb speed [m/s]"),
            bt::output_port<unsigned>("timeout_ms", "computed timeout [ms]")};
  }

 private:
  NodeStatus on_tick() override {
    const double target = takeoff_altitude(*this, *ctx_);
    double speed = ctx_->config.climb_speed;
    get_input("speed", &speed);
    const double dist = std::abs(target - ctx_->connector->telemetry().estimate.p_W.z());
    const double s = ctx_->config.takeoff_timeout_factor * dist / std::max(speed, 1e-3) +
                     ctx_->config.takeoff_timeout_slack_s;
    set_output("timeout_ms", static_cast<unsigned>(std::lround(s * 1000.0)));
    return NodeStatus::kSuccess;
  }
  MissionContext* ctx_;
};

/// Takeoff: lateral position hold + vertical velocity control (the paper) up to the target
/// altitude; Failure when disarmed or out of OFFBOARD.
class Takeoff final : public MissionAction {
 public:
  using MissionAction::MissionAction;
  static PortsList provided_ports() {
    return {bt::optional_input_port<double>("altitude", "target altitude [m]"),
            bt::optional_input_port<double>("speed", "climb speed [m/s]")};
  }

 private:
  NodeStatus on_start() override {
    target_ = takeoff_altitude(*this, *ctx_);
    speed_ = cfg().climb_speed;
    get_input("speed", &speed_);
    xy_ = tm().estimate.p_W;
    return on_running();
  }
  NodeStatus on_running() override {
    if (!tm().armed || tm().mode != FlightMode::kOffboard) return NodeStatus::kFailure;
    const double dz = target_ - tm().estimate.p_W.z();
    if (std::abs(dz) <= cfg().altitude_tolerance) {
      hold(Eigen::Vector3d(xy_.x(), xy_.y(), target_));
      return NodeStatus::kSuccess;
    }
    Setpoint sp;
    sp.type = Setpoint::Type::kPositionXyVelocityZ;
    sp.p_W = Eigen::Vector3d(xy_.x(), xy_.y(), target_);
    sp.v_W.z() = std::clamp(dz, -speed_, speed_);  // slows down over the last metre
    vehicle().send_setpoint(sp);
    return NodeStatus::kRunning;
  }
  double target_ = 0.0;
  double speed_ = 0.0;
  Eigen::Vector3d xy_ = Eigen::Vector3d::Zero();
};

/// Vertical descent at the current xy at `speed` down to `to_agl` above ground (Success), or
/// until landed. `rapid` selects the emergency speed. While the position estimate is not
/// trusted (position_trusted) the descent holds zero horizontal velocity instead of the xy
/// position: holding a diverging position estimate would chase its drift into the ground
/// (PX4's position-loss "Descend" behaves alike). Once untrusted it stays so for this descent.
/// With `forward_speed` > 0 (rapid only) the descent glides along the heading it started with
/// at that speed while above emergency_flare_agl, so the forward-tilted depth camera sweeps new
/// ground at ever lower heights (where it resolves rocks) instead of the same patch; it costs
/// no time (the vertical rate is unchanged) and no thrust beyond hover's. The heading is held.
class DescendBase : public MissionAction {
 public:
  DescendBase(const std::string& name, const bt::NodeConfig& config, MissionContext* ctx,
              bool rapid)
      : MissionAction(name, config, ctx), rapid_(rapid) {}

 private:
  NodeStatus on_start() override {
    xy_ = tm().estimate.p_W;
    yaw_ = heading();
    forward_speed_ = 0.0;
    if (rapid_) get_input("forward_speed", &forward_speed_);
    untrusted_ = false;
    start_clock();
    return on_running();
  }
  NodeStatus on_running() override {
    if (tm().landed == LandedState::kOnGround) return NodeStatus::kSuccess;
    const double agl = tm().range.valid ? tm().range.agl : tm().estimate.p_W.z();
    if (!rapid_ && agl <= cfg().descend_to_agl) return NodeStatus::kSuccess;
    double to_agl = 0.0;
    if (rapid_ && get_input("to_agl", &to_agl) && agl <= to_agl) {
      hold(tm().estimate.p_W);
      return NodeStatus::kSuccess;
    }
    // Dead-reckoned (NavigationFrame): the flight controller still holds position on the
    // diverging estimate, corrected once per tick, so a position hold carries a sawtooth of
    // drift x tick period into the touchdown; holding zero velocity (which the dead reckoning
    // itself trusts) is exact to the velocity error. The tree still flies to sites on p_W.
    untrusted_ =
        untrusted_ || !position_trusted(tm(), cfg().min_confidence) || tm().estimate.dead_reckoned;
    const bool fast = rapid_ && agl > cfg().emergency_flare_agl;
    const bool glide = fast && forward_speed_ > 0.0;
    Setpoint sp;
    sp.type =
        untrusted_ || glide ? Setpoint::Type::kVelocity : Setpoint::Type::kPositionXyVelocityZ;
    if (glide) {
      sp.v_W.x() = forward_speed_ * std::cos(yaw_);
      sp.v_W.y() = forward_speed_ * std::sin(yaw_);
      xy_ = tm().estimate.p_W;  // below the flare height: hold where the glide ended
    }
    sp.p_W = xy_;
    sp.yaw = yaw_;
    sp.v_W.z() = -(fast ? cfg().emergency_descent_speed : cfg().descend_speed);
    vehicle().send_setpoint(sp);
    if (tm().mode != FlightMode::kOffboard) {
      if (elapsed() > cfg().mode_timeout_s) return NodeStatus::kFailure;
      vehicle().request_mode(FlightMode::kOffboard);
    }
    if (elapsed() > cfg().landed_timeout_s) return NodeStatus::kFailure;
    return NodeStatus::kRunning;
  }
  bool rapid_;
  bool untrusted_ = false;
  double forward_speed_ = 0.0;  // [m/s]
  Eigen::Vector3d xy_ = Eigen::Vector3d::Zero();
};

/// Descend: controlled descent to descend_to_agl (the takeoff abort's first step).
class Descend final : public DescendBase {
 public:
  Descend(const std::string& name, const bt::NodeConfig& config, MissionContext* ctx)
      : DescendBase(name, config, ctx, false) {}
};

/// EmergencyDescend [to_agl] [forward_speed]: rapid descent at the current position down to
/// the ground, or down to to_agl above it (then it holds there and succeeds); with
/// forward_speed it glides along the heading while above the flare height.
class EmergencyDescend final : public DescendBase {
 public:
  EmergencyDescend(const std::string& name, const bt::NodeConfig& config, MissionContext* ctx)
      : DescendBase(name, config, ctx, true) {}
  static PortsList provided_ports() {
    return {bt::optional_input_port<double>("to_agl", "stop this high above ground [m]"),
            bt::optional_input_port<double>("forward_speed",
                                            "glide along the heading above the flare [m/s]")};
  }
};

/// Land: hands the landing to PX4 (AUTO.LAND); Success once the mode is active or landed.
class Land final : public MissionAction {
 public:
  using MissionAction::MissionAction;

 private:
  NodeStatus on_running() override {
    if (tm().landed == LandedState::kOnGround || tm().mode == FlightMode::kAutoLand)
      return NodeStatus::kSuccess;
    if (elapsed() > cfg().mode_timeout_s) return NodeStatus::kFailure;
    vehicle().request_mode(FlightMode::kAutoLand);
    return NodeStatus::kRunning;
  }
};

/// WaitLanded: Running until the land detector reports on-ground; Failure after timeout.
class WaitLanded final : public MissionAction {
 public:
  using MissionAction::MissionAction;

 private:
  NodeStatus on_running() override {
    if (tm().landed == LandedState::kOnGround) return NodeStatus::kSuccess;
    return elapsed() > cfg().landed_timeout_s ? NodeStatus::kFailure : NodeStatus::kRunning;
  }
};

/// FlyToPosition position="{p}" [keep_altitude]: flies to p (at the current altitude when
/// keep_altitude) at `speed`; Success within point_tolerance.
class FlyToPosition final : public MissionAction {
 public:
  using MissionAction::MissionAction;
  static PortsList provided_ports() {
    return {bt::input_port<Eigen::Vector3d>("position", "target, world ENU [m]"),
            bt::input_port<bool>("keep_altitude", true, "fly at the current altitude"),
            bt::input_port<double>("speed", 3.0, "speed [m/s]")};
  }

 private:
  NodeStatus on_start() override {
    if (!get_input("position", &target_)) return NodeStatus::kFailure;
    bool keep = true;
    get_input("keep_altitude", &keep);
    get_input("speed", &speed_);
    if (keep) target_.z() = tm().estimate.p_W.z();
    return on_running();
  }
  NodeStatus on_running() override {
    if (!tm().armed || tm().mode != FlightMode::kOffboard) return NodeStatus::kFailure;
    // There once the vehicle is within point_tolerance and has stopped: a landing that
    // follows must start from a hover, not from the cruise speed it arrived with (a Land
    // entered at 5 m/s over a site under the vehicle touched down sliding and tipped over).
    const bool there = fly_towards(target_, speed_) <= cfg().point_tolerance;
    const bool stopped = tm().estimate.v_W.head<2>().norm() <= cfg().hover_speed;
    return there && stopped ? NodeStatus::kSuccess : NodeStatus::kRunning;
  }
  Eigen::Vector3d target_ = Eigen::Vector3d::Zero();
  double speed_ = 3.0;
};

}  // namespace

void register_flight_nodes(bt::Factory& f, MissionContext* ctx) {
  f.register_node_type<HealthCheck>("HealthCheck", ctx);
  f.register_node_type<IsLanded>("IsLanded", ctx);
  f.register_node_type<PositionTrusted>("PositionTrusted", ctx);
  f.register_node_type<WaitUntilReady>("WaitUntilReady", ctx);
  f.register_node_type<WaitSensorsReady>("WaitSensorsReady", ctx);
  f.register_node_type<RotorSpinUpTest>("RotorSpinUpTest", ctx);
  f.register_node_type<SetMode>("SetMode", ctx);
  f.register_node_type<Arm>("Arm", ctx);
  f.register_node_type<Disarm>("Disarm", ctx);
  f.register_node_type<ComputeTakeoffTimeout>("ComputeTakeoffTimeout", ctx);
  f.register_node_type<Takeoff>("Takeoff", ctx);
  f.register_node_type<Descend>("Descend", ctx);
  f.register_node_type<EmergencyDescend>("EmergencyDescend", ctx);
  f.register_node_type<Land>("Land", ctx);
  f.register_node_type<WaitLanded>("WaitLanded", ctx);
  f.register_node_type<FlyToPosition>("FlyToPosition", ctx);
}

}  // namespace msh::autonomy::nodes
