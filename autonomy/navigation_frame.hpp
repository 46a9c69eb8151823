#pragma once
// The autonomy's navigation frame: the estimator's frame while its position can be trusted, a
// dead-reckoned frame after it cannot.
//
// A diverging VIO (the estimator `degraded` fault; xVIO losing its features) typically keeps a
// good velocity estimate while its position runs away: the filter's velocity is observed by
// every frame pair, its position only by the map it has drifted off. From the first step at
// which the position stops being trusted (the PositionTrusted criterion: estimate valid and
// confidence >= autonomy.nodes.min_confidence), while the vehicle is armed, the frame
// switches for good:
//
//   p_dr(t0) = p_est(t0),   p_dr += (v_est(k-1) + v_est(k)) / 2 * dt  at each new telemetry stamp
//
// and everything the autonomy sees or sends goes through it:
//   - telemetry(): estimate.p_W = p_dr, estimate.dead_reckoned = true while within budget
//     (position_trusted() passes on it), estimate.position_sigma = the dead-reckoning sigma;
//     confidence / innovation stay the estimator's own (HealthCheck stays honest);
//   - send_setpoint(): p_W + (p_est - p_dr), recomputed from the latest telemetry at every
//     setpoint, so the flight controller (which flies on p_est) goes where the autonomy means
//     in the dead-reckoned frame while the offset grows; velocities are unchanged;
//   - poll_depth_frame(): p_WC + (p_dr - p_est) at the frame's stamp (a short history of
//     offsets), frames stamped before the switch are dropped (they carry the part of the
//     drift that accumulated before it was detected, at an unknown rate).
// The Coordinator clears the landing-site map at the switch (switched() is true for that one
// update), so only frames consistent with p_dr make sites.
//
// Budget: dead reckoning is trusted for max_s after the switch. The reported sigma is
// sigma_est(t0) + velocity_sigma * (t - t0): a velocity-bias model (white velocity noise
// integrates to far less, 0.01 m/s at 30 Hz gives ~2 mm/sqrt(s)). With the defaults (60 s,
// 0.05 m/s, a VIO velocity bias of a few cm/s) it is at most 3 m after an emergency descent
// from 100 m at 1.2 m/s plus the flight to a site; what matters for landing is the error
// between a site's detection and its reaching (both in the same frame, seconds apart). Past
// the budget, or once the estimate turns invalid (no velocity to integrate; the frame stays
// frozen and never trusted again), the frame is kept for consistency (setpoints and the map
// stay in it) but no longer trusted.
//
// Deterministic: a function of the telemetry stream only. No allocation per step.
#include <array>
#include <cstddef>

#include <Eigen/Core>

#include "autonomy/connector.hpp"
#include "autonomy/params.hpp"

namespace msh::autonomy {

/// Dead-reckoning settings (parameters `autonomy.dead_reckoning.*`).
struct DeadReckoningConfig {
  bool enabled = true;           // switch to dead reckoning when the position is not trusted
  double max_s = 60.0;           // trusted this long after the switch [s]
  double velocity_sigma = 0.05;  // velocity error assumed for the sigma growth [m/s]

  /// Declares `autonomy.dead_reckoning.{enabled,max_s,velocity_sigma}`.
  static void declare_parameters(ParameterServer* params);
  /// Reads them back.
  [[nodiscard]] static DeadReckoningConfig from_params(const ParameterServer& params);
};

/// A Connector seen through the navigation frame (see above). Wraps `inner`, which must
/// outlive it. Call update() once per autonomy step, before anything reads telemetry().
class NavigationFrame final : public Connector {
 public:
  NavigationFrame(Connector& inner, const DeadReckoningConfig& config, double min_confidence);

  /// Reads the inner telemetry; switches to dead reckoning when due; integrates.
  void update();

  [[nodiscard]] TimeNs now() const override { return inner_.now(); }
  [[nodiscard]] const VehicleTelemetry& telemetry() const override { return tm_; }
  bool request_mode(FlightMode mode) override { return inner_.request_mode(mode); }
  bool arm() override { return inner_.arm(); }
  bool disarm() override { return inner_.disarm(); }
  bool send_setpoint(const Setpoint& setpoint) override;
  bool poll_depth_frame(DepthFrame* frame) override;
  [[nodiscard]] const PriorMap* prior_map() const override { return inner_.prior_map(); }

  /// True once the frame is dead-reckoned (latched).
  [[nodiscard]] bool dead_reckoning() const { return active_; }
  /// True while dead reckoning is within its budget.
  [[nodiscard]] bool trusted() const { return active_ && trusted_; }
  /// True when the latest update() made the switch.
  [[nodiscard]] bool switched() const { return switched_; }
  /// When the switch happened (telemetry stamp) [ns]; -1 before.
  [[nodiscard]] TimeNs switched_at() const { return switched_at_; }
  /// p_est - p_dr: what a position in the navigation frame needs added to be the flight
  /// controller's (zero before the switch) [m].
  [[nodiscard]] Eigen::Vector3d offset() const { return offset_; }
  /// The connector it wraps.
  [[nodiscard]] Connector& inner() { return inner_; }

 private:
  struct Stamped {
    TimeNs stamp = 0;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  };
  static constexpr std::size_t kHistory = 32;

  Connector& inner_;
  DeadReckoningConfig config_;
  double min_confidence_;
  VehicleTelemetry tm_;
  Eigen::Vector3d p_dr_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_last_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d offset_ = Eigen::Vector3d::Zero();
  double sigma0_ = 0.0;
  TimeNs last_stamp_ = 0;
  TimeNs switched_at_ = -1;
  std::array<Stamped, kHistory> history_{};
  std::size_t history_count_ = 0;
  std::size_t history_head_ = 0;  // next slot to write
  bool active_ = false;
  bool trusted_ = false;
  bool lost_ = false;  // the estimate went invalid while dead reckoning: never trusted again
  bool switched_ = false;
};

}  // namespace msh::autonomy
