#pragma once
#include <Eigen/Core>

#include "engine/rng.hpp"
#include "vehicle/vehicle_params.hpp"

namespace msh::vehicle {

/// Wind at the vehicle: a mean plus per-axis first-order Gauss-Markov gusts (the discrete form
/// of a Dryden-like shaping filter), driven by the trial's wind stream.
class WindModel {
 public:
  WindModel(const WindParams& params, std::uint64_t seed);
  /// Advances the gust state by dt [s] and returns the wind velocity, world [m/s].
  const Eigen::Vector3d& step(double dt);
  [[nodiscard]] const Eigen::Vector3d& wind_W() const { return wind_W_; }

 private:
  WindParams params_;
  engine::Rng rng_;
  Eigen::Vector3d gust_W_ = Eigen::Vector3d::Zero();  // [m/s]
  Eigen::Vector3d wind_W_ = Eigen::Vector3d::Zero();  // [m/s]
  double cached_dt_ = -1.0;
  double phi_ = 0.0;    // exp(-dt / tau)
  double drive_ = 0.0;  // sigma sqrt(1 - phi^2)
};

}  // namespace msh::vehicle
