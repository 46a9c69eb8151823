#include "vehicle/wind_model.hpp"

#include <cmath>

namespace msh::vehicle {

WindModel::WindModel(const WindParams& params, std::uint64_t seed)
    : params_(params), rng_(seed), wind_W_(params.mean_W) {}

const Eigen::Vector3d& WindModel::step(double dt) {
  if (params_.gust_sigma <= 0.0) {
    wind_W_ = params_.mean_W;
    return wind_W_;
  }
  if (dt != cached_dt_) {
    // Exact discretisation of dg = -g/tau dt + sigma sqrt(2/tau) dW: stationary variance sigma^2.
    cached_dt_ = dt;
    phi_ = std::exp(-dt / params_.gust_time_constant);
    drive_ = params_.gust_sigma * std::sqrt(1.0 - phi_ * phi_);
  }
  for (int i = 0; i < 3; ++i)
    gust_W_[i] = phi_ * gust_W_[i] + drive_ * rng_.normal();
  wind_W_ = params_.mean_W + gust_W_;
  return wind_W_;
}

}  // namespace msh::vehicle
