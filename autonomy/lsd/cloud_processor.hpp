#pragma once
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "autonomy/connector.hpp"
#include "autonomy/lsd/elevation_map.hpp"
#include "autonomy/lsd/lsd_params.hpp"

namespace msh::autonomy::lsd {

/// Outcome of a RANSAC plane fit over the raw points of a landing site.
struct PlaneFit {
  bool ok = false;                                         // a plane was found
  Eigen::Vector4d coefficients = Eigen::Vector4d::Zero();  // n.x n.y n.z d, n up, n.p + d = 0
  double slope = 0.0;                                      // tilt of the plane [rad]
  double inlier_fraction = 0.0;                            // [-]
  double threshold = 0.0;                                  // inlier distance used [m]
  int points = 0;                                          // points fitted [-]
  int rock_points = 0;  // points above the plane by > 0.5 rock height + 2 sigma [-]
  // Rock-sized cells (side max_rock_height / rock_aspect) whose inverse-variance mean height
  // above the plane + hazard_sigma_margin sigma of that mean exceeds rock_test_limit() [-].
  int rock_cells = 0;
  double max_cell_height = 0.0;  // largest such cell mean + k sigma [m]
};

/// The PCL side of LSD (the only translation unit that includes PCL): depth frame to a
/// voxel-downsampled world cloud with per-point height sigma, and the seeded RANSAC plane fit of
/// the final check. Not thread-safe (reuses its buffers); deterministic.
class CloudProcessor {
 public:
  /// params must be valid (LsdParams::validate).
  explicit CloudProcessor(const LsdParams& params);
  ~CloudProcessor();
  CloudProcessor(const CloudProcessor&) = delete;
  CloudProcessor& operator=(const CloudProcessor&) = delete;
  CloudProcessor(CloudProcessor&&) noexcept;
  CloudProcessor& operator=(CloudProcessor&&) noexcept;

  /// Drops non-finite points, points behind the camera or beyond max_range; voxel-grid
  /// downsamples in the camera frame (pcl::VoxelGrid); transforms by the estimated pose
  /// (pcl::transformPointCloud); sigma = range_sigma_per_m * range^2, floored at min_point_sigma;
  /// points with sigma > max_point_sigma are dropped. Replaces *out.
  void process(const DepthFrame& frame, std::vector<HeightSample>* out);

  /// pcl::RandomSampleConsensus over pcl::SampleConsensusModelPlane, its sampler seeded with
  /// params.ransac_seed (never time-seeded), single-threaded. The inlier threshold is
  /// max(ransac_threshold, 2.5 * RMS point sigma).
  [[nodiscard]] PlaneFit fit_plane(std::span<const HeightSample> points) const;

 private:
  struct Impl;
  LsdParams params_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace msh::autonomy::lsd
