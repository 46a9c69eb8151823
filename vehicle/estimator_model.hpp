#pragma once
#include <array>

#include "engine/rng.hpp"
#include "vehicle/fault_table.hpp"
#include "vehicle/vehicle_params.hpp"
#include "vehicle/vehicle_state.hpp"

namespace msh::vehicle {

/// Error model of a visual-inertial estimator (xVIO, Delaune et al. 2021) with map-based
/// localisation fixes: estimate = truth + error, where the horizontal error is a random walk in
/// the distance flown (the integral of the visual-odometry displacement noise), bounded by
/// periodic map-based fixes that reset it to a small residual. Attitude and body rates come
/// from the IMU (truth here: gravity keeps tilt observable; yaw drift is folded into position
/// drift).
///
/// What the estimator reports about itself comes from its measurements, never from its true
/// error: position_sigma from the distance it measured, and the innovation statistic from the
/// disagreement between the inertial prediction and the visual measurement of each
/// displacement (and the map-fix residuals). After power-on it reports no valid state for
/// `init_time` (its static initialisation). A divergence fault corrupts the inertial
/// prediction, so it shows in the innovation; freeze, noise, delay and loss act on the output.
class EstimatorModel {
 public:
  EstimatorModel(const EstimatorParams& params, std::uint64_t seed);

  /// Advances the error model to truth.stamp and computes the estimate.
  void step(const TruthState& truth, const FaultTable& faults);
  /// The latest estimate (with faults applied).
  [[nodiscard]] const StateEstimate& estimate() const { return out_; }
  /// The error state before faults are applied: estimate.p_W - truth.p_W [m].
  [[nodiscard]] const Eigen::Vector3d& error() const { return error_; }
  /// Distance flown since start [m].
  [[nodiscard]] double distance_flown() const { return distance_; }
  /// Number of map-based localisation fixes so far.
  [[nodiscard]] int fix_count() const { return fix_count_; }

 private:
  static constexpr std::size_t kHistory = 512;
  void update(const TruthState& truth, double dt_update, const FaultTable& faults);

  EstimatorParams params_;
  engine::Rng rng_;
  Eigen::Vector3d error_ = Eigen::Vector3d::Zero();       // [m]
  Eigen::Vector3d vel_noise_ = Eigen::Vector3d::Zero();   // [m/s]
  Eigen::Vector3d divergence_ = Eigen::Vector3d::Zero();  // accumulated divergence [m]
  Eigen::Vector3d divergence_dir_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d extra_noise_ = Eigen::Vector3d::Zero();  // [m]
  Eigen::Vector3d last_p_ = Eigen::Vector3d::Zero();
  double var_axis_ = 0.0;  // per horizontal axis [m^2]
  /// Time constant of the innovation window [s].
  static constexpr double kInnovationWindow = 1.0;
  Eigen::Vector2d residual_sum_ = Eigen::Vector2d::Zero();  // inertial - visual, windowed [m]
  double residual_var_ = 0.0;  // its variance, from the filter's noise model [m^2]
  double innovation_ = 0.0;
  double distance_ = 0.0;      // [m]
  double since_update_ = 0.0;  // [s]
  double since_fix_ = 0.0;     // [s]
  int fix_count_ = 0;
  bool started_ = false;
  bool frozen_latched_ = false;
  engine::SimTime last_stamp_;
  engine::SimTime start_stamp_;  // first step: the initialisation starts [s]
  StateEstimate out_;
  StateEstimate frozen_;
  std::array<StateEstimate, kHistory> history_ = {};
  std::size_t history_head_ = 0;
  std::size_t history_size_ = 0;
};

}  // namespace msh::vehicle
