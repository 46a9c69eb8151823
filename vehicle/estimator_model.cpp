#include "vehicle/estimator_model.hpp"

#include <cmath>

namespace msh::vehicle {

EstimatorModel::EstimatorModel(const EstimatorParams& params, std::uint64_t seed)
    : params_(params), rng_(seed), var_axis_(params.initial_sigma * params.initial_sigma) {}

void EstimatorModel::update(const TruthState& truth, double dt_update, const FaultTable& faults) {
  const engine::SimTime now = truth.stamp;
  // Drift: a random walk in the distance flown, sigma^2 = k^2 d per horizontal axis.
  const double d = (truth.p_W - last_p_).norm();
  last_p_ = truth.p_W;
  distance_ += d;
  const double s = params_.drift_per_sqrt_m * std::sqrt(d);
  error_.x() += s * rng_.normal();
  error_.y() += s * rng_.normal();
  error_.z() += s * params_.vertical_drift_ratio * rng_.normal();
  var_axis_ += params_.drift_per_sqrt_m * params_.drift_per_sqrt_m * d;
  for (int i = 0; i < 3; ++i)
    vel_noise_[i] = params_.velocity_noise * rng_.normal();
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
    divergence_ += divergence_dir_ * (f->magnitude * dt_update);
    innovation_ = std::max(innovation_, divergence_.norm() / std::sqrt(var_axis_));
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
  e.confidence = std::exp(-e.position_sigma / params_.confidence_sigma) /
                 (1.0 + std::max(0.0, innovation_ - 3.0));
  e.valid = true;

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
