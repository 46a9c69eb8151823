#pragma once
#include <string>

#include <Eigen/Core>

#include "autonomy/connector.hpp"

namespace msh::autonomy::lsd {

/// A landing site maintained by the Landing Site Manager (world frame ENU).
struct LandingSite {
  int id = 0;                                          // unique, never reused [-]
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // centre, on the fitted ground plane [m]
  double clearance = 0.0;    // distance to the nearest unsafe / unknown cell [m]
  double slope = 0.0;        // ground slope over the footprint [rad]
  double roughness = 0.0;    // RMS residual of the footprint plane [m]
  double rock_height = 0.0;  // largest step in the footprint [m]
  double sigma = 0.0;        // RMS height uncertainty over the footprint [m]
  double confidence = 0.0;   // [0..1], from clearance, slope, roughness, uncertainty
  TimeNs first_seen = 0;     // [ns]
  TimeNs last_seen = 0;      // last frame that confirmed it [ns]
  int detections = 0;        // frames that confirmed it [-]
};

/// Result of the final check of a site before landing.
struct FinalCheckResult {
  bool ok = false;
  std::string reason;            // why it failed (empty when ok)
  double slope = 0.0;            // RANSAC plane tilt [rad]
  double inlier_fraction = 0.0;  // [-]
  int points = 0;                // raw points within the footprint [-]
  int rock_points = 0;           // points above the plane beyond the rock limit [-]
};

}  // namespace msh::autonomy::lsd
