#include <algorithm>
#include <cmath>
#include <functional>
#include <span>
#include <vector>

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

double rest_z(const OdeTerrain& t, const Eigen::Vector2d& xy) {
  auto c = config(preset("msh_hexacopter"));
  c.terrain = &t;
  c.start_p_W = Eigen::Vector3d(xy.x(), xy.y(), 0.0);
  Flyer f(c);
  f.run(3.0);
  EXPECT_FALSE(f.sim->contact().crashed);
  EXPECT_TRUE(f.sim->contact().in_contact);
  return f.sim->truth().p_W.z();
}

double rest_z(const terrain::Heightmap& hm, const Eigen::Vector2d& xy) {
  return rest_z(OdeTerrain(hm), xy);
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

// ---- Rocks as contact geometry -----------------------------------------------------------------
//
// The msh_hexacopter gear (vehicle/data/msh_hexacopter.yaml): feet at (+-0.6, +-0.6, -0.5) m,
// foot radius 0.05 m (so the body origin rests 0.55 m above the ground), body box 0.8 x 0.8 x
// 0.4 m about the origin (its bottom 0.35 m above the ground when level), rotor discs of radius
// 0.64 m at 1.4 m from the centre and 0.20 m up (0.75 m above the ground), max_touchdown_tilt
// 0.35 rad, tipover_tilt 0.8 rad.

// A rock standing on the map at (x, y), as the generator places one (base_z: the ground under
// its centre).
terrain::Rock rock_at(const terrain::Heightmap& hm, double x, double y, double diameter,
                      double height) {
  terrain::Rock r;
  r.center = Eigen::Vector2d(x, y);
  r.base_z = hm.height_at(x, y);
  r.diameter = diameter;
  r.height = height;
  return r;
}

// The map with the rocks stamped in as terrain/terrain_generator.cpp stamps them: each sample
// inside a rock's disc raised to the half-ellipsoid, the sample nearest its centre to its top.
terrain::Heightmap stamped(const terrain::Heightmap& hm, std::span<const terrain::Rock> rocks) {
  std::vector<float> v = hm.data();
  const int n = hm.cols();
  const double res = hm.resolution();
  for (const auto& rk : rocks) {
    const double a = 0.5 * rk.diameter;
    for (int r = 0; r < hm.rows(); ++r) {
      for (int c = 0; c < n; ++c) {
        const double d = (Eigen::Vector2d(c * res, r * res) - rk.center).norm();
        float& h = v[static_cast<std::size_t>(r * n + c)];
        if (d < a) {
          const double s = d / a;
          h = std::max(h, static_cast<float>(rk.base_z + rk.height * std::sqrt(1.0 - s * s)));
        }
      }
    }
    const auto cn = static_cast<int>(std::lround(rk.center.x() / res));
    const auto rn = static_cast<int>(std::lround(rk.center.y() / res));
    float& h = v[static_cast<std::size_t>(rn * n + cn)];
    h = std::max(h, static_cast<float>(rk.base_z + rk.height));
  }
  return terrain::Heightmap(hm.cols(), hm.rows(), res, hm.origin(), std::move(v));
}

struct Landing {
  bool crashed = false;
  std::string reason;
  int touchdowns = 0;
  double touchdown_vz = 0.0;  // [m/s]
  double max_tilt = 0.0;      // after the first touchdown [rad]
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  std::uint64_t digest = 0;
};

// Takes off from (10, 20), flies at 3 m to (x, y) and lands there with AUTO.LAND at 0.4 m/s
// (land_speed; the preset's 0.7 m/s is also gentle against max_impact_speed 1.5 m/s). The digest
// covers the events and the state sampled at 10 Hz.
Landing land_at(const OdeTerrain& t, double x, double y) {
  auto c = config(preset("msh_hexacopter", "controller: {land_speed: 0.4}"));
  c.terrain = &t;
  c.start_p_W = Eigen::Vector3d(10.0, 20.0, 0.0);
  engine::Trace trace;
  Flyer f(c);
  f.sim->set_trace(&trace);
  EXPECT_TRUE(f.takeoff_offboard(f.sim->truth().p_W + Eigen::Vector3d(0, 0, 3.0)));
  f.run(6.0);
  f.sp.p_W = Eigen::Vector3d(x, y, f.sp.p_W.z());
  f.run(15.0);
  f.streaming = false;
  EXPECT_TRUE(f.sim->fc().request_mode(FlightMode::kAutoLand));
  Landing l;
  int step = 0;
  f.run(20.0, [&] {
    if (++step % 40 == 0) f.sim->record_sample(trace);
    if (f.sim->contact().touchdowns > 0) {
      const double tilt =
          std::acos(std::clamp((f.sim->truth().q_WB * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0));
      l.max_tilt = std::max(l.max_tilt, tilt);
    }
  });
  const auto& k = f.sim->contact();
  l.crashed = k.crashed;
  l.reason = k.crash_reason;
  l.touchdowns = k.touchdowns;
  l.touchdown_vz = k.touchdown_v_W.z();
  l.p_W = f.sim->truth().p_W;
  l.q_WB = f.sim->truth().q_WB;
  l.digest = trace.digest();
  return l;
}

// Only rocks taller than the minimum height become spheres, each the cap of base radius D/2 and
// height H on its base: R = (a^2 + H^2) / (2H), centre base_z + H - R.
TEST(OdeTerrain, RocksBecomeSphereCapsAboveTheMinimumHeight) {
  const auto flat = make_map([](double, double) { return 2.0; });
  const std::vector<terrain::Rock> rocks = {rock_at(flat, 10.0, 10.0, 0.8, 0.2),
                                            rock_at(flat, 12.0, 10.0, 0.16, 0.08),
                                            rock_at(flat, 14.0, 10.0, 0.6, 0.3)};
  const OdeTerrain t(flat, rocks);
  ASSERT_EQ(t.rocks().size(), 2U);  // 0.08 m is below OdeTerrain::kMinRockHeight (0.10 m)
  EXPECT_DOUBLE_EQ(t.rocks()[0].radius, 0.5);
  EXPECT_DOUBLE_EQ(t.rocks()[0].center.z(), 2.0 + 0.2 - 0.5);
  EXPECT_DOUBLE_EQ(t.rocks()[0].top, 2.2);
  EXPECT_DOUBLE_EQ(t.rocks()[1].radius, 0.3);  // H = a: the hemisphere on its base
  EXPECT_DOUBLE_EQ(t.rocks()[1].center.z(), 2.0);
  EXPECT_DOUBLE_EQ(t.max_height(), 2.3);
  EXPECT_DOUBLE_EQ(t.surface_at(14.0, 10.0), 2.3);
  EXPECT_DOUBLE_EQ(t.surface_at(13.0, 10.0), 2.0);
  EXPECT_EQ(OdeTerrain(flat, rocks, 0.05).rocks().size(), 3U);
  EXPECT_TRUE(OdeTerrain(flat, rocks, 0.3).rocks().empty());  // "taller than", as HazardMap
}

// The cull bound holds the rock spheres too (a shape touching a rock's flank is never culled,
// although the stamped samples under it may be low), and the rock query finds every sphere whose
// bounding box meets the box, once.
TEST(OdeTerrain, MaxHeightNearAndRocksNearHoldEveryRock) {
  const auto bumpy =
      make_map([](double x, double y) { return 0.5 * std::sin(0.7 * x) * std::cos(0.45 * y); });
  std::vector<terrain::Rock> rocks;
  for (int k = 0; k < 300; ++k) {
    // Deterministic spread, some centres outside the map, diameters 0.2-2.5 m, H/a 0.3-2.
    const double x = -1.0 + std::fmod(k * 5.37, 42.0);
    const double y = -1.0 + std::fmod(k * 2.91, 42.0);
    const double d = 0.2 + std::fmod(k * 0.173, 2.3);
    rocks.push_back(rock_at(bumpy, x, y, d, (0.15 + std::fmod(k * 0.071, 0.85)) * d));
  }
  const OdeTerrain t(bumpy, rocks, 0.0);  // every rock
  ASSERT_EQ(t.rocks().size(), rocks.size());
  std::vector<std::uint32_t> near;
  for (int k = 0; k < 2000; ++k) {
    const double x = -2.0 + std::fmod(k * 7.31, 44.0);
    const double y = -2.0 + std::fmod(k * 3.77, 44.0);
    const double half = 0.05 + std::fmod(k * 0.137, 1.5);
    const double z0 = -1.0 + std::fmod(k * 0.291, 3.0);
    double exact = t.max_sample_near(x, y, half);
    std::vector<std::uint32_t> expected;
    for (std::uint32_t i = 0; i < t.rocks().size(); ++i) {
      const RockSphere& s = t.rocks()[i];
      const Eigen::Vector2d c = s.center.head<2>();
      const Eigen::Vector2d closest(std::clamp(c.x(), x - half, x + half),
                                    std::clamp(c.y(), y - half, y + half));
      const double d2 = (closest - c).squaredNorm();
      if (d2 < s.radius * s.radius)
        exact = std::max(exact, s.center.z() + std::sqrt(s.radius * s.radius - d2));
      if (std::fabs(c.x() - x) <= half + s.radius && std::fabs(c.y() - y) <= half + s.radius &&
          s.top >= z0 && s.center.z() - s.radius <= z0 + 0.5)
        expected.push_back(i);
    }
    ASSERT_GE(t.max_height_near(x, y, half), exact) << x << " " << y << " " << half;
    near.clear();
    t.rocks_near(Eigen::Vector3d(x - half, y - half, z0),
                 Eigen::Vector3d(x + half, y + half, z0 + 0.5), &near);
    std::sort(near.begin(), near.end());
    ASSERT_EQ(near, expected) << x << " " << y << " " << half;
  }
}

// (a) Geometry: four rocks, one under each foot and centred between height samples, hold the
// resting vehicle exactly their height above the flat-ground rest (to 1 mm); the stamped
// heightfield alone (the rocks as terrain_generator.cpp leaves them in the heightmap) holds it
// centimetres lower.
TEST(OdeTerrain, FeetRestOnRockTopsAtTheRockHeight) {
  const auto flat = make_map([](double, double) { return 0.0; });
  const Eigen::Vector2d xy(20.25, 20.25);  // feet at x.85 / x.65: between samples (0.5 m)
  const double z_flat = rest_z(OdeTerrain(flat), xy);
  // A flat cap (D 0.8 m, H 0.2 m: R 0.5 m, centre 0.3 m below the ground) and a hemisphere
  // smaller than a cell (D 0.3 m, H 0.15 m).
  for (const auto& [d, h] : {std::pair{0.8, 0.2}, std::pair{0.3, 0.15}}) {
    std::vector<terrain::Rock> rocks;
    for (double sx : {-0.6, 0.6}) {
      for (double sy : {-0.6, 0.6})
        rocks.push_back(rock_at(flat, xy.x() + sx, xy.y() + sy, d, h));
    }
    const auto hm = stamped(flat, rocks);
    EXPECT_NEAR(rest_z(OdeTerrain(hm, rocks), xy) - z_flat, h, 0.001) << d;
    EXPECT_LT(rest_z(OdeTerrain(hm), xy) - z_flat, h - 0.02) << d;  // the smear is lower
  }
}

// A foot on a 0.45 m hemisphere, the other three on the ground: the foot stays on the cap (its
// centre at R + foot radius from the sphere's, to 2 mm) and the vehicle rests tilted by
// asin(H / 1.70 m) - balanced on that foot and the diagonally opposite one, 1.70 m apart - to
// atan(H / 1.2 m) if it falls onto a third foot: 0.27-0.36 rad, under tipover_tilt (0.8 rad).
TEST(OdeTerrain, AFootRestsOnARockCap) {
  const auto flat = make_map([](double, double) { return 0.0; });
  const Eigen::Vector2d xy(20.25, 20.25);
  const double h = 0.45;
  const std::vector<terrain::Rock> rocks = {rock_at(flat, xy.x() + 0.6, xy.y() + 0.6, 2 * h, h)};
  const OdeTerrain t(stamped(flat, rocks), rocks);
  auto c = config(preset("msh_hexacopter"));
  c.terrain = &t;
  c.start_p_W = Eigen::Vector3d(xy.x(), xy.y(), 0.0);
  Flyer f(c);
  f.run(5.0);
  EXPECT_FALSE(f.sim->contact().crashed) << f.sim->contact().crash_reason;
  const auto& s = f.sim->truth();
  const double tilt = std::acos(std::clamp((s.q_WB * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0));
  EXPECT_GT(tilt, std::asin(h / std::sqrt(8.0 * 0.36)) - 0.005);
  EXPECT_LT(tilt, std::atan(h / 1.2) + 0.005);
  const Eigen::Vector3d foot = s.p_W + s.q_WB * Eigen::Vector3d(0.6, 0.6, -0.5);
  EXPECT_NEAR((foot - t.rocks()[0].center).norm(), t.rocks()[0].radius + 0.05, 0.002);
}

// (b) A gentle vertical AUTO.LAND (0.4 m/s) over a rock between the feet ends in a body strike,
// and the same landing on the flat ground 3 m beside it does not crash. Why it must: the
// hemisphere (D 0.9 m, H 0.45 m, as the generator makes them) is taller than the body's 0.35 m
// ground clearance (feet 0.5 m below the body origin, radius 0.05 m; body bottom 0.2 m below
// it), and its disc (radius 0.45 m) ends 0.35 m short of the feet (0.85 m from the centre,
// radius 0.05 m), so no foot can hold the body off it.
//
// A rock under a foot does not make a crash of its own with this gear: the vehicle rests
// balanced on that foot and the opposite one at asin(H / 1.70 m), or on three feet at
// atan(H / 1.2 m) (AFootRestsOnARockCap); tipover_tilt 0.8 rad needs H > 1.2 tan 0.8 = 1.24 m,
// and a rotor tip (0.75 m up, 1.25 m beyond the low feet's axis) reaches the ground for
// tan(tilt) > 0.6, H > 0.72 m; touchdown_tilt is judged at first contact, when the vehicle is
// still level.
TEST(OdeTerrain, LandingOnARockBetweenTheFeetStrikesTheBody) {
  const auto flat = make_map([](double, double) { return 0.0; });
  const std::vector<terrain::Rock> rocks = {rock_at(flat, 20.25, 20.25, 0.9, 0.45)};
  const OdeTerrain t(stamped(flat, rocks), rocks);
  const Landing beside = land_at(t, 23.25, 20.25);
  EXPECT_FALSE(beside.crashed) << beside.reason;
  EXPECT_EQ(beside.touchdowns, 1);
  EXPECT_NEAR(beside.touchdown_vz, -0.4, 0.05);
  EXPECT_LT(beside.max_tilt, 0.02);
  const Landing on = land_at(t, 20.25, 20.25);
  ASSERT_TRUE(on.crashed);
  EXPECT_EQ(on.reason, "body_strike");
  EXPECT_GT(on.p_W.z(), 0.45 + 0.2 - 0.01);               // the body bottom on the rock top
  EXPECT_EQ(land_at(t, 20.25, 20.25).digest, on.digest);  // deterministic
}

// (c) Rocks at or below the minimum height are no geometry: a landing with a foot on one is
// bit-identical to the landing without the rock list (the rock is in the heightmap in both).
TEST(OdeTerrain, RocksBelowTheMinimumHeightChangeNothing) {
  const auto flat = make_map([](double, double) { return 0.0; });
  const std::vector<terrain::Rock> rocks = {rock_at(flat, 20.85, 20.85, 0.2, 0.1),
                                            rock_at(flat, 19.65, 19.65, 0.16, 0.08)};
  const auto hm = stamped(flat, rocks);
  const OdeTerrain with(hm, rocks);
  ASSERT_TRUE(with.rocks().empty());
  const Landing a = land_at(with, 20.25, 20.25);
  const Landing b = land_at(OdeTerrain(hm), 20.25, 20.25);
  EXPECT_FALSE(a.crashed) << a.reason;
  EXPECT_EQ(a.digest, b.digest);
  EXPECT_EQ(a.p_W, b.p_W);
  EXPECT_EQ(a.q_WB.coeffs(), b.q_WB.coeffs());
}

}  // namespace
}  // namespace msh::vehicle
