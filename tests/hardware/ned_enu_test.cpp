// NED <-> ENU and FRD <-> FLU conversions at the MAVLink boundary, checked against rotation
// matrices built independently with Eigen.
#include "hardware/mavlink/ned_enu.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numbers>

#include "mavlink_test_util.hpp"

namespace msh::mavlink {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Quaterniond to_eigen(const Quat& q) {
  return Eigen::Quaterniond(q.w, q.x, q.y, q.z);
}
Eigen::Vector3d to_eigen(const Vec3& v) {
  return Eigen::Vector3d(v.x, v.y, v.z);
}

// ENU coordinates of the NED axes, column by column: N -> +y, E -> +x, D -> -z.
Eigen::Matrix3d r_enu_ned() {
  Eigen::Matrix3d r;
  r << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  return r;
}
// FRD coordinates of the FLU axes: F -> +x, L -> -y, U -> -z.
Eigen::Matrix3d r_frd_flu() {
  return Eigen::Vector3d(1, -1, -1).asDiagonal();
}

TEST(NedEnu, VectorsSwapNorthEastAndFlipDown) {
  const Vec3 enu = enu_from_ned(Vec3{1.0, 2.0, 3.0});  // 1 north, 2 east, 3 down
  EXPECT_EQ(enu.x, 2.0);
  EXPECT_EQ(enu.y, 1.0);
  EXPECT_EQ(enu.z, -3.0);
  const Vec3 back = ned_from_enu(enu);
  EXPECT_EQ(back.x, 1.0);
  EXPECT_EQ(back.y, 2.0);
  EXPECT_EQ(back.z, 3.0);
  const Vec3 flu = flu_from_frd(Vec3{1.0, 2.0, 3.0});
  EXPECT_EQ(flu.y, -2.0);
  EXPECT_EQ(flu.z, -3.0);
  EXPECT_EQ(frd_from_flu(flu).y, 2.0);
}

TEST(NedEnu, FixedRotationsAreTheAxisPermutations) {
  EXPECT_TRUE(to_eigen(q_enu_ned()).toRotationMatrix().isApprox(r_enu_ned(), 1e-12));
  EXPECT_TRUE(to_eigen(q_frd_flu()).toRotationMatrix().isApprox(r_frd_flu(), 1e-12));
}

TEST(NedEnu, AttitudeConversionMatchesRotationMatrices) {
  test::SplitMix rng(11);
  for (int i = 0; i < 200; ++i) {
    auto u = [&] { return static_cast<double>(rng.next() >> 11U) * 0x1.0p-53 * 2.0 - 1.0; };
    const Eigen::Quaterniond q_ned_frd = Eigen::Quaterniond(u(), u(), u(), u()).normalized();
    const Quat q{q_ned_frd.w(), q_ned_frd.x(), q_ned_frd.y(), q_ned_frd.z()};
    const Eigen::Matrix3d expected =
        r_enu_ned() * q_ned_frd.toRotationMatrix() * r_frd_flu().transpose();
    const Quat q_enu_flu = q_enu_flu_from_ned_frd(q);
    EXPECT_TRUE(to_eigen(q_enu_flu).toRotationMatrix().isApprox(expected, 1e-12));
    // A body vector lands in the same world direction either way.
    const Vec3 v_flu{u(), u(), u()};
    const Eigen::Vector3d via_ned = to_eigen(enu_from_ned(quat_rotate(q, frd_from_flu(v_flu))));
    EXPECT_TRUE(to_eigen(quat_rotate(q_enu_flu, v_flu)).isApprox(via_ned, 1e-12));
    // And back.
    const Quat back = q_ned_frd_from_enu_flu(q_enu_flu);
    EXPECT_TRUE(to_eigen(back).toRotationMatrix().isApprox(q_ned_frd.toRotationMatrix(), 1e-12));
  }
}

TEST(NedEnu, YawConventions) {
  EXPECT_NEAR(yaw_enu_from_ned(0.0), kPi / 2.0, 1e-12);   // north
  EXPECT_NEAR(yaw_enu_from_ned(kPi / 2.0), 0.0, 1e-12);   // east
  EXPECT_NEAR(yaw_enu_from_ned(kPi), -kPi / 2.0, 1e-12);  // south
  EXPECT_NEAR(yaw_enu_from_ned(-kPi / 2.0), kPi, 1e-12);  // west: wrapped to +pi
  EXPECT_NEAR(yaw_ned_from_enu(yaw_enu_from_ned(0.3)), 0.3, 1e-12);
  for (const double yaw_ned : {-2.5, -1.0, 0.0, 0.7, 2.9}) {
    // The yaw of the converted ATTITUDE quaternion is pi/2 - yaw_ned.
    const Quat q = q_enu_flu_from_ned_frd(q_ned_frd_from_euler(0.0, 0.0, yaw_ned));
    const Eigen::Vector3d fwd = to_eigen(q) * Eigen::Vector3d::UnitX();
    EXPECT_NEAR(wrap_pi(std::atan2(fwd.y(), fwd.x()) - yaw_enu_from_ned(yaw_ned)), 0.0, 1e-12);
  }
}

TEST(NedEnu, EulerMatchesEigenZyx) {
  const double roll = 0.3, pitch = -0.2, yaw = 1.1;
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_TRUE(to_eigen(q_ned_frd_from_euler(roll, pitch, yaw))
                  .toRotationMatrix()
                  .isApprox(expected, 1e-12));
}

}  // namespace
}  // namespace msh::mavlink
