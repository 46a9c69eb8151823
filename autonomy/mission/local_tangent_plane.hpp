#pragma once
// Geodetic <-> local ENU around a home position.
//
// Approximation: a local tangent plane with the ellipsoid's radii of curvature taken at the
// home latitude phi0 (the "flat-earth" / equirectangular approximation used by PX4's
// map_projection for short ranges):
//   M = a (1 - e^2) / (1 - e^2 sin^2 phi0)^(3/2)   meridional radius of curvature
//   N = a / sqrt(1 - e^2 sin^2 phi0)               prime-vertical radius of curvature
//   east  = (lon - lon0) * (N + h0) * cos(phi0)
//   north = (lat - lat0) * (M + h0)
//   up    = alt_relative_to_home
// (angles in radians, h0 the home height above the ellipsoid, 0 unless given). The error is
// second order in distance: about d^2 / (2 R) horizontally, i.e. ~1 mm at 1 km on Earth and
// under 10 cm at 10 km (ignoring curvature of the up axis); mission plans here span <= a few km.
//
// Ellipsoids:
//   WGS-84: a = 6378137.0 m, f = 1 / 298.257223563 (NIMA TR8350.2, 3rd ed., table 3.1).
//   Mars (IAU 2000 / "Mars 2000" ellipsoid): a = 3396190 m, b = 3376200 m
//     (Seidelmann et al. 2002, Celest. Mech. Dyn. Astron. 82, 83-111, table 5).
#include <Eigen/Core>

namespace msh::autonomy {

/// A reference ellipsoid.
struct Ellipsoid {
  double a = 0.0;   // semi-major axis [m]
  double e2 = 0.0;  // first eccentricity squared [-]

  /// WGS-84 (NIMA TR8350.2).
  [[nodiscard]] static Ellipsoid wgs84();
  /// IAU 2000 Mars ellipsoid (Seidelmann et al. 2002).
  [[nodiscard]] static Ellipsoid mars2000();
};

/// Local ENU tangent plane at a home position; see the file comment for the approximation.
class LocalTangentPlane {
 public:
  /// Plane at home (lat0, lon0) [deg], with home height h0 above the ellipsoid [m] (affects the
  /// radii by (R + h0) / R; pass 0 if unknown).
  LocalTangentPlane(double lat0_deg, double lon0_deg, double h0_m = 0.0,
                    const Ellipsoid& ellipsoid = Ellipsoid::wgs84());

  /// ENU [m] of (lat, lon) [deg] and altitude relative to home [m].
  [[nodiscard]] Eigen::Vector3d to_enu(double lat_deg, double lon_deg, double alt_rel_m) const;
  /// Inverse of to_enu: (lat [deg], lon [deg], alt relative to home [m]).
  [[nodiscard]] Eigen::Vector3d to_geodetic(const Eigen::Vector3d& p_enu) const;

  /// Metres per radian of latitude at home (M + h0).
  [[nodiscard]] double meridional_radius() const { return m_; }
  /// Metres per radian of longitude at home ((N + h0) cos phi0).
  [[nodiscard]] double parallel_radius() const { return n_cos_; }

 private:
  double lat0_deg_ = 0.0;
  double lon0_deg_ = 0.0;
  double m_ = 0.0;
  double n_cos_ = 0.0;
};

}  // namespace msh::autonomy
