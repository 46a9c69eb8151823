#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "sim_helpers.hpp"
#include "vehicle/ode_terrain.hpp"

namespace msh::vehicle {
namespace {

using testing::config;
using testing::Flyer;
using testing::preset;

terrain::Heightmap make_map(const std::function<double(double, double)>& h, int n = 80,
                            double res = 0.5) {
  std::vector<float> v(static_cast<std::size_t>(n * n));
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c)
      v[static_cast<std::size_t>(r * n + c)] = static_cast<float>(h(c * res, r * res));
  }
  return terrain::Heightmap(n, n, res, Eigen::Vector2d(0, 0), std::move(v));
}

double rest_z(const terrain::Heightmap& hm, const Eigen::Vector2d& xy) {
  const OdeTerrain t(hm);
  auto c = config(preset("msh_hexacopter"));
  c.terrain = &t;
  c.start_p_W = Eigen::Vector3d(xy.x(), xy.y(), 0.0);
  Flyer f(c);
  f.run(3.0);
  EXPECT_FALSE(f.sim->contact().crashed);
  EXPECT_TRUE(f.sim->contact().in_contact);
  return f.sim->truth().p_W.z();
}

// The contact cull's block bound: never below the exact maximum (a touching shape is never
// culled), and never above what a window grown by one block holds inside the map (it stays a tight
// cull).
TEST(OdeTerrain, MaxHeightNearBoundsTheExactMaximumTightly) {
  const auto bumpy = make_map([](double x, double y) {
    return 2.0 * std::sin(0.7 * x) * std::cos(0.45 * y) + 0.3 * std::sin(3.1 * x + 1.7 * y);
  });
  const OdeTerrain t(bumpy);
  const double grow = OdeTerrain::kBlock * bumpy.resolution();
  int looser = 0;
  for (int k = 0; k < 2000; ++k) {
    // Deterministic spread of centres (including outside the map) and radii 0.05 .. 3 m.
    const double x = -2.0 + std::fmod(k * 7.31, 44.0);
    const double y = -2.0 + std::fmod(k * 3.77, 44.0);
    const double radius = 0.05 + std::fmod(k * 0.137, 2.95);
    const double exact = t.max_sample_near(x, y, radius);
    const double bound = t.max_height_near(x, y, radius);
    ASSERT_GE(bound, exact) << x << " " << y << " " << radius;
    const double margin = radius + grow;
    const bool inside = x > margin && y > margin && x < 39.5 - margin && y < 39.5 - margin;
    if (inside) {
      ASSERT_LE(bound, t.max_sample_near(x, y, margin)) << x << " " << y << " " << radius;
    }
    looser += bound > exact ? 1 : 0;
  }
  EXPECT_GT(looser, 0);  // it is a bound, not the scan in disguise
}

TEST(OdeTerrain, RestsOnTheHeightfieldAtTheRightHeight) {
  const auto flat = make_map([](double, double) { return 5.0; });
  EXPECT_NEAR(rest_z(flat, {20.0, 20.0}), 5.0 + 0.55, 0.02);  // feet at -0.5 m, radius 0.05 m
}

TEST(OdeTerrain, NorthSouthOrientationMatchesTheHeightmap) {
  // North half (y >= 20 m) is 3 m higher: catches a flipped row order in the ODE heightfield.
  const auto step = make_map([](double, double y) { return y >= 20.0 ? 3.0 : 0.0; });
  EXPECT_NEAR(rest_z(step, {20.0, 30.0}), 3.55, 0.02);
  EXPECT_NEAR(rest_z(step, {20.0, 8.0}), 0.55, 0.02);
  const auto east = make_map([](double x, double) { return x >= 20.0 ? 2.0 : 0.0; });
  EXPECT_NEAR(rest_z(east, {30.0, 20.0}), 2.55, 0.02);
}

TEST(OdeTerrain, CrashesOnASteepSlope) {
  const auto slope = make_map([](double x, double) { return 1.2 * x; });  // 50 deg
  const OdeTerrain t(slope);
  auto c = config(preset("msh_hexacopter"));
  c.terrain = &t;
  c.start_p_W = Eigen::Vector3d(20.0, 20.0, 0.0);
  Flyer f(c);
  f.run(5.0);
  EXPECT_TRUE(f.sim->contact().crashed);
  // On 50 deg the uphill rotor reaches the ground before the vehicle tips over.
  const auto& why = f.sim->contact().crash_reason;
  EXPECT_TRUE(why == "tipover" || why == "rotor_strike") << why;
}

TEST(OdeTerrain, RotorStrikeAgainstAWall) {
  const auto wall = make_map([](double x, double) { return x >= 25.0 ? 8.0 : 0.0; });
  const OdeTerrain t(wall);
  auto c = config(preset("msh_hexacopter"));
  c.terrain = &t;
  c.start_p_W = Eigen::Vector3d(10.0, 20.0, 0.0);
  Flyer f(c);
  ASSERT_TRUE(f.takeoff_offboard(f.sim->truth().p_W + Eigen::Vector3d(0, 0, 3.0)));
  f.run(8.0);
  f.sp.type = Setpoint::Type::kPositionXyVelocityZ;
  f.sp.p_W.x() = 40.0;
  f.sp.v_W.z() = 0.0;
  f.run(15.0);
  ASSERT_TRUE(f.sim->contact().crashed);
  const auto& why = f.sim->contact().crash_reason;
  EXPECT_TRUE(why == "rotor_strike" || why == "body_strike") << why;
  EXPECT_LT(f.sim->truth().p_W.x(), 25.0);
}

}  // namespace
}  // namespace msh::vehicle
