#include "scenarios/sim_connector.hpp"

#include <algorithm>

#include "config/limits.hpp"
#include "terrain/terrain.hpp"
#include "vehicle/vehicle_sim.hpp"

namespace msh::scenarios {
namespace {

autonomy::FlightMode to_autonomy(vehicle::FlightMode m) {
  switch (m) {
    case vehicle::FlightMode::kManual:
      return autonomy::FlightMode::kManual;
    case vehicle::FlightMode::kPosition:
      return autonomy::FlightMode::kPosition;
    case vehicle::FlightMode::kOffboard:
      return autonomy::FlightMode::kOffboard;
    case vehicle::FlightMode::kAutoTakeoff:
      return autonomy::FlightMode::kAutoTakeoff;
    case vehicle::FlightMode::kAutoLand:
      return autonomy::FlightMode::kAutoLand;
    case vehicle::FlightMode::kAutoLoiter:
      return autonomy::FlightMode::kAutoLoiter;
    case vehicle::FlightMode::kUnknown:
      break;
  }
  return autonomy::FlightMode::kUnknown;
}

vehicle::FlightMode to_vehicle(autonomy::FlightMode m) {
  switch (m) {
    case autonomy::FlightMode::kManual:
      return vehicle::FlightMode::kManual;
    case autonomy::FlightMode::kPosition:
      return vehicle::FlightMode::kPosition;
    case autonomy::FlightMode::kOffboard:
      return vehicle::FlightMode::kOffboard;
    case autonomy::FlightMode::kAutoTakeoff:
      return vehicle::FlightMode::kAutoTakeoff;
    case autonomy::FlightMode::kAutoLand:
      return vehicle::FlightMode::kAutoLand;
    case autonomy::FlightMode::kAutoLoiter:
      return vehicle::FlightMode::kAutoLoiter;
    case autonomy::FlightMode::kUnknown:
      break;
  }
  return vehicle::FlightMode::kUnknown;
}

autonomy::LandedState to_autonomy(vehicle::LandedState s) {
  switch (s) {
    case vehicle::LandedState::kOnGround:
      return autonomy::LandedState::kOnGround;
    case vehicle::LandedState::kTakingOff:
      return autonomy::LandedState::kTakingOff;
    case vehicle::LandedState::kInAir:
      return autonomy::LandedState::kInAir;
    case vehicle::LandedState::kLanding:
      return autonomy::LandedState::kLanding;
    case vehicle::LandedState::kUnknown:
      break;
  }
  return autonomy::LandedState::kUnknown;
}

}  // namespace

bool SimConnector::request_mode(autonomy::FlightMode mode) {
  if (now_ >= link_loss_at_) return false;
  ++commands_;
  return vehicle_->fc().request_mode(to_vehicle(mode));
}

bool SimConnector::arm() {
  if (now_ >= link_loss_at_) return false;
  ++commands_;
  return vehicle_->fc().arm();
}

bool SimConnector::disarm() {
  if (now_ >= link_loss_at_) return false;
  ++commands_;
  return vehicle_->fc().disarm();
}

bool SimConnector::send_setpoint(const autonomy::Setpoint& sp) {
  if (now_ >= link_loss_at_) return false;
  ++commands_;
  vehicle::Setpoint v;
  v.type = sp.type == autonomy::Setpoint::Type::kPosition ? vehicle::Setpoint::Type::kPosition
           : sp.type == autonomy::Setpoint::Type::kVelocity
               ? vehicle::Setpoint::Type::kVelocity
               : vehicle::Setpoint::Type::kPositionXyVelocityZ;
  v.p_W = sp.p_W + origin_W_;
  v.v_W = sp.v_W;
  v.yaw = sp.yaw;
  return vehicle_->fc().send_setpoint(v);
}

void SimConnector::push_depth(vehicle::DepthCloud&& cloud) {
  depth_ = std::move(cloud);
  depth_ready_ = true;
}

bool SimConnector::poll_depth_frame(autonomy::DepthFrame* frame) {
  if (!depth_ready_ || now_ >= link_loss_at_) return false;
  depth_ready_ = false;
  frame->stamp = depth_.stamp.ns();
  frame->p_WC = depth_.p_WC - origin_W_;
  frame->q_WC = depth_.q_WC;
  frame->points_C.swap(depth_.points_C);
  frame->range_sigma_per_m = depth_.range_sigma_per_m;
  return true;
}

void SimConnector::refresh(engine::SimTime now) {
  now_ = now;
  if (now >= link_loss_at_) {
    // Nothing arrives any more: the telemetry freezes and the heartbeat ages.
    tm_.link.connected = false;
    tm_.link.heartbeat_age = (now - last_heartbeat_).seconds();
    return;
  }
  last_heartbeat_ = now;
  const vehicle::StateEstimate& est = vehicle_->estimate();
  tm_.stamp = now.ns();
  tm_.estimate.p_W = est.p_W - origin_W_;
  tm_.estimate.v_W = est.v_W;
  tm_.estimate.q_WB = est.q_WB;
  tm_.estimate.position_sigma = est.position_sigma;
  tm_.estimate.confidence = est.confidence;
  tm_.estimate.innovation = est.innovation;
  tm_.estimate.valid = est.valid;
  const vehicle::FlightController& fc = vehicle_->fc();
  tm_.armed = fc.armed();
  tm_.mode = to_autonomy(fc.mode());
  tm_.landed = to_autonomy(fc.landed_state());
  const vehicle::BatteryTelemetry bat = vehicle_->battery_status();
  tm_.battery.voltage = bat.voltage;
  tm_.battery.current = bat.current;
  tm_.battery.state_of_charge = bat.state_of_charge;
  tm_.battery.consumed_ah = bat.consumed_ah;
  tm_.battery.full_charge_ah = bat.full_charge_ah;
  tm_.battery.valid = bat.valid;
  const vehicle::RotorTelemetry rotors = vehicle_->rotor_status();
  tm_.actuators.rotor_count = std::min(rotors.count, config::kMaxRotors);
  for (int i = 0; i < tm_.actuators.rotor_count; ++i) {
    tm_.actuators.commanded[static_cast<std::size_t>(i)] =
        rotors.commanded[static_cast<std::size_t>(i)];
    tm_.actuators.measured[static_cast<std::size_t>(i)] =
        rotors.measured[static_cast<std::size_t>(i)];
  }
  tm_.link.connected = true;
  tm_.link.heartbeat_age = 0.0;
  tm_.range.distance = range_.distance;
  tm_.range.agl = range_.agl;
  tm_.range.ground_offset_W = range_.ground_offset_W;
  tm_.range.valid = range_.valid;
}

std::shared_ptr<const autonomy::PriorMap> prior_map_from(const terrain::Terrain& terrain,
                                                         const Eigen::Vector3d& origin_W) {
  if (!terrain.has_unknown()) return nullptr;
  const terrain::Heightmap& hm = terrain.heightmap;
  return std::make_shared<const autonomy::PriorMap>(
      hm.cols(), hm.rows(), hm.resolution(), hm.origin() - origin_W.head<2>(), terrain.known);
}

}  // namespace msh::scenarios
