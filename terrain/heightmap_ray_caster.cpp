#include "terrain/heightmap_ray_caster.hpp"

#include "terrain/grid_dda.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace msh::terrain {
namespace {

using detail::dda;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Clips the parameter interval [t0, t1] of x(t) = o + t d to lo <= x <= hi.
bool clip(double o, double d, double lo, double hi, double& t0, double& t1) {
  if (d == 0.0) return o >= lo && o <= hi;
  double a = (lo - o) / d;
  double b = (hi - o) / d;
  if (a > b) std::swap(a, b);
  t0 = std::max(t0, a);
  t1 = std::min(t1, b);
  return t0 <= t1;
}

}  // namespace

HeightmapRayCaster::HeightmapRayCaster(const Heightmap& heightmap) : heightmap_(heightmap) {
  const int cols = heightmap_.cols();
  const int rows = heightmap_.rows();
  const Eigen::Vector2d range = heightmap_.height_range();
  z_min_ = range.x();
  z_max_ = range.y();
  cell_max_.resize(static_cast<std::size_t>(cols - 1) * static_cast<std::size_t>(rows - 1));
  for (int r = 0; r + 1 < rows; ++r) {
    for (int c = 0; c + 1 < cols; ++c) {
      cell_max_[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols - 1) +
                static_cast<std::size_t>(c)] =
          std::max({heightmap_.cell(c, r), heightmap_.cell(c + 1, r), heightmap_.cell(c, r + 1),
                    heightmap_.cell(c + 1, r + 1)});
    }
  }
  block_cols_ = (cols - 1 + kBlock - 1) / kBlock;
  block_rows_ = (rows - 1 + kBlock - 1) / kBlock;
  block_max_.assign(static_cast<std::size_t>(block_cols_) * static_cast<std::size_t>(block_rows_),
                    -std::numeric_limits<float>::infinity());
  for (int r = 0; r + 1 < rows; ++r) {
    for (int c = 0; c + 1 < cols; ++c) {
      float& b =
          block_max_[static_cast<std::size_t>(r / kBlock) * static_cast<std::size_t>(block_cols_) +
                     static_cast<std::size_t>(c / kBlock)];
      b = std::max(b, cell_max_[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols - 1) +
                                static_cast<std::size_t>(c)]);
    }
  }
}

RayHit HeightmapRayCaster::cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                double max_range) const {
  RayHit none;
  const double len = direction.norm();
  if (!(len > 0.0) || !std::isfinite(len) || !origin.allFinite() || !(max_range >= 0.0))
    return none;
  const Eigen::Vector3d d = direction / len;
  const Heightmap& hm = heightmap_;
  const double res = hm.resolution();
  const Eigen::Vector2d lo = hm.min_xy();
  const Eigen::Vector2d hi = hm.max_xy();

  double t0 = 0.0;
  double t1 = max_range;
  if (!clip(origin.x(), d.x(), lo.x(), hi.x(), t0, t1) ||
      !clip(origin.y(), d.y(), lo.y(), hi.y(), t0, t1)) {
    return none;
  }
  // Below the surface at the first point inside the grid: hit there.
  if (t0 == 0.0 && origin.z() <= hm.height_at(origin.x(), origin.y())) {
    return RayHit{origin, 0.0, true};
  }
  // Only the slab z_min <= z <= z_max can hold a hit.
  double zt0 = t0;
  double zt1 = t1;
  const double eps = 1e-6 * (1.0 + std::max(std::abs(z_min_), std::abs(z_max_)));
  if (!clip(origin.z(), d.z(), z_min_ - eps, z_max_ + eps, zt0, zt1)) return none;
  t0 = zt0;
  t1 = zt1;

  const Eigen::Vector2d o2(origin.x(), origin.y());
  const Eigen::Vector2d d2(d.x(), d.y());
  const int pc = hm.cols() - 1;
  const int pr = hm.rows() - 1;
  const double oz = origin.z();
  const double dz = d.z();
  double t_hit = -1.0;

  // Ray z minus surface height at t, inside patch (i, j).
  auto solve_patch = [&](int i, int j, double ta, double tb) -> bool {
    const double h00 = hm.cell(i, j);
    const double h10 = hm.cell(i + 1, j);
    const double h01 = hm.cell(i, j + 1);
    const double h11 = hm.cell(i + 1, j + 1);
    const double u0 = (origin.x() - (lo.x() + i * res)) / res;
    const double v0 = (origin.y() - (lo.y() + j * res)) / res;
    const double du = d.x() / res;
    const double dv = d.y() / res;
    const double e = h00 - h10 - h01 + h11;
    const double bu = h10 - h00;
    const double bv = h01 - h00;
    // g(t) = oz + dz t - [h00 + bu u + bv v + e u v], u = u0 + du t, v = v0 + dv t.
    const double qa = -e * du * dv;
    const double qb = dz - bu * du - bv * dv - e * (u0 * dv + v0 * du);
    const double qc = oz - h00 - bu * u0 - bv * v0 - e * u0 * v0;
    auto g = [&](double t) { return qc + t * (qb + t * qa); };
    if (g(ta) <= 0.0) {
      t_hit = ta;
      return true;
    }
    double root = kInf;
    const double scale = std::abs(qb) + std::abs(qa) * (tb - ta) + 1e-300;
    if (std::abs(qa) * (tb - ta) < 1e-12 * scale) {
      if (qb != 0.0) root = -qc / qb;
    } else {
      const double disc = qb * qb - 4.0 * qa * qc;
      if (disc >= 0.0) {
        const double sq = std::sqrt(disc);
        const double q = -0.5 * (qb + (qb >= 0.0 ? sq : -sq));
        double r1 = q / qa;
        double r2 = q != 0.0 ? qc / q : kInf;
        if (r1 > r2) std::swap(r1, r2);
        const double sl = 1e-12 * (1.0 + tb);
        if (r1 >= ta - sl && r1 <= tb + sl) {
          root = r1;
        } else if (r2 >= ta - sl && r2 <= tb + sl) {
          root = r2;
        }
      }
    }
    const double slack = 1e-12 * (1.0 + tb);
    if (root >= ta - slack && root <= tb + slack) {
      root = std::clamp(root, ta, tb);
      t_hit = root;
      return true;
    }
    if (g(tb) <= 0.0) {  // rounding put the root just outside: bisect
      double a = ta;
      double b = tb;
      for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (a + b);
        (g(mid) > 0.0 ? a : b) = mid;
      }
      t_hit = b;
      return true;
    }
    return false;
  };

  auto visit_block = [&](int bi, int bj, double ta, double tb) -> bool {
    const double zlow = std::min(oz + dz * ta, oz + dz * tb);
    if (zlow >
        eps + block_max_[static_cast<std::size_t>(bj) * static_cast<std::size_t>(block_cols_) +
                         static_cast<std::size_t>(bi)]) {
      return false;
    }
    const Eigen::Vector2d g = lo + Eigen::Vector2d(bi, bj) * (kBlock * res);
    const int n = std::min(kBlock, pc - bi * kBlock);
    const int m = std::min(kBlock, pr - bj * kBlock);
    return dda(o2, d2, g, res, n, m, ta, tb, [&](int i, int j, double ca, double cb) {
      const int ci = bi * kBlock + i;
      const int cj = bj * kBlock + j;
      const double zl = std::min(oz + dz * ca, oz + dz * cb);
      if (zl > eps + cell_max_[static_cast<std::size_t>(cj) * static_cast<std::size_t>(pc) +
                               static_cast<std::size_t>(ci)]) {
        return false;
      }
      return solve_patch(ci, cj, ca, cb);
    });
  };

  if (!dda(o2, d2, lo, kBlock * res, block_cols_, block_rows_, t0, t1, visit_block)) return none;
  RayHit hit;
  hit.hit = true;
  hit.distance = t_hit;
  hit.point = origin + t_hit * d;
  return hit;
}

}  // namespace msh::terrain
