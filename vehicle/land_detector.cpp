#include "vehicle/land_detector.hpp"

#include <cmath>

namespace msh::vehicle {

LandDetector::LandDetector(const ControllerParams& params) : params_(params) {}

void LandDetector::reset_landed(bool landed) {
  ground_contact_ = maybe_landed_ = landed_ = landed;
  t_contact_ = t_maybe_ = t_landed_ = 0.0;
}

void LandDetector::update(double dt, bool armed, const Eigen::Vector3d& v_W,
                          const Eigen::Vector3d& omega_B, double thrust_fraction) {
  if (!armed) {
    reset_landed(true);
    return;
  }
  // Thresholds: PX4 LNDMC_Z_VEL_MAX, LNDMC_XY_VEL_MAX, LNDMC_ROT_MAX (20 deg/s), low thrust as
  // a fraction of hover thrust; "well below hover" for ground contact is 0.7 of hover.
  constexpr double kRotMax = 0.349;  // 20 deg/s [rad/s]
  const bool contact_cond = std::fabs(v_W.z()) < params_.land_vz_max && thrust_fraction < 0.7;
  const bool maybe_cond =
      contact_cond && thrust_fraction < params_.land_low_thrust && omega_B.norm() < kRotMax;
  const bool landed_cond = maybe_cond && v_W.head<2>().norm() < params_.land_vxy_max;
  const double t3 = params_.land_trigger_time / 3.0;
  t_contact_ = contact_cond ? t_contact_ + dt : 0.0;
  t_maybe_ = maybe_cond ? t_maybe_ + dt : 0.0;
  t_landed_ = landed_cond ? t_landed_ + dt : 0.0;
  ground_contact_ = contact_cond && (ground_contact_ || t_contact_ >= t3);
  maybe_landed_ = maybe_cond && (maybe_landed_ || t_maybe_ >= t3);
  landed_ = landed_cond && (landed_ || t_landed_ >= params_.land_trigger_time);
}

}  // namespace msh::vehicle
