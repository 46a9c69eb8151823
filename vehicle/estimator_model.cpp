#include "vehicle/estimator_model.hpp"

#include <cmath>

namespace msh::vehicle {

EstimatorModel::EstimatorModel(const EstimatorParams& params, std::uint64_t seed)
    : params_(params), rng_(seed), var_axis_(params.initial_sigma * params.initial_sigma) {}

void EstimatorModel::update(const TruthState& truth, double dt_update, const FaultTable& faults) {
  const engine::SimTime now = truth.stamp;
  // Visual odometry: the camera's feature tracks measure the displacement since the last
  // update, with an error of sigma^2 = k^2 d per horizontal axis (d the distance moved). The
  // truth enters only here, as what the camera sees. The filter integrates the measured
  // displacement, so its position error is a random walk in the distance flown.
  const Eigen::Vector3d dp_true = truth.p_W - last_p_;
  last_p_ = truth.p_W;
  const double s = params_.drift_per_sqrt_m * std::sqrt(dp_true.norm());
  Eigen::Vector3d vo_noise;
  vo_noise.x() = s * rng_.normal();
  vo_noise.y() = s * rng_.normal();
  vo_noise.z() = s * params_.vertical_drift_ratio * rng_.normal();
  error_ += vo_noise;
  const Eigen::Vector3d dp_measured = dp_true + vo_noise;
  // The filter's own bookkeeping runs on what it measured, never on the truth.
  const double d = dp_measured.norm();
  distance_ += d;
  var_axis_ += params_.drift_per_sqrt_m * params_.drift_per_sqrt_m * d;
  for (int i = 0; i < 3; ++i)
    vel_noise_[i] = params_.velocity_noise * rng_.normal();
  // The inertial prediction of the same displacement (IMU propagation, white velocity noise),
  // which a divergence (below) corrupts. Its disagreement with the visual measurement, summed
  // over a window of `kInnovationWindow` s and normalised by the filter's own variance of that
  // sum, is the innovation statistic the Healthguard reads.
  const double sigma_imu = params_.velocity_noise * dt_update;
  Eigen::Vector2d imu_noise;
  imu_noise.x() = sigma_imu * rng_.normal();
  imu_noise.y() = sigma_imu * rng_.normal();
  Eigen::Vector2d dp_predicted = dp_true.head<2>() + imu_noise;
  innovation_ = 0.0;

  // Map-based localisation fix: the error collapses to the fix residual.
  since_fix_ += dt_update;
  if (params_.fix_interval > 0.0 && since_fix_ >= params_.fix_interval) {
    since_fix_ = 0.0;
    ++fix_count_;
    const Eigen::Vector3d before = error_;
    const double fs = params_.fix_sigma;
    // One draw per statement (DESIGN.md): x, y, z in that order on every compiler.
    error_.x() = fs * rng_.normal();
    error_.y() = fs * rng_.normal();
    error_.z() = fs * params_.vertical_drift_ratio * rng_.normal();
    innovation_ = (before - error_).head<2>().norm() / std::sqrt(var_axis_ + fs * fs);
    var_axis_ = fs * fs;
  }

  // Divergence: the error runs away at `magnitude` m/s in a direction drawn at onset, while the
  // filter's own covariance barely notices; only the innovation tells.
  if (const Fault* f = faults.active(FaultComponent::kEstimator, FaultType::kDegraded, -1, now)) {
    if (divergence_dir_.squaredNorm() == 0.0) {
      const double a = rng_.uniform(0.0, 6.283185307179586);
      divergence_dir_ = Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    }
    const Eigen::Vector3d step = divergence_dir_ * (f->magnitude * dt_update);
    divergence_ += step;
    dp_predicted += step.head<2>();
  }
  const double forget = std::exp(-dt_update / kInnovationWindow);
  residual_sum_ = forget * residual_sum_ + (dp_predicted - dp_measured.head<2>());
  residual_var_ = forget * forget * residual_var_ + (s * s + sigma_imu * sigma_imu);
  if (residual_var_ > 0.0) {
    // Per axis a standard normal when prediction and measurement agree (a chi with two
    // degrees of freedom: above 5 with probability e^-12.5).
    innovation_ = std::max(innovation_, residual_sum_.norm() / std::sqrt(residual_var_));
  }
  if (const Fault* f = faults.active(FaultComponent::kEstimator, FaultType::kNoisy, -1, now)) {
    for (int i = 0; i < 3; ++i)
      extra_noise_[i] = f->magnitude * rng_.normal();
  } else {
    extra_noise_.setZero();
  }
}

void EstimatorModel::step(const TruthState& truth, const FaultTable& faults) {
  const engine::SimTime now = truth.stamp;
  if (!started_) {
    started_ = true;
    last_p_ = truth.p_W;
    last_stamp_ = now;
    start_stamp_ = now;
  }
  since_update_ += (now - last_stamp_).seconds();
  last_stamp_ = now;
  const double period = 1.0 / params_.update_rate;
  const bool updated = since_update_ >= period;
  if (updated) {
    update(truth, since_update_, faults);
    since_update_ = 0.0;
  }

  StateEstimate e;
  e.stamp = now;
  e.p_W = truth.p_W + error_ + divergence_ + extra_noise_;
  e.v_W = truth.v_W + vel_noise_;
  e.q_WB = truth.q_WB;
  e.omega_B = truth.omega_B;
  e.position_sigma = std::sqrt(2.0 * var_axis_);
  e.innovation = innovation_;
  // Confidence falls with the filter's own sigma, and with an innovation past the gate: a
  // chi with two degrees of freedom exceeds 5 with probability e^-12.5 (about once a day of
  // 30 Hz updates), so agreement between prediction and measurement never lowers it.
  constexpr double kInnovationGate = 5.0;
  e.confidence = std::exp(-e.position_sigma / params_.confidence_sigma) /
                 (1.0 + std::max(0.0, innovation_ - kInnovationGate));
  // No state before the static initialisation is over (EstimatorParams::init_time).
  e.valid = (now - start_stamp_).seconds() >= params_.init_time;
  if (!e.valid) e.confidence = 0.0;

  // Output history (one entry per estimator update) for the delayed-output fault.
  if (updated) {
    history_[history_head_] = e;
    history_head_ = (history_head_ + 1) % kHistory;
    if (history_size_ < kHistory) ++history_size_;
  }

  if (faults.empty()) {
    out_ = e;
    return;
  }
  if (const Fault* f = faults.active(FaultComponent::kEstimator, FaultType::kDelayed, -1, now)) {
    const engine::SimTime want = now - engine::SimTime::from_seconds(f->magnitude);
    for (std::size_t k = 1; k <= history_size_; ++k) {
      const StateEstimate& h = history_[(history_head_ + kHistory - k) % kHistory];
      e = h;
      if (h.stamp <= want) break;
    }
  }
  if (faults.active(FaultComponent::kEstimator, FaultType::kStuck, -1, now)) {
    if (!frozen_latched_) frozen_ = out_;
    frozen_latched_ = true;
    e = frozen_;
  } else {
    frozen_latched_ = false;
  }
  if (faults.active(FaultComponent::kEstimator, FaultType::kOff, -1, now)) {
    e.valid = false;
    e.confidence = 0.0;
  }
  out_ = e;
}

}  // namespace msh::vehicle
