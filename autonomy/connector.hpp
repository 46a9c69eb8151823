#pragma once
#include <array>
#include <cstdint>
#include <limits>
#include <vector>
#include "config/limits.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace msh::autonomy {

class PriorMap;

/// Time as the autonomy sees it: nanoseconds on the Connector's clock (simulation time in the
/// simulator, a monotonic clock on the vehicle). The autonomy never reads any other clock.
using TimeNs = std::int64_t;

/// Flight modes as PX4 names them (the subset the autonomy commands or must recognise).
enum class FlightMode : std::uint8_t {
  kUnknown,
  kManual,
  kPosition,  // position hold (PX4 POSCTL / AUTO.LOITER as seen from the companion)
  kOffboard,
  kAutoTakeoff,
  kAutoLand,
  kAutoLoiter,
};

/// Landed state as PX4's land detector reports it (MAV_LANDED_STATE).
enum class LandedState : std::uint8_t { kUnknown, kOnGround, kTakingOff, kInAir, kLanding };

/// Pose and velocity estimate from the state estimator (xVIO on the vehicle), world frame ENU.
struct PoseEstimate {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();             // [m]
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();             // [m/s]
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  // body (FLU) to world
  double position_sigma = 0.0;  // 1-sigma horizontal position uncertainty [m]
  double confidence = 1.0;      // estimator self-assessed quality, 1 good .. 0 lost [-]
  double innovation = 0.0;      // normalised innovation of the latest update [-]
  bool valid = false;
  // Set by the autonomy's NavigationFrame only: p_W is dead-reckoned on the velocity estimate
  // (the estimator's position is no longer trusted) and still within its budget, so it can be
  // navigated on although confidence is low. Connectors leave it false.
  bool dead_reckoned = false;
};

/// Battery telemetry (BATTERY_STATUS on PX4).
struct BatteryStatus {
  double voltage = 0.0;          // pack voltage [V]
  double current = 0.0;          // discharge current, positive out of the pack [A]
  double state_of_charge = 0.0;  // remaining charge fraction [0..1]
  bool valid = false;
  // Charge drawn as the gauge counted it (BATTERY_STATUS current_consumed) [Ah], NaN unknown.
  double consumed_ah = std::numeric_limits<double>::quiet_NaN();
  // The gauge's full-charge capacity (BATTERY_INFO full_charge_capacity) [Ah], NaN unknown.
  double full_charge_ah = std::numeric_limits<double>::quiet_NaN();
};

/// Rotor speeds commanded vs measured (ESC telemetry).
struct ActuatorStatus {
  int rotor_count = 0;
  std::array<double, config::kMaxRotors> commanded = {};  // [rad/s]
  std::array<double, config::kMaxRotors> measured = {};   // [rad/s]
};

/// Link to the flight controller (or the simulated one).
struct LinkStatus {
  double heartbeat_age = 0.0;  // time since the last heartbeat [s]
  bool connected = false;
};

/// Laser range finder reading along its own axis.
struct RangeReading {
  double distance = 0.0;  // [m]
  double agl = 0.0;       // height above ground implied by distance and attitude [m]
  bool valid = false;
  // Horizontal run of the beam from the vehicle to the ground it met, world axes, from the
  // estimated attitude [m]: a tilted beam measures the ground beside the vehicle, not under it.
  Eigen::Vector2d ground_offset_W = Eigen::Vector2d::Zero();
};

/// Everything the autonomy may know about the vehicle, as of `stamp`.
struct VehicleTelemetry {
  TimeNs stamp = 0;
  PoseEstimate estimate;
  bool armed = false;
  FlightMode mode = FlightMode::kUnknown;
  LandedState landed = LandedState::kUnknown;
  BatteryStatus battery;
  ActuatorStatus actuators;
  LinkStatus link;
  RangeReading range;
};

/// A point cloud from structure-from-motion / stereo, in the camera frame (x right, y down,
/// z forward: OpenCV's convention), with the estimated camera pose when it was taken.
struct DepthFrame {
  TimeNs stamp = 0;
  Eigen::Vector3d p_WC = Eigen::Vector3d::Zero();            // camera position, estimated [m]
  Eigen::Quaterniond q_WC = Eigen::Quaterniond::Identity();  // camera to world, estimated
  std::vector<Eigen::Vector3f> points_C;                     // [m]
  float range_sigma_per_m = 0.0F;  // depth noise grows with range: sigma = k * range^2 [1/m]
};

/// Setpoint to the flight controller in OFFBOARD mode (SET_POSITION_TARGET_LOCAL_NED).
struct Setpoint {
  enum class Type : std::uint8_t {
    kPosition,             // p_W and yaw
    kVelocity,             // v_W and yaw
    kPositionXyVelocityZ,  // p_W.x/y, v_W.z and yaw (the paper's takeoff control)
  };
  Type type = Type::kPosition;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // [m]
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  // [m/s]
  double yaw = 0.0;                               // heading, ENU (0 = east, CCW) [rad]
};

/// The autonomy's only window on the vehicle: telemetry in, commands out, and the clock.
///
/// Commands are requests: their effect shows up later in telemetry (mode, armed, landed), as
/// on a real PX4 link. A command returns false when it could not even be sent.
class Connector {
 public:
  Connector() = default;
  Connector(const Connector&) = delete;
  Connector& operator=(const Connector&) = delete;
  Connector(Connector&&) = delete;
  Connector& operator=(Connector&&) = delete;
  virtual ~Connector() = default;

  /// Current time on the Connector's clock [ns].
  [[nodiscard]] virtual TimeNs now() const = 0;
  /// Latest telemetry.
  [[nodiscard]] virtual const VehicleTelemetry& telemetry() const = 0;

  virtual bool request_mode(FlightMode mode) = 0;
  virtual bool arm() = 0;
  virtual bool disarm() = 0;
  /// Streams a setpoint; in OFFBOARD the flight controller follows the latest one.
  virtual bool send_setpoint(const Setpoint& setpoint) = 0;
  /// Takes the newest depth frame that arrived since the last call; false if none.
  virtual bool poll_depth_frame(DepthFrame* frame) = 0;
  /// Where the orbital map the mission was planned on has no data (autonomy/prior_map.hpp),
  /// in this Connector's frame; nullptr when there is no such map (nothing is kept out).
  [[nodiscard]] virtual const PriorMap* prior_map() const { return nullptr; }
};

}  // namespace msh::autonomy
