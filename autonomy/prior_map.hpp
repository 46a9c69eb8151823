#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace msh::autonomy {

/// Where the orbital map a mission was planned on has data: the prior map's known/unknown
/// cells, mission data flight software carries (not the simulator's truth). A DEM built from
/// orbital stereo has holes and ragged edges where the images did not correlate; the ground
/// there is unknown, and a landing site over it is refused whatever the onboard LSD saw.
///
/// A regular grid in the autonomy's frame (ENU metres, origin where the vehicle booted, as the
/// Connector's positions): cell (c, r) has its centre at origin + (c, r) * resolution. A
/// default-constructed map is empty: no prior map, nothing is known to be missing.
class PriorMap {
 public:
  PriorMap() = default;
  /// known has cols * rows values, row-major, 0 = no data. Throws std::invalid_argument for a
  /// size mismatch, a grid under 1 x 1 or a non-positive resolution.
  PriorMap(int cols, int rows, double resolution, Eigen::Vector2d origin,
           std::vector<std::uint8_t> known);

  [[nodiscard]] bool empty() const { return known_.empty(); }
  [[nodiscard]] int cols() const { return cols_; }
  [[nodiscard]] int rows() const { return rows_; }
  [[nodiscard]] double resolution() const { return resolution_; }
  [[nodiscard]] const Eigen::Vector2d& origin() const { return origin_; }
  [[nodiscard]] bool known(int c, int r) const {
    return known_[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols_) +
                  static_cast<std::size_t>(c)] != 0;
  }

  /// True if the map has data for all the ground under a disc of `radius` [m] around xy: every
  /// cell whose interpolation support (one cell either way) meets the disc is known, and the
  /// disc lies inside the map. An empty map answers true (no prior map, no keep-out).
  [[nodiscard]] bool footprint_known(const Eigen::Vector2d& xy, double radius) const;

 private:
  int cols_ = 0;
  int rows_ = 0;
  double resolution_ = 1.0;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  std::vector<std::uint8_t> known_;
};

}  // namespace msh::autonomy
