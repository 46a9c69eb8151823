#pragma once
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "engine/rng.hpp"
#include "terrain/ray_caster.hpp"
#include "vehicle/fault_table.hpp"
#include "vehicle/vehicle_params.hpp"
#include "vehicle/vehicle_state.hpp"

namespace msh::vehicle {

/// A depth point cloud as a structure-from-motion module outputs it: points in the camera
/// frame (OpenCV: x right, y down, z forward), tagged with the ESTIMATED camera pose.
struct DepthCloud {
  engine::SimTime stamp;
  Eigen::Vector3d p_WC = Eigen::Vector3d::Zero();            // estimated [m]
  Eigen::Quaterniond q_WC = Eigen::Quaterniond::Identity();  // camera to world, estimated
  std::vector<Eigen::Vector3f> points_C;                     // [m]
  float range_sigma_per_m = 0.0F;                            // sigma = k * range^2 [1/m]
};

/// Pinhole depth camera (OpenCV intrinsics fx, fy, cx, cy) looking along body +x tilted down
/// by `tilt`. Rays through every pixel are cast from the TRUE camera pose; each hit becomes a
/// point with depth noise growing with range squared (stereo / SfM triangulation error), and
/// random holes. The frame carries the estimated pose, so estimator drift shows up as map
/// misregistration, as it does on the vehicle.
class DepthCamera {
 public:
  DepthCamera(const CameraParams& params, std::uint64_t seed);
  /// Takes one frame into *out; false when the camera produced nothing (off).
  bool capture(const TruthState& truth, const StateEstimate& estimate,
               const terrain::RayCaster& caster, const FaultTable& faults, DepthCloud* out);
  /// Camera-to-body rotation.
  [[nodiscard]] const Eigen::Matrix3d& r_BC() const { return r_BC_; }

 private:
  CameraParams params_;
  engine::Rng rng_;
  Eigen::Matrix3d r_BC_ = Eigen::Matrix3d::Identity();
  std::vector<Eigen::Vector3d> rays_C_;  // unit rays through the pixels, camera frame
  std::vector<Eigen::Vector3d> rays_W_;  // scratch
  std::vector<terrain::RayHit> hits_;    // scratch
  DepthCloud last_;
  bool has_last_ = false;
};

}  // namespace msh::vehicle
