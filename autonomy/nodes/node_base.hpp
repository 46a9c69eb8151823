#pragma once
// Internal helpers shared by the mission nodes (not part of the public API).
#include <algorithm>
#include <cmath>
#include <string>

#include "autonomy/bt/factory.hpp"
#include "autonomy/nodes/mission_context.hpp"

namespace msh::autonomy::nodes {

using bt::NodeStatus;
using bt::PortsList;

inline constexpr double kNsPerS = 1e9;

/// The setpoint of a mission leg from `p` towards `target` at `speed`, heading `yaw`. Far from
/// it, a velocity setpoint: horizontally towards the target at `speed`, tapered to
/// sqrt(2 brake_accel d) so the vehicle can stop there, vertically leg_vertical_gain x the
/// height error within leg_vertical_speed. Within hold_radius, a position setpoint on it.
/// (A position carrot `speed` x 1 s ahead meets the flight controller's braking limit and
/// flies 3.2 m/s of 5 m/s asked: a plan took 1.5 times its planned time.)
inline Setpoint cruise_setpoint(const Eigen::Vector3d& p, const Eigen::Vector3d& target,
                                double speed, const MissionNodeConfig& cfg, double yaw) {
  const Eigen::Vector3d to = target - p;
  const double dxy = to.head<2>().norm();
  Setpoint sp;
  sp.yaw = yaw;
  if (to.norm() <= cfg.hold_radius) {
    sp.type = Setpoint::Type::kPosition;
    sp.p_W = target;
    return sp;
  }
  sp.type = Setpoint::Type::kVelocity;
  const double v = std::min(speed, std::sqrt(2.0 * cfg.brake_accel * dxy));
  if (dxy > 1e-9) sp.v_W.head<2>() = to.head<2>() * (v / dxy);
  sp.v_W.z() =
      std::clamp(cfg.leg_vertical_gain * to.z(), -cfg.leg_vertical_speed, cfg.leg_vertical_speed);
  return sp;
}

/// Base of stateful mission actions: the context, the start time and common helpers.
class MissionAction : public bt::StatefulActionNode {
 public:
  MissionAction(const std::string& name, const bt::NodeConfig& config, MissionContext* ctx)
      : bt::StatefulActionNode(name, config), ctx_(ctx) {}

 protected:
  /// By default an action starts its clock (for elapsed()) and goes on as on_running().
  NodeStatus on_start() override {
    start_clock();
    return on_running();
  }
  /// By default a halted action has nothing to undo.
  void on_halted() override {}
  [[nodiscard]] Connector& vehicle() const { return *ctx_->connector; }
  [[nodiscard]] const VehicleTelemetry& tm() const { return ctx_->connector->telemetry(); }
  [[nodiscard]] const MissionNodeConfig& cfg() const { return ctx_->config; }
  [[nodiscard]] TimeNs clock() const { return ctx_->connector->now(); }
  /// Marks the start of the action (for elapsed()).
  void start_clock() { started_ = clock(); }
  /// Seconds since start_clock() [s].
  [[nodiscard]] double elapsed() const { return static_cast<double>(clock() - started_) / kNsPerS; }
  /// The vehicle's heading from the attitude estimate, ENU (0 = east, CCW) [rad]. The depth
  /// camera looks along it (tilted down), so this is where new ground comes into view.
  [[nodiscard]] double heading() const {
    const Eigen::Quaterniond& q = tm().estimate.q_WB;
    return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()),
                      1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
  }
  /// Streams a position setpoint holding `p_W` (keeps OFFBOARD alive).
  void hold(const Eigen::Vector3d& p_W) {
    Setpoint sp;
    sp.type = Setpoint::Type::kPosition;
    sp.p_W = p_W;
    sp.yaw = yaw_;
    vehicle().send_setpoint(sp);
  }
  /// Streams cruise_setpoint towards `target` at `speed` (a mission leg). Returns the
  /// remaining distance [m].
  double cruise_towards(const Eigen::Vector3d& target, double speed) {
    vehicle().send_setpoint(cruise_setpoint(tm().estimate.p_W, target, speed, cfg(), yaw_));
    return (target - tm().estimate.p_W).norm();
  }

  /// Streams a setpoint towards `target` moving at most `speed`: a position carrot one
  /// second ahead (search patterns and approaches, at speeds the flight controller's braking
  /// limit lets through: about 2 m/s for a 2 m carrot). Returns the remaining distance [m].
  double fly_towards(const Eigen::Vector3d& target, double speed) {
    const Eigen::Vector3d to = target - tm().estimate.p_W;
    const double dist = to.norm();
    Setpoint sp;
    sp.type = Setpoint::Type::kPosition;
    sp.p_W = dist > speed ? Eigen::Vector3d(tm().estimate.p_W + to * (speed / dist)) : target;
    sp.yaw = yaw_;
    vehicle().send_setpoint(sp);
    return dist;
  }

  MissionContext* ctx_;
  TimeNs started_ = 0;
  double yaw_ = 0.0;  // [rad]
};

/// Registration functions of each node family (register_mission_nodes calls them all).
void register_flight_nodes(bt::Factory& factory, MissionContext* ctx);
void register_mission_task_nodes(bt::Factory& factory, MissionContext* ctx);
void register_landing_nodes(bt::Factory& factory, MissionContext* ctx);
void register_energy_nodes(bt::Factory& factory, MissionContext* ctx);

}  // namespace msh::autonomy::nodes
