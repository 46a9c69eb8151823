#include "autonomy/mission/local_tangent_plane.hpp"

#include <cmath>
#include <numbers>

namespace msh::autonomy {

namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
}  // namespace

Ellipsoid Ellipsoid::wgs84() {
  // NIMA TR8350.2 (3rd ed.), table 3.1: a = 6378137 m, 1/f = 298.257223563; e^2 = f (2 - f).
  constexpr double kF = 1.0 / 298.257223563;
  return {6378137.0, kF * (2.0 - kF)};
}

Ellipsoid Ellipsoid::mars2000() {
  // Seidelmann et al. 2002, table 5: Mars equatorial radius 3396.19 km, polar 3376.20 km.
  constexpr double kA = 3396190.0;
  constexpr double kB = 3376200.0;
  return {kA, 1.0 - (kB * kB) / (kA * kA)};
}

LocalTangentPlane::LocalTangentPlane(double lat0_deg, double lon0_deg, double h0_m,
                                     const Ellipsoid& ellipsoid)
    : lat0_deg_(lat0_deg), lon0_deg_(lon0_deg) {
  const double phi = lat0_deg * kDegToRad;
  const double s = std::sin(phi);
  const double w = 1.0 - ellipsoid.e2 * s * s;
  const double m = ellipsoid.a * (1.0 - ellipsoid.e2) / (w * std::sqrt(w));
  const double n = ellipsoid.a / std::sqrt(w);
  m_ = m + h0_m;
  n_cos_ = (n + h0_m) * std::cos(phi);
}

Eigen::Vector3d LocalTangentPlane::to_enu(double lat_deg, double lon_deg, double alt_rel_m) const {
  double dlon = lon_deg - lon0_deg_;
  // Across the antimeridian, take the short way round.
  if (dlon > 180.0) dlon -= 360.0;
  if (dlon < -180.0) dlon += 360.0;
  return {dlon * kDegToRad * n_cos_, (lat_deg - lat0_deg_) * kDegToRad * m_, alt_rel_m};
}

Eigen::Vector3d LocalTangentPlane::to_geodetic(const Eigen::Vector3d& p_enu) const {
  double lon = lon0_deg_ + p_enu.x() / n_cos_ / kDegToRad;
  if (lon > 180.0) lon -= 360.0;
  if (lon < -180.0) lon += 360.0;
  return {lat0_deg_ + p_enu.y() / m_ / kDegToRad, lon, p_enu.z()};
}

}  // namespace msh::autonomy
