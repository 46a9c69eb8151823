#include "vehicle/depth_camera.hpp"

#include <cmath>

namespace msh::vehicle {

DepthCamera::DepthCamera(const CameraParams& params, std::uint64_t seed)
    : params_(params), rng_(seed) {
  // Camera axes in the body frame (FLU): z_C forward along body +x tilted down by `tilt`,
  // x_C to the right (body -y), y_C = z_C x x_C (down-ish).
  const double c = std::cos(params.tilt);
  const double s = std::sin(params.tilt);
  const Eigen::Vector3d z_c(c, 0.0, -s);
  const Eigen::Vector3d x_c(0.0, -1.0, 0.0);
  r_BC_.col(0) = x_c;
  r_BC_.col(1) = z_c.cross(x_c);
  r_BC_.col(2) = z_c;
  rays_C_.reserve(static_cast<std::size_t>(params.width * params.height));
  for (int v = 0; v < params.height; ++v) {
    for (int u = 0; u < params.width; ++u) {
      rays_C_.push_back(
          Eigen::Vector3d((u - params.cx) / params.fx, (v - params.cy) / params.fy, 1.0)
              .normalized());
    }
  }
  rays_W_.resize(rays_C_.size());
  hits_.resize(rays_C_.size());
}

bool DepthCamera::capture(const TruthState& truth, const StateEstimate& estimate,
                          const terrain::RayCaster& caster, const FaultTable& faults,
                          DepthCloud* out) {
  const engine::SimTime now = truth.stamp;
  double holes = params_.hole_probability;
  double noise_scale = 1.0;
  if (!faults.empty()) {
    if (faults.active(FaultComponent::kCamera, FaultType::kOff, -1, now)) return false;
    if (faults.active(FaultComponent::kCamera, FaultType::kStuck, -1, now) && has_last_) {
      *out = last_;
      out->stamp = now;
      return true;
    }
    if (const Fault* f = faults.active(FaultComponent::kCamera, FaultType::kDegraded, -1, now)) {
      holes = f->magnitude;
    }
    if (const Fault* f = faults.active(FaultComponent::kCamera, FaultType::kNoisy, -1, now)) {
      noise_scale = 1.0 + f->magnitude;
    }
  }
  const Eigen::Matrix3d r_WC = truth.q_WB.toRotationMatrix() * r_BC_;
  const Eigen::Vector3d p_WC = truth.p_W + truth.q_WB * params_.position_B;
  for (std::size_t i = 0; i < rays_C_.size(); ++i)
    rays_W_[i] = r_WC * rays_C_[i];
  caster.cast_batch(p_WC, rays_W_, params_.max_range, hits_);

  out->stamp = now;
  out->p_WC = estimate.p_W + estimate.q_WB * params_.position_B;
  out->q_WC = Eigen::Quaterniond(estimate.q_WB.toRotationMatrix() * r_BC_);
  out->range_sigma_per_m =
      static_cast<float>(params_.range_sigma_per_m);  // nominal: SfM does not know
  const double k = params_.range_sigma_per_m * noise_scale;
  // At most one point per pixel: written in place, then cut to the count.
  auto& pts = out->points_C;
  pts.resize(rays_C_.size());
  std::size_t m = 0;
  for (std::size_t i = 0; i < rays_C_.size(); ++i) {
    // Two draws per pixel whatever happens, so the stream does not depend on the terrain.
    const bool hole = rng_.bernoulli(holes);
    const double n = rng_.normal();
    if (!hits_[i].hit || hole) continue;
    const double range = hits_[i].distance;
    const double noisy = range + k * range * range * n;
    if (noisy <= 0.0) continue;
    pts[m++] = (rays_C_[i] * noisy).cast<float>();
  }
  pts.resize(m);
  last_ = *out;
  has_last_ = true;
  return true;
}

}  // namespace msh::vehicle
