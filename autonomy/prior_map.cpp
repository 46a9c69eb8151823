#include "autonomy/prior_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace msh::autonomy {

PriorMap::PriorMap(int cols, int rows, double resolution, Eigen::Vector2d origin,
                   std::vector<std::uint8_t> known)
    : cols_(cols),
      rows_(rows),
      resolution_(resolution),
      origin_(std::move(origin)),
      known_(std::move(known)) {
  if (cols < 1 || rows < 1 || !(resolution > 0.0) || !std::isfinite(resolution) ||
      !origin_.allFinite() ||
      known_.size() != static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows)) {
    throw std::invalid_argument(
        "PriorMap: need cols, rows >= 1, a finite resolution > 0, a finite origin and cols * "
        "rows known values");
  }
}

bool PriorMap::footprint_known(const Eigen::Vector2d& xy, double radius) const {
  if (empty()) return true;
  if (!xy.allFinite() || !std::isfinite(radius)) return false;
  // The disc lies inside the grid's cell-centre box (beyond it the map has no data).
  const Eigen::Vector2d hi = origin_ + Eigen::Vector2d(cols_ - 1, rows_ - 1) * resolution_;
  if (xy.x() - radius < origin_.x() || xy.y() - radius < origin_.y() || xy.x() + radius > hi.x() ||
      xy.y() + radius > hi.y()) {
    return false;
  }
  // Ground under the disc is interpolated from the cells within one cell of it.
  const double reach = std::max(radius, 0.0) + resolution_;
  const Eigen::Vector2d lo_cell = (xy - origin_ - Eigen::Vector2d::Constant(reach)) / resolution_;
  const Eigen::Vector2d hi_cell = (xy - origin_ + Eigen::Vector2d::Constant(reach)) / resolution_;
  const int c0 = std::max(0, static_cast<int>(std::ceil(lo_cell.x())));
  const int r0 = std::max(0, static_cast<int>(std::ceil(lo_cell.y())));
  const int c1 = std::min(cols_ - 1, static_cast<int>(std::floor(hi_cell.x())));
  const int r1 = std::min(rows_ - 1, static_cast<int>(std::floor(hi_cell.y())));
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      if (!known(c, r)) return false;
    }
  }
  return true;
}

}  // namespace msh::autonomy
