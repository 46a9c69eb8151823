#include "vehicle/range_finder.hpp"

#include <cmath>

namespace msh::vehicle {

RangeFinder::RangeFinder(const LrfParams& params, std::uint64_t seed)
    : params_(params), rng_(seed), beam_B_(std::sin(params.tilt), 0.0, -std::cos(params.tilt)) {}

LrfReading RangeFinder::sample(const TruthState& truth, const StateEstimate& estimate,
                               const terrain::RayCaster& caster, const FaultTable& faults) {
  const engine::SimTime now = truth.stamp;
  const bool has_faults = !faults.empty();
  LrfReading r;
  r.stamp = now;
  const Eigen::Vector3d origin = truth.p_W + truth.q_WB * params_.position_B;
  const Eigen::Vector3d dir = truth.q_WB * beam_B_;
  const terrain::RayHit hit = caster.cast(origin, dir, params_.max_range);
  double dropout = params_.dropout_probability;
  if (has_faults) {
    if (const Fault* f = faults.active(FaultComponent::kLrf, FaultType::kDegraded, -1, now)) {
      dropout = f->magnitude;
    }
  }
  // Draw the noise and dropout every sample, hit or not, so the stream stays aligned.
  const double n = rng_.normal();
  const bool drop = rng_.bernoulli(dropout);
  if (hit.hit && hit.distance >= params_.min_range && hit.distance <= params_.max_range && !drop) {
    double sigma = params_.noise_sigma + params_.noise_per_m * hit.distance;
    double bias = 0.0;
    if (has_faults) {
      if (const Fault* f = faults.active(FaultComponent::kLrf, FaultType::kNoisy, -1, now)) {
        sigma = std::hypot(sigma, f->magnitude);
      }
      if (const Fault* f = faults.active(FaultComponent::kLrf, FaultType::kOffset, -1, now)) {
        bias = f->magnitude;
      }
    }
    r.distance = hit.distance + bias + sigma * n;
    r.valid = r.distance >= params_.min_range && r.distance <= params_.max_range;
    if (!r.valid) r.distance = 0.0;
  }
  // Booting (LrfParams::startup_time): no reading yet, though the draws above keep the stream.
  if (!started_) {
    started_ = true;
    start_ = now;
  }
  if ((now - start_).seconds() < params_.startup_time) {
    r.valid = false;
    r.distance = 0.0;
  }
  if (r.valid) {
    const Eigen::Vector3d beam_W = estimate.q_WB * beam_B_;
    r.agl = r.distance * -beam_W.z();
    r.ground_offset_W = r.distance * beam_W.head<2>();
  }
  history_[head_] = r;
  head_ = (head_ + 1) % kHistory;
  if (size_ < kHistory) ++size_;

  if (has_faults) {
    if (const Fault* f = faults.active(FaultComponent::kLrf, FaultType::kDelayed, -1, now)) {
      const engine::SimTime want = now - engine::SimTime::from_seconds(f->magnitude);
      for (std::size_t k = 1; k <= size_; ++k) {
        const LrfReading& h = history_[(head_ + kHistory - k) % kHistory];
        r = h;
        if (h.stamp <= want) break;
      }
      r.stamp = now;
    }
    if (faults.active(FaultComponent::kLrf, FaultType::kStuck, -1, now)) {
      if (!stuck_latched_)
        stuck_latched_ = true;
      else
        r = last_;
      r.stamp = now;
    } else {
      stuck_latched_ = false;
    }
    if (faults.active(FaultComponent::kLrf, FaultType::kOff, -1, now)) {
      r.valid = false;
      r.distance = 0.0;
      r.agl = 0.0;
    }
  }
  last_ = r;
  return r;
}

}  // namespace msh::vehicle
