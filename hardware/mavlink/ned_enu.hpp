#pragma once
#include <cmath>
#include <numbers>

namespace msh::mavlink {

// Frame conventions at the MAVLink boundary (the only place msh converts them):
//   world:  msh ENU (x east, y north, z up)        <->  PX4 local NED (x north, y east, z down)
//   body:   msh FLU (x forward, y left, z up)      <->  PX4 body FRD (x forward, y right, z down)
// Vectors:      v_ENU = (v_NED.y, v_NED.x, -v_NED.z); the map is its own inverse.
//               v_FLU = (v_FRD.x, -v_FRD.y, -v_FRD.z); also its own inverse.
// Orientation:  q_ENU_FLU = q_ENU_NED * q_NED_FRD * q_FRD_FLU, where
//               q_ENU_NED = (w 0, x 1/sqrt2, y 1/sqrt2, z 0) (a half turn about (1,1,0)/sqrt2),
//               q_FRD_FLU = (w 0, x 1, y 0, z 0)               (a half turn about x).
// Yaw (heading): yaw_ENU = pi/2 - yaw_NED (ENU: from east, counter-clockwise; NED: from north,
//               clockwise), wrapped to (-pi, pi].

/// A 3-vector (plain, so that the codec needs nothing but std).
struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

/// A unit quaternion, Hamilton convention, scalar first (MAVLink's q[4] order).
struct Quat {
  double w = 1.0;
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

/// Hamilton product a * b.
constexpr Quat quat_mul(const Quat& a, const Quat& b) {
  return Quat{
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

/// Conjugate (the inverse of a unit quaternion).
constexpr Quat quat_conj(const Quat& q) {
  return Quat{q.w, -q.x, -q.y, -q.z};
}

/// Rotates v by the unit quaternion q (q * (0, v) * q^-1).
constexpr Vec3 quat_rotate(const Quat& q, const Vec3& v) {
  const Quat r = quat_mul(quat_mul(q, Quat{0.0, v.x, v.y, v.z}), quat_conj(q));
  return Vec3{r.x, r.y, r.z};
}

/// NED world vector to ENU (and back: the map is an involution).
constexpr Vec3 enu_from_ned(const Vec3& v_ned) {
  return Vec3{v_ned.y, v_ned.x, -v_ned.z};
}
/// ENU world vector to NED.
constexpr Vec3 ned_from_enu(const Vec3& v_enu) {
  return Vec3{v_enu.y, v_enu.x, -v_enu.z};
}
/// FRD body vector to FLU (and back).
constexpr Vec3 flu_from_frd(const Vec3& v_frd) {
  return Vec3{v_frd.x, -v_frd.y, -v_frd.z};
}
/// FLU body vector to FRD.
constexpr Vec3 frd_from_flu(const Vec3& v_flu) {
  return Vec3{v_flu.x, -v_flu.y, -v_flu.z};
}

/// q_ENU_NED: rotates NED coordinates into ENU coordinates.
inline Quat q_enu_ned() {
  return Quat{0.0, std::numbers::sqrt2 / 2.0, std::numbers::sqrt2 / 2.0, 0.0};
}
/// q_FRD_FLU: rotates FLU coordinates into FRD coordinates.
constexpr Quat q_frd_flu() {
  return Quat{0.0, 1.0, 0.0, 0.0};
}

/// Body FLU -> world ENU attitude from PX4's body FRD -> local NED attitude.
inline Quat q_enu_flu_from_ned_frd(const Quat& q_ned_frd) {
  return quat_mul(quat_mul(q_enu_ned(), q_ned_frd), q_frd_flu());
}
/// Body FRD -> local NED attitude from msh's body FLU -> world ENU attitude (the inverse map:
/// q_NED_FRD = q_ENU_NED^-1 * q_ENU_FLU * q_FRD_FLU^-1; both fixed rotations are half turns,
/// so their inverses are their negatives, which leave the product's sign unchanged).
inline Quat q_ned_frd_from_enu_flu(const Quat& q_enu_flu) {
  return quat_mul(quat_mul(q_enu_ned(), q_enu_flu), q_frd_flu());
}

/// Angle wrapped to (-pi, pi].
inline double wrap_pi(double angle) {
  double a = std::remainder(angle, 2.0 * std::numbers::pi);
  if (a <= -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}
/// ENU yaw (from east, CCW) from NED yaw (from north, CW).
inline double yaw_enu_from_ned(double yaw_ned) {
  return wrap_pi(std::numbers::pi / 2.0 - yaw_ned);
}
/// NED yaw from ENU yaw (the same formula: the map is an involution).
inline double yaw_ned_from_enu(double yaw_enu) {
  return wrap_pi(std::numbers::pi / 2.0 - yaw_enu);
}

/// Body FRD -> NED attitude of roll, pitch, yaw (ZYX Tait-Bryan, MAVLink's ATTITUDE).
inline Quat q_ned_frd_from_euler(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll / 2.0);
  const double sr = std::sin(roll / 2.0);
  const double cp = std::cos(pitch / 2.0);
  const double sp = std::sin(pitch / 2.0);
  const double cy = std::cos(yaw / 2.0);
  const double sy = std::sin(yaw / 2.0);
  return Quat{cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
              cr * cp * sy - sr * sp * cy};
}

}  // namespace msh::mavlink
