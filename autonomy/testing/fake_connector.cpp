#include "autonomy/testing/fake_connector.hpp"

#include <algorithm>
#include <cmath>

namespace msh::autonomy::testing {

const char* flight_mode_name(FlightMode mode) {
  switch (mode) {
    case FlightMode::kUnknown:
      return "Unknown";
    case FlightMode::kManual:
      return "Manual";
    case FlightMode::kPosition:
      return "Position";
    case FlightMode::kOffboard:
      return "Offboard";
    case FlightMode::kAutoTakeoff:
      return "AutoTakeoff";
    case FlightMode::kAutoLand:
      return "AutoLand";
    case FlightMode::kAutoLoiter:
      return "AutoLoiter";
  }
  return "?";
}

namespace {
constexpr double kNsPerS = 1e9;
}  // namespace

FakeConnector::FakeConnector(const FakeVehicleConfig& config) : config_(config) {
  tm_.estimate.p_W = Eigen::Vector3d(0.0, 0.0, config_.ground_z);
  tm_.estimate.valid = true;
  tm_.estimate.position_sigma = 0.1;
  tm_.estimate.confidence = 1.0;
  tm_.mode = FlightMode::kPosition;
  tm_.landed = LandedState::kOnGround;
  tm_.battery = BatteryStatus{25.2, 0.0, 1.0, true};  // 6S Li-ion full, 6 x 4.2 V [V]
  tm_.link = LinkStatus{0.0, true};
  tm_.actuators.rotor_count = 4;
  setpoint_.p_W = tm_.estimate.p_W;
}

void FakeConnector::set_refuse_mode(FlightMode mode, bool refuse) {
  auto it = std::find(refused_modes_.begin(), refused_modes_.end(), mode);
  if (refuse && it == refused_modes_.end()) refused_modes_.push_back(mode);
  if (!refuse && it != refused_modes_.end()) refused_modes_.erase(it);
}

bool FakeConnector::request_mode(FlightMode mode) {
  log_.push_back(std::string("mode ") + flight_mode_name(mode));
  if (!tm_.link.connected) return false;
  if (std::find(refused_modes_.begin(), refused_modes_.end(), mode) != refused_modes_.end())
    return true;  // sent, but the flight controller refuses: telemetry does not change
  if (mode == FlightMode::kOffboard) {
    // PX4 only enters OFFBOARD with a live setpoint stream.
    const bool streaming = last_setpoint_ >= 0 && static_cast<double>(now_ - last_setpoint_) <=
                                                      config_.offboard_stream_s * kNsPerS;
    if (!streaming) return true;
  }
  if (mode == FlightMode::kAutoLand && tm_.landed == LandedState::kOnGround) return true;
  tm_.mode = mode;
  if (mode == FlightMode::kOffboard) {
    setpoint_ = offboard_setpoint_;
  } else {
    setpoint_ = Setpoint{};
    setpoint_.p_W = tm_.estimate.p_W;  // hold here
  }
  return true;
}

bool FakeConnector::arm() {
  log_.emplace_back("arm");
  if (!tm_.link.connected) return false;
  if (refuse_arm_ || tm_.landed != LandedState::kOnGround || !tm_.estimate.valid) return true;
  tm_.armed = true;
  landed_since_ = now_;
  return true;
}

bool FakeConnector::disarm() {
  log_.emplace_back("disarm");
  if (!tm_.link.connected) return false;
  if (tm_.landed == LandedState::kOnGround) tm_.armed = false;  // PX4 refuses in the air
  return true;
}

bool FakeConnector::send_setpoint(const Setpoint& setpoint) {
  ++setpoint_count_;
  if (!tm_.link.connected) return false;
  received_ = setpoint;
  last_setpoint_ = now_;
  // PX4 keeps the latest one; it is followed in OFFBOARD only (other modes hold position).
  if (tm_.mode == FlightMode::kOffboard)
    setpoint_ = setpoint;
  else
    offboard_setpoint_ = setpoint;
  return true;
}

bool FakeConnector::poll_depth_frame(DepthFrame* frame) {
  if (frames_.empty()) return false;
  *frame = std::move(frames_.front());
  frames_.erase(frames_.begin());
  return true;
}

void FakeConnector::at(TimeNs t, std::function<void(FakeConnector&)> action) {
  script_.push_back({t, script_seq_++, std::move(action)});
  std::stable_sort(script_.begin(), script_.end(),
                   [](const Scripted& a, const Scripted& b) { return a.t < b.t; });
}

void FakeConnector::run_due_actions() {
  while (!script_.empty() && script_.front().t <= now_) {
    Scripted s = std::move(script_.front());
    script_.erase(script_.begin());
    s.action(*this);
  }
}

void FakeConnector::advance_to(TimeNs t, TimeNs dt) {
  run_due_actions();
  while (now_ < t) {
    const TimeNs step = std::min(dt, t - now_);
    integrate(static_cast<double>(step) / kNsPerS);
    now_ += step;
    tm_.stamp = now_;
    run_due_actions();
  }
}

void FakeConnector::integrate(double dt_s) {
  Eigen::Vector3d& p = tm_.estimate.p_W;
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  const bool on_ground = p.z() <= config_.ground_z + 1e-6;
  if (tm_.armed) {
    if (tm_.mode == FlightMode::kOffboard) {
      const Setpoint& sp = setpoint_;
      const Eigen::Vector3d to = sp.p_W - p;
      switch (sp.type) {
        case Setpoint::Type::kPosition:
          v = config_.position_gain * to;
          break;
        case Setpoint::Type::kVelocity:
          v = sp.v_W;
          break;
        case Setpoint::Type::kPositionXyVelocityZ:
          v = Eigen::Vector3d(config_.position_gain * to.x(), config_.position_gain * to.y(),
                              sp.v_W.z());
          break;
      }
    } else if (tm_.mode == FlightMode::kAutoLand) {
      v = Eigen::Vector3d(0.0, 0.0, -config_.land_speed);
    } else {
      v = config_.position_gain * (setpoint_.p_W - p);  // hold
    }
    // Limits.
    const double h = std::hypot(v.x(), v.y());
    if (h > config_.max_speed_h) {
      v.x() *= config_.max_speed_h / h;
      v.y() *= config_.max_speed_h / h;
    }
    v.z() = std::clamp(v.z(), -config_.max_speed_down, config_.max_speed_up);
    if (on_ground && v.z() <= 0.0) v.setZero();  // sitting on the ground
    tm_.battery.state_of_charge =
        std::max(0.0, tm_.battery.state_of_charge - config_.soc_drain_per_s * dt_s);
  }
  p += v * dt_s;
  if (p.z() < config_.ground_z) p.z() = config_.ground_z;
  tm_.estimate.v_W = v;
  tm_.range.agl = p.z() - config_.ground_z;
  tm_.range.distance = tm_.range.agl;
  tm_.range.valid = range_valid_;

  // Land detector and auto-disarm.
  const bool touching = p.z() <= config_.ground_z + 0.02 && v.z() >= -1e-9;
  if (touching) {
    if (tm_.landed != LandedState::kOnGround) landed_since_ = now_;
    tm_.landed = LandedState::kOnGround;
    if (tm_.armed && landed_since_ >= 0 && tm_.mode == FlightMode::kAutoLand &&
        static_cast<double>(now_ - landed_since_) >= config_.disarm_after_land_s * kNsPerS) {
      tm_.armed = false;
      log_.emplace_back("auto-disarm");
    }
  } else {
    tm_.landed = v.z() > 0.05 && p.z() < config_.ground_z + 1.0 ? LandedState::kTakingOff
                 : tm_.mode == FlightMode::kAutoLand            ? LandedState::kLanding
                                                                : LandedState::kInAir;
  }
  // Actuators follow their command exactly (faults are scripted through mutable_telemetry()).
  for (int i = 0; i < tm_.actuators.rotor_count; ++i) {
    const double w = tm_.armed ? 300.0 : 0.0;  // nominal hover speed of a small rotor [rad/s]
    tm_.actuators.commanded[static_cast<size_t>(i)] = report_commands_ ? w : 0.0;
    tm_.actuators.measured[static_cast<size_t>(i)] = w * rotor_factor_[static_cast<size_t>(i)];
  }
}

}  // namespace msh::autonomy::testing
