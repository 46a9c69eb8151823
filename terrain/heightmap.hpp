#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace msh::terrain {

/// Regular grid of terrain heights in the world frame (ENU, metres).
///
/// Cell (c, r) has its centre at origin + (c, r) * resolution; c grows east (x), r grows north
/// (y). Queries outside the grid clamp to the border cells. Heights are stored as float (as
/// DEMs are) and interpolated in double.
class Heightmap {
 public:
  Heightmap() = default;
  /// heights has cols * rows values, row-major (row r holds cells (0..cols-1, r)).
  Heightmap(int cols, int rows, double resolution, Eigen::Vector2d origin,
            std::vector<float> heights);

  [[nodiscard]] int cols() const { return cols_; }
  [[nodiscard]] int rows() const { return rows_; }
  [[nodiscard]] double resolution() const { return resolution_; }          // [m]
  [[nodiscard]] const Eigen::Vector2d& origin() const { return origin_; }  // [m]
  [[nodiscard]] const std::vector<float>& data() const { return heights_; }
  [[nodiscard]] float cell(int c, int r) const {
    return heights_[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols_) +
                    static_cast<std::size_t>(c)];
  }
  void set_cell(int c, int r, float h) {
    heights_[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols_) +
             static_cast<std::size_t>(c)] = h;
  }
  /// World xy of the centre of cell (c, r).
  [[nodiscard]] Eigen::Vector2d cell_center(int c, int r) const {
    return origin_ + Eigen::Vector2d(c, r) * resolution_;
  }
  [[nodiscard]] Eigen::Vector2d min_xy() const { return origin_; }
  [[nodiscard]] Eigen::Vector2d max_xy() const {
    return origin_ + Eigen::Vector2d(cols_ - 1, rows_ - 1) * resolution_;
  }
  [[nodiscard]] bool contains(double x, double y) const;

  /// Bilinearly interpolated height at world (x, y) [m].
  [[nodiscard]] double height_at(double x, double y) const;
  /// Unit upward surface normal at (x, y), from the gradient of the bilinear surface.
  [[nodiscard]] Eigen::Vector3d normal_at(double x, double y) const;
  /// Minimum and maximum stored height [m].
  [[nodiscard]] Eigen::Vector2d height_range() const;

 private:
  int cols_ = 0;
  int rows_ = 0;
  double resolution_ = 1.0;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  std::vector<float> heights_;
};

}  // namespace msh::terrain
