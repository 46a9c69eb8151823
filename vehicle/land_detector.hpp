#pragma once
#include <Eigen/Core>

#include "vehicle/vehicle_params.hpp"

namespace msh::vehicle {

/// Multicopter land detector after PX4's MulticopterLandDetector: three nested conditions,
/// each with its own hysteresis, all from the estimate and the commanded thrust (a real flight
/// controller has no touch sensor):
///  - ground contact: little vertical speed (< LNDMC_Z_VEL_MAX) while the commanded thrust is
///    well below hover (something else carries the weight), for trigger_time / 3;
///  - maybe landed: ground contact, thrust at the low-thrust level and no rotation, for
///    trigger_time / 3;
///  - landed: maybe landed and little horizontal speed (< LNDMC_XY_VEL_MAX), for trigger_time.
/// Leaving any state is immediate. Disarmed means landed.
class LandDetector {
 public:
  explicit LandDetector(const ControllerParams& params);
  /// thrust_fraction = commanded collective thrust / hover thrust [-].
  void update(double dt, bool armed, const Eigen::Vector3d& v_W, const Eigen::Vector3d& omega_B,
              double thrust_fraction);
  /// Forces the landed state (initial condition on the ground).
  void reset_landed(bool landed);
  [[nodiscard]] bool ground_contact() const { return ground_contact_; }
  [[nodiscard]] bool maybe_landed() const { return maybe_landed_; }
  [[nodiscard]] bool landed() const { return landed_; }

 private:
  ControllerParams params_;
  double t_contact_ = 0.0;  // time each condition has held [s]
  double t_maybe_ = 0.0;
  double t_landed_ = 0.0;
  bool ground_contact_ = true;
  bool maybe_landed_ = true;
  bool landed_ = true;
};

}  // namespace msh::vehicle
