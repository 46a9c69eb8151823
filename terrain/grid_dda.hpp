#pragma once
#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

namespace msh::terrain::detail {

/// Visits the cells of a regular 2D grid (origin g, cell size s, n columns x m rows) crossed by
/// x(t) = o + t d for t in [t0, t1], in order; visit(i, j, ta, tb) returns true to stop.
/// (Internal to msh_terrain: shared by the ray casters.)
template <typename Visit>
bool dda(const Eigen::Vector2d& o, const Eigen::Vector2d& d, const Eigen::Vector2d& g, double s,
         int n, int m, double t0, double t1, Visit&& visit) {
  const double tm = 0.5 * (t0 + std::min(t1, t0 + 1e-9 * s + 1e-12));
  const Eigen::Vector2d p = o + tm * d;
  int i = std::clamp(static_cast<int>(std::floor((p.x() - g.x()) / s)), 0, n - 1);
  int j = std::clamp(static_cast<int>(std::floor((p.y() - g.y()) / s)), 0, m - 1);
  const int si = d.x() > 0.0 ? 1 : -1;
  const int sj = d.y() > 0.0 ? 1 : -1;
  const double dtx = d.x() != 0.0 ? s / std::abs(d.x()) : std::numeric_limits<double>::infinity();
  const double dty = d.y() != 0.0 ? s / std::abs(d.y()) : std::numeric_limits<double>::infinity();
  double tx = std::numeric_limits<double>::infinity();
  if (d.x() != 0.0) tx = (g.x() + (i + (si > 0 ? 1 : 0)) * s - o.x()) / d.x();
  double ty = std::numeric_limits<double>::infinity();
  if (d.y() != 0.0) ty = (g.y() + (j + (sj > 0 ? 1 : 0)) * s - o.y()) / d.y();
  double ta = t0;
  while (ta <= t1) {
    const double tb = std::min({tx, ty, t1});
    if (visit(i, j, ta, tb)) return true;
    if (tb >= t1) break;
    ta = tb;
    if (tx <= ty) {
      i += si;
      tx += dtx;
      if (i < 0 || i >= n) break;
    } else {
      j += sj;
      ty += dty;
      if (j < 0 || j >= m) break;
    }
  }
  return false;
}

}  // namespace msh::terrain::detail
