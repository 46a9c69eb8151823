#include "vehicle/rotor_model.hpp"

#include <cmath>
#include <numbers>

namespace msh::vehicle {

RotorModel::RotorModel(const RotorAeroParams& p) : params_(p) {
  area_ = std::numbers::pi * p.radius * p.radius;
  thrust_factor_ = p.thrust_coefficient * area_ * p.radius * p.radius;
  profile_factor_ =
      p.solidity * p.profile_drag_coefficient / 8.0 * area_ * p.radius * p.radius * p.radius;
}

double RotorModel::speed_for_thrust(double thrust, double rho) const {
  if (thrust <= 0.0 || rho <= 0.0) return 0.0;
  return std::sqrt(thrust / (thrust_factor_ * rho));
}

double RotorModel::induced_power(double thrust, double rho) const {
  if (thrust <= 0.0 || rho <= 0.0) return 0.0;
  return params_.induced_power_factor * thrust * std::sqrt(thrust) / std::sqrt(2.0 * rho * area_);
}

double RotorModel::profile_power(double omega, double rho) const {
  const double w = std::fabs(omega);
  return profile_factor_ * rho * w * w * w;
}

double RotorModel::torque(double omega, double rho) const {
  if (omega <= 1e-6) return 0.0;
  return aero_power(omega, rho) / omega;
}

}  // namespace msh::vehicle
