#include "terrain/hazard_map.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Dense>

namespace msh::terrain {
namespace {
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

bool positive(double v) {
  return std::isfinite(v) && v > 0.0;
}

// Cells whose centres lie within the radius (with a relative tolerance, so that cells exactly on
// the circle count the same whichever way the offset was computed).
bool in_disc(double dx, double dy, double radius) {
  return dx * dx + dy * dy <= radius * radius * (1.0 + 1e-9);
}
}  // namespace

HazardMap::HazardMap(const Terrain& terrain, const HazardLimits& limits, Grid grid)
    : HazardMap(terrain.heightmap, terrain.rocks, limits, grid, terrain.known) {}

HazardMap::HazardMap(const Heightmap& heightmap, std::span<const Rock> rocks,
                     const HazardLimits& limits, Grid grid,
                     std::span<const std::uint8_t> known_mask)
    : heightmap_(heightmap),
      rocks_(rocks.begin(), rocks.end()),
      known_(known_mask.begin(), known_mask.end()),
      limits_(limits) {
  if (!positive(limits.max_slope_deg) || !positive(limits.max_roughness) ||
      !(std::isfinite(limits.clearance) && limits.clearance >= 0.0) ||
      !positive(limits.footprint_radius)) {
    throw std::invalid_argument(
        "HazardMap: limits must be finite, max_slope_deg/max_roughness/footprint_radius > 0, "
        "clearance >= 0");
  }
  if (heightmap_.cols() < 2) throw std::invalid_argument("HazardMap: empty heightmap");
  if (!known_.empty() && known_.size() != heightmap_.data().size()) {
    throw std::invalid_argument("HazardMap: known mask size differs from the heightmap's");
  }
  index_rocks();
  if (grid == Grid::kOnDemand) return;
  // Every cell-centred footprint holds the same integer offsets, so the plane fit's normal
  // matrix is one constant (symmetric disc: diagonal); a cell is then two passes over them.
  const int cols = heightmap_.cols();
  const int rows = heightmap_.rows();
  const double res = heightmap_.resolution();
  const double radius = std::max(limits_.footprint_radius, res);
  const int reach = static_cast<int>(std::floor(radius / res + 1e-9));
  struct Offset {
    int dc;
    int dr;
    double dx;
    double dy;
  };
  std::vector<Offset> offsets;
  double sxx = 0.0;
  double syy = 0.0;
  for (int dr = -reach; dr <= reach; ++dr) {
    for (int dc = -reach; dc <= reach; ++dc) {
      const double dx = dc * res;
      const double dy = dr * res;
      if (in_disc(dx, dy, radius)) {
        offsets.push_back({dc, dr, dx, dy});
        sxx += dx * dx;
        syy += dy * dy;
      }
    }
  }
  const auto n = static_cast<double>(offsets.size());
  cells_.resize(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows));
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      HazardAssessment& a = cells_[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
                                   static_cast<std::size_t>(c)];
      const Eigen::Vector2d xy = heightmap_.cell_center(c, r);
      if (c < reach || r < reach || c + reach >= cols || r + reach >= rows || offsets.size() < 3) {
        a = assess(xy.x(), xy.y());
        continue;
      }
      const double zref = heightmap_.cell(c, r);
      double sz = 0.0;
      double sxz = 0.0;
      double syz = 0.0;
      bool unknown = false;
      for (const Offset& o : offsets) {
        const double z = heightmap_.cell(c + o.dc, r + o.dr) - zref;
        sz += z;
        sxz += o.dx * z;
        syz += o.dy * z;
        unknown = unknown || !known(c + o.dc, r + o.dr);
      }
      const double p0 = sz / n;
      const double px = sxz / sxx;
      const double py = syz / syy;
      a.slope_deg = std::atan(std::hypot(px, py)) * kRadToDeg;
      double rough = 0.0;
      for (const Offset& o : offsets) {
        const double z = heightmap_.cell(c + o.dc, r + o.dr) - zref;
        rough = std::max(rough, std::abs(z - (p0 + px * o.dx + py * o.dy)));
      }
      a.roughness = rough;
      a.max_rock_height = max_rock_height(xy.x(), xy.y());
      a.flags = static_cast<std::uint8_t>(flags_for(a) | (unknown ? kHazardUnknown : kHazardNone));
    }
  }
}

void HazardMap::index_rocks() {
  bucket_size_ = std::max(2.0 * limits_.footprint_radius, 4.0 * heightmap_.resolution());
  const Eigen::Vector2d ext = heightmap_.max_xy() - heightmap_.min_xy();
  bucket_cols_ = static_cast<int>(ext.x() / bucket_size_) + 1;
  bucket_rows_ = static_cast<int>(ext.y() / bucket_size_) + 1;
  buckets_.assign(static_cast<std::size_t>(bucket_cols_) * static_cast<std::size_t>(bucket_rows_),
                  {});
  for (std::size_t i = 0; i < rocks_.size(); ++i) {
    const Rock& rk = rocks_[i];
    if (!(rk.height > limits_.clearance)) continue;
    max_rock_radius_ = std::max(max_rock_radius_, 0.5 * rk.diameter);
    const Eigen::Vector2d rel = (rk.center - heightmap_.min_xy()) / bucket_size_;
    const int bc = std::clamp(static_cast<int>(std::floor(rel.x())), 0, bucket_cols_ - 1);
    const int br = std::clamp(static_cast<int>(std::floor(rel.y())), 0, bucket_rows_ - 1);
    buckets_[static_cast<std::size_t>(br) * static_cast<std::size_t>(bucket_cols_) +
             static_cast<std::size_t>(bc)]
        .push_back(static_cast<std::uint32_t>(i));
  }
}

HazardAssessment HazardMap::assess(double x, double y) const {
  HazardAssessment a;
  const Heightmap& hm = heightmap_;
  const double res = hm.resolution();
  const double radius = std::max(limits_.footprint_radius, res);
  const Eigen::Vector2d lo = hm.min_xy();
  const Eigen::Vector2d hi = hm.max_xy();
  if (!std::isfinite(x) || !std::isfinite(y) || x - radius < lo.x() - 1e-9 ||
      x + radius > hi.x() + 1e-9 || y - radius < lo.y() - 1e-9 || y + radius > hi.y() + 1e-9) {
    a.flags = kHazardOutside;
    return a;
  }
  // Least-squares plane z = p0 + p1 dx + p2 dy over the cells in the disc; heights relative to
  // the first cell to keep precision at large absolute elevations.
  const int c0 = std::max(0, static_cast<int>(std::ceil((x - radius - lo.x()) / res)));
  const int c1 = std::min(hm.cols() - 1, static_cast<int>(std::floor((x + radius - lo.x()) / res)));
  const int r0 = std::max(0, static_cast<int>(std::ceil((y - radius - lo.y()) / res)));
  const int r1 = std::min(hm.rows() - 1, static_cast<int>(std::floor((y + radius - lo.y()) / res)));
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atz = Eigen::Vector3d::Zero();
  double zref = 0.0;
  bool have_ref = false;
  bool unknown = false;
  int n = 0;
  for (int r = r0; r <= r1; ++r) {
    const double dy = lo.y() + r * res - y;
    for (int c = c0; c <= c1; ++c) {
      const double dx = lo.x() + c * res - x;
      if (!in_disc(dx, dy, radius)) continue;
      if (!have_ref) {
        zref = hm.cell(c, r);
        have_ref = true;
      }
      const double z = hm.cell(c, r) - zref;
      unknown = unknown || !known(c, r);
      const Eigen::Vector3d row(1.0, dx, dy);
      ata += row * row.transpose();
      atz += row * z;
      ++n;
    }
  }
  if (n < 3) {
    a.flags = kHazardOutside;
    return a;
  }
  const Eigen::Vector3d p = ata.ldlt().solve(atz);
  a.slope_deg = std::atan(std::hypot(p.y(), p.z())) * kRadToDeg;
  for (int r = r0; r <= r1; ++r) {
    const double dy = lo.y() + r * res - y;
    for (int c = c0; c <= c1; ++c) {
      const double dx = lo.x() + c * res - x;
      if (!in_disc(dx, dy, radius)) continue;
      const double dev = std::abs(hm.cell(c, r) - zref - (p.x() + p.y() * dx + p.z() * dy));
      a.roughness = std::max(a.roughness, dev);
    }
  }
  a.max_rock_height = max_rock_height(x, y);
  a.flags = static_cast<std::uint8_t>(flags_for(a) | (unknown ? kHazardUnknown : kHazardNone));
  return a;
}

double HazardMap::max_rock_height(double x, double y) const {
  // Rocks above the clearance whose disc touches the footprint.
  const Eigen::Vector2d lo = heightmap_.min_xy();
  double best = 0.0;
  const double reach = limits_.footprint_radius + max_rock_radius_;
  const int b0 = std::max(0, static_cast<int>(std::floor((x - reach - lo.x()) / bucket_size_)));
  const int b1 =
      std::min(bucket_cols_ - 1, static_cast<int>(std::floor((x + reach - lo.x()) / bucket_size_)));
  const int q0 = std::max(0, static_cast<int>(std::floor((y - reach - lo.y()) / bucket_size_)));
  const int q1 =
      std::min(bucket_rows_ - 1, static_cast<int>(std::floor((y + reach - lo.y()) / bucket_size_)));
  for (int br = q0; br <= q1; ++br) {
    for (int bc = b0; bc <= b1; ++bc) {
      for (std::uint32_t i :
           buckets_[static_cast<std::size_t>(br) * static_cast<std::size_t>(bucket_cols_) +
                    static_cast<std::size_t>(bc)]) {
        const Rock& rk = rocks_[i];
        const double touch = limits_.footprint_radius + 0.5 * rk.diameter;
        if ((rk.center - Eigen::Vector2d(x, y)).squaredNorm() < touch * touch)
          best = std::max(best, rk.height);
      }
    }
  }
  return best;
}

std::uint8_t HazardMap::flags_for(const HazardAssessment& a) const {
  std::uint8_t f = kHazardNone;
  if (a.slope_deg > limits_.max_slope_deg) f |= kHazardSlope;
  if (a.roughness > limits_.max_roughness) f |= kHazardRoughness;
  if (a.max_rock_height > limits_.clearance) f |= kHazardRock;
  return f;
}

HazardAssessment HazardMap::cell(int c, int r) const {
  if (cells_.empty()) {
    const Eigen::Vector2d xy = heightmap_.cell_center(c, r);
    return assess(xy.x(), xy.y());
  }
  return cells_[static_cast<std::size_t>(r) * static_cast<std::size_t>(heightmap_.cols()) +
                static_cast<std::size_t>(c)];
}

double HazardMap::safe_fraction() const {
  std::int64_t n = 0;
  for (int r = 0; r < heightmap_.rows(); ++r) {
    for (int c = 0; c < heightmap_.cols(); ++c)
      n += cell(c, r).safe() ? 1 : 0;
  }
  return static_cast<double>(n) / (static_cast<double>(heightmap_.cols()) * heightmap_.rows());
}

}  // namespace msh::terrain
