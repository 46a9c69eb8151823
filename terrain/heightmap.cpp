#include "terrain/heightmap.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace msh::terrain {

Heightmap::Heightmap(int cols, int rows, double resolution, Eigen::Vector2d origin,
                     std::vector<float> heights)
    : cols_(cols),
      rows_(rows),
      resolution_(resolution),
      origin_(std::move(origin)),
      heights_(std::move(heights)) {
  if (cols < 2 || rows < 2) throw std::invalid_argument("Heightmap: need at least 2x2 cells");
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw std::invalid_argument("Heightmap: resolution must be positive");
  }
  if (heights_.size() != static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows)) {
    throw std::invalid_argument("Heightmap: expected " + std::to_string(cols * rows) +
                                " heights, got " + std::to_string(heights_.size()));
  }
}

bool Heightmap::contains(double x, double y) const {
  const Eigen::Vector2d lo = min_xy();
  const Eigen::Vector2d hi = max_xy();
  return x >= lo.x() && x <= hi.x() && y >= lo.y() && y <= hi.y();
}

double Heightmap::height_at(double x, double y) const {
  const double fx = std::clamp((x - origin_.x()) / resolution_, 0.0, cols_ - 1.0);
  const double fy = std::clamp((y - origin_.y()) / resolution_, 0.0, rows_ - 1.0);
  const int c0 = std::min(static_cast<int>(fx), cols_ - 2);
  const int r0 = std::min(static_cast<int>(fy), rows_ - 2);
  const double tx = fx - c0;
  const double ty = fy - r0;
  const double h00 = cell(c0, r0);
  const double h10 = cell(c0 + 1, r0);
  const double h01 = cell(c0, r0 + 1);
  const double h11 = cell(c0 + 1, r0 + 1);
  return (h00 * (1.0 - tx) + h10 * tx) * (1.0 - ty) + (h01 * (1.0 - tx) + h11 * tx) * ty;
}

Eigen::Vector3d Heightmap::normal_at(double x, double y) const {
  const double fx = std::clamp((x - origin_.x()) / resolution_, 0.0, cols_ - 1.0);
  const double fy = std::clamp((y - origin_.y()) / resolution_, 0.0, rows_ - 1.0);
  const int c0 = std::min(static_cast<int>(fx), cols_ - 2);
  const int r0 = std::min(static_cast<int>(fy), rows_ - 2);
  const double tx = fx - c0;
  const double ty = fy - r0;
  const double h00 = cell(c0, r0);
  const double h10 = cell(c0 + 1, r0);
  const double h01 = cell(c0, r0 + 1);
  const double h11 = cell(c0 + 1, r0 + 1);
  const double dhdx = ((h10 - h00) * (1.0 - ty) + (h11 - h01) * ty) / resolution_;
  const double dhdy = ((h01 - h00) * (1.0 - tx) + (h11 - h10) * tx) / resolution_;
  return Eigen::Vector3d(-dhdx, -dhdy, 1.0).normalized();
}

Eigen::Vector2d Heightmap::height_range() const {
  const auto [lo, hi] = std::minmax_element(heights_.begin(), heights_.end());
  return {*lo, *hi};
}

}  // namespace msh::terrain
