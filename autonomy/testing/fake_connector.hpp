#pragma once
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "autonomy/connector.hpp"
#include "config/limits.hpp"

namespace msh::autonomy::testing {

/// Behaviour of the FakeConnector's tiny vehicle (PX4-like limits; defaults are typical of
/// PX4 multicopter parameters, see each field).
struct FakeVehicleConfig {
  double max_speed_h = 5.0;          // horizontal speed limit [m/s] (PX4 MPC_XY_VEL_MAX-like)
  double max_speed_up = 2.0;         // climb limit [m/s] (PX4 MPC_Z_VEL_MAX_UP default 3)
  double max_speed_down = 1.5;       // descent limit [m/s] (PX4 MPC_Z_VEL_MAX_DN default 1.5)
  double land_speed = 0.7;           // AUTO.LAND descent [m/s] (PX4 MPC_LAND_SPEED default 0.7)
  double position_gain = 1.0;        // P gain position -> velocity [1/s]
  double disarm_after_land_s = 2.0;  // auto-disarm delay (PX4 COM_DISARM_LAND default 2 s)
  double offboard_stream_s = 0.5;    // setpoints needed within this age to enter OFFBOARD [s]
                                     // (PX4 COM_OF_LOSS_T default 0.5 s)
  double soc_drain_per_s = 0.0;      // state-of-charge drain while armed [1/s]
  double ground_z = 0.0;             // flat ground height [m]
};

/// A scripted Connector for tests: a kinematic point vehicle that follows OFFBOARD setpoints
/// within speed limits, lands in AUTO.LAND, holds position otherwise, and honours modes and
/// arming like PX4 (OFFBOARD needs a recent setpoint stream; arming needs the ground and a
/// mode that allows it; auto-disarm after landing). Time advances only through advance() /
/// advance_to(); scripted actions run at their time. Every command is logged.
class FakeConnector final : public Connector {
 public:
  /// Starts on the ground at the origin, disarmed, in POSITION mode, battery full, link up.
  explicit FakeConnector(const FakeVehicleConfig& config = {});

  [[nodiscard]] TimeNs now() const override { return now_; }
  [[nodiscard]] const VehicleTelemetry& telemetry() const override { return tm_; }
  bool request_mode(FlightMode mode) override;
  bool arm() override;
  bool disarm() override;
  bool send_setpoint(const Setpoint& setpoint) override;
  bool poll_depth_frame(DepthFrame* frame) override;

  /// Integrates the vehicle up to `t` in steps of at most `dt` (runs due scripted actions).
  void advance_to(TimeNs t, TimeNs dt = 10'000'000);
  /// advance_to(now() + dt_total).
  void advance(TimeNs dt_total) { advance_to(now_ + dt_total); }
  /// Runs `action` once the clock reaches `t` (in time order, then insertion order).
  void at(TimeNs t, std::function<void(FakeConnector&)> action);

  /// Direct access for scripting (battery, estimate quality, link, ...).
  VehicleTelemetry& mutable_telemetry() { return tm_; }
  /// Makes the next requests of this kind fail (refused by the "flight controller").
  void set_refuse_arm(bool refuse) { refuse_arm_ = refuse; }
  /// Makes mode requests for `mode` be refused.
  void set_refuse_mode(FlightMode mode, bool refuse);
  /// Rotor `rotor` spins at `factor` x its command from now on (1 = healthy, 0 = dead).
  void set_rotor_factor(int rotor, double factor) {
    rotor_factor_.at(static_cast<std::size_t>(rotor)) = factor;
  }
  /// Reports the rotors' commanded speeds while true (over MAVLink they are not: 0 = unknown).
  void set_report_rotor_commands(bool report) { report_commands_ = report; }
  /// The range finder gives no reading while false.
  void set_range_valid(bool valid) { range_valid_ = valid; }
  /// Queues a depth frame for poll_depth_frame.
  void push_depth_frame(DepthFrame frame) { frames_.push_back(std::move(frame)); }
  /// Every command received, e.g. "mode Offboard", "arm", "setpoint pos 0 0 5".
  [[nodiscard]] const std::vector<std::string>& command_log() const { return log_; }
  /// Number of setpoints received.
  [[nodiscard]] long setpoints() const { return setpoint_count_; }
  /// The latest setpoint received (in any mode).
  [[nodiscard]] const Setpoint& last_setpoint() const { return received_; }
  /// The configuration.
  [[nodiscard]] const FakeVehicleConfig& config() const { return config_; }

 private:
  void integrate(double dt_s);
  void run_due_actions();

  struct Scripted {
    TimeNs t = 0;
    long seq = 0;
    std::function<void(FakeConnector&)> action;
  };

  FakeVehicleConfig config_;
  VehicleTelemetry tm_;
  TimeNs now_ = 0;
  Setpoint setpoint_;           // what the vehicle follows
  Setpoint received_;           // latest setpoint received
  Setpoint offboard_setpoint_;  // latest setpoint received outside OFFBOARD
  TimeNs last_setpoint_ = -1;
  TimeNs landed_since_ = -1;
  bool refuse_arm_ = false;
  bool range_valid_ = true;
  bool report_commands_ = true;
  std::array<double, config::kMaxRotors> rotor_factor_ = {1, 1, 1, 1, 1, 1, 1, 1};
  std::vector<FlightMode> refused_modes_;
  std::vector<DepthFrame> frames_;
  std::vector<Scripted> script_;
  long script_seq_ = 0;
  long setpoint_count_ = 0;
  std::vector<std::string> log_;
};

/// Name of a flight mode ("Offboard", "AutoLand", ...).
const char* flight_mode_name(FlightMode mode);

}  // namespace msh::autonomy::testing
