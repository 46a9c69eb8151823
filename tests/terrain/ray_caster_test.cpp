#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <thread>

#include "engine/rng.hpp"
#include "terrain/heightmap_ray_caster.hpp"
#include "terrain/octree_terrain.hpp"
#include "terrain/terrain_generator.hpp"

namespace msh::terrain {
namespace {

Heightmap make(int n, double res, const std::function<double(double, double)>& f) {
  const Eigen::Vector2d origin(-(n - 1) * res / 2.0, -(n - 1) * res / 2.0);
  std::vector<float> h(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      h[static_cast<std::size_t>(r) * static_cast<std::size_t>(n) + static_cast<std::size_t>(c)] =
          static_cast<float>(f(origin.x() + c * res, origin.y() + r * res));
    }
  }
  return Heightmap(n, n, res, origin, std::move(h));
}

// Analytic terrains and their exact ray intersections.
struct Analytic {
  std::function<double(double, double)> height;
  std::function<double(const Eigen::Vector3d&, const Eigen::Vector3d&)> hit_t;  // unit direction
};

Analytic plane(double z0) {
  return {
      [z0](double, double) { return z0; },
      [z0](const Eigen::Vector3d& o, const Eigen::Vector3d& d) { return (z0 - o.z()) / d.z(); }};
}

Analytic tilted(double gx, double gy) {
  return {[=](double x, double y) { return gx * x + gy * y; },
          [=](const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
            return (gx * o.x() + gy * o.y() - o.z()) / (d.z() - gx * d.x() - gy * d.y());
          }};
}

// Spherical-cap crater: bowl z = (Rs - depth) - sqrt(Rs^2 - r^2) for r < a, 0 outside, where
// a = sqrt(Rs^2 - (Rs - depth)^2).
Analytic cap(double rs, double depth) {
  const double zc = rs - depth;
  const double a = std::sqrt(rs * rs - zc * zc);
  return {[=](double x, double y) {
            const double r2 = x * x + y * y;
            return r2 < a * a ? zc - std::sqrt(rs * rs - r2) : 0.0;
          },
          [=](const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
            const double tp = -o.z() / d.z();  // plane z = 0
            const Eigen::Vector3d pp = o + tp * d;
            if (pp.head<2>().squaredNorm() >= a * a) return tp;
            // Sphere centred at (0, 0, zc): the far root of |o + t d - c| = rs (lower hemisphere).
            const Eigen::Vector3d oc = o - Eigen::Vector3d(0, 0, zc);
            const double b = oc.dot(d);
            const double c = oc.squaredNorm() - rs * rs;
            return -b + std::sqrt(b * b - c);
          }};
}

// "Within one voxel": the voxel the octree ray stopped in (the one just past its hit point)
// holds part of the surface: the surface's height range over the voxel's footprint (dense
// samples) overlaps the voxel's z interval.
bool voxel_holds_surface(const Heightmap& hm, const RayHit& hit, const Eigen::Vector3d& d,
                         double res) {
  const Eigen::Vector3d q = hit.point + 1e-6 * d.normalized();
  const Eigen::Vector3d lo = (q / res).array().floor().matrix() * res;
  double zmin = 1e300;
  double zmax = -1e300;
  for (int i = 0; i <= 10; ++i) {
    for (int j = 0; j <= 10; ++j) {
      const double z = hm.height_at(lo.x() + res * i / 10.0, lo.y() + res * j / 10.0);
      zmin = std::min(zmin, z);
      zmax = std::max(zmax, z);
    }
  }
  return zmax >= lo.z() - 1e-3 && zmin <= lo.z() + res + 1e-3;
}

class AnalyticTerrains : public ::testing::TestWithParam<int> {};

TEST_P(AnalyticTerrains, BothCastersHitWithinOneVoxelOfTheTruth) {
  const double res = 0.25;
  Analytic terrain = GetParam() == 0   ? plane(1.0)
                     : GetParam() == 1 ? tilted(0.3, -0.15)
                                       : cap(15.0, 4.0);
  const Heightmap hm = make(241, 0.1, terrain.height);  // 24 m x 24 m at 0.1 m
  const HeightmapRayCaster march(hm);
  const auto octree = OctreeTerrain::build(hm, OctreeParams{res, 1});
  engine::Rng rng(99);
  const double voxel_diag = std::sqrt(3.0) * res;
  int hits = 0;
  for (int i = 0; i < 300; ++i) {
    const double oz = rng.uniform(10, 30) * 0.5;  // one draw per statement, z, y, x as GCC did
    const double oy = rng.uniform(-4, 4);
    const double ox = rng.uniform(-4, 4);
    const Eigen::Vector3d o(ox, oy, oz);
    const double az = rng.uniform(0, 6.283185307179586);
    const double el = rng.uniform(0.6, 1.4);  // below the horizontal
    const Eigen::Vector3d d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                            -std::sin(el));
    const double t = terrain.hit_t(o, d);
    const Eigen::Vector3d truth = o + t * d;
    if (!hm.contains(truth.x(), truth.y()) || std::abs(truth.x()) > 11.5 ||
        std::abs(truth.y()) > 11.5)
      continue;
    const RayHit a = march.cast(o, d * 2.0, 100.0);  // direction need not be unit
    const RayHit b = octree->cast(o, d, 100.0);
    ASSERT_TRUE(a.hit);
    ASSERT_TRUE(b.hit);
    // The march is exact on the bilinear surface; the bilinear surface is within the sampling
    // error of the analytic one (second order in the cell size).
    EXPECT_NEAR((a.point - truth).norm(), 0.0, GetParam() == 2 ? 0.05 : 1e-4) << i;
    EXPECT_NEAR(a.distance, t, GetParam() == 2 ? 0.05 : 1e-4);
    // The octree hit is no later than the surface and within one voxel diagonal of the
    // surface's tangent plane at the true hit (its distance to the surface).
    const Eigen::Vector3d n = hm.normal_at(truth.x(), truth.y());
    EXPECT_LE(std::abs((b.point - truth).dot(n)), voxel_diag + 0.05) << i;
    EXPECT_LE(b.distance, a.distance + 1e-6) << i;
    EXPECT_TRUE(voxel_holds_surface(hm, b, d, res)) << i;
    ++hits;
  }
  EXPECT_GT(hits, 150);
}

INSTANTIATE_TEST_SUITE_P(PlaneTiltedCap, AnalyticTerrains, ::testing::Values(0, 1, 2));

TEST(RayCasters, AgreeOnGeneratedMarsTerrainWithinAVoxel) {
  GeneratorParams p;
  p.size_x = 64;
  p.size_y = 64;
  p.resolution = 0.25;
  p.crater_density = 3000;
  p.rock_abundance = 0.1;
  const Terrain t = TerrainGenerator(p).generate(2026);
  const HeightmapRayCaster march(t.heightmap);
  const auto octree = OctreeTerrain::build(t.heightmap, OctreeParams{0.25, 1});
  engine::Rng rng(7);
  std::vector<double> diffs;
  for (int i = 0; i < 300; ++i) {
    const double oz = rng.uniform(10, 30);  // one draw per statement, z, y, x as GCC did
    const double oy = rng.uniform(-15, 15);
    const double ox = rng.uniform(-15, 15);
    const Eigen::Vector3d o(ox, oy, oz);
    const double az = rng.uniform(0, 6.283185307179586);
    const Eigen::Vector3d d(std::cos(az), std::sin(az), -1.0);  // 45 deg down
    const RayHit a = march.cast(o, d, 100.0);
    const RayHit b = octree->cast(o, d, 100.0);
    ASSERT_EQ(a.hit, b.hit) << i;
    if (!a.hit) continue;
    EXPECT_LE(b.distance, a.distance + 1e-6) << i;
    EXPECT_TRUE(voxel_holds_surface(t.heightmap, b, d, 0.25)) << i;
    diffs.push_back((a.point - b.point).norm());
    EXPECT_NEAR(a.point.z(), t.heightmap.height_at(a.point.x(), a.point.y()), 1e-4);
  }
  // Typical agreement at flight geometry: nine rays in ten within one voxel diagonal (the
  // rest graze rock flanks, where the voxel cover is hit up to a voxel before the surface).
  ASSERT_GT(diffs.size(), 200U);
  std::sort(diffs.begin(), diffs.end());
  EXPECT_LE(diffs[diffs.size() * 9 / 10], std::sqrt(3.0) * 0.25);
}

TEST(RayCasters, MissesAndRangeLimits) {
  const Heightmap hm = make(101, 0.2, [](double, double) { return 0.0; });
  const HeightmapRayCaster march(hm);
  const auto octree = OctreeTerrain::build(hm, OctreeParams{0.2, 1});
  const std::vector<const RayCaster*> casters{&march, octree.get()};
  for (const RayCaster* c : casters) {
    EXPECT_FALSE(c->cast({0, 0, 5}, {0, 0, 1}, 100).hit);            // up
    EXPECT_FALSE(c->cast({0, 0, 5}, {1, 0, 0}, 100).hit);            // level
    EXPECT_FALSE(c->cast({0, 0, 5}, {0, 0, -1}, 4.0).hit);           // too short
    EXPECT_FALSE(c->cast({50, 50, 5}, {0, 0, -1}, 100).hit);         // outside the map
    EXPECT_FALSE(c->cast({0, 0, 5}, {0, 0, 0}, 100).hit);            // no direction
    const RayHit down = c->cast({1.03, -2.01, 5}, {0, 0, -1}, 100);  // straight down
    ASSERT_TRUE(down.hit);
    EXPECT_NEAR(down.distance, 5.0, 0.2 + 1e-9);
    // Entering from outside the map still hits inside it.
    const RayHit side = c->cast({-15, 0, 5}, {1, 0, -0.5}, 100);
    ASSERT_TRUE(side.hit);
    EXPECT_NEAR(side.point.x(), -5.0, 0.45);
  }
  EXPECT_NEAR(march.cast({1.03, -2.01, 5}, {0, 0, -1}, 100).distance, 5.0, 1e-12);
  // Below the surface: hit at distance 0.
  EXPECT_DOUBLE_EQ(march.cast({0, 0, -1}, {1, 0, 0}, 10).distance, 0.0);
}

TEST(RayCasters, BatchEqualsSingleAndIsThreadSafe) {
  GeneratorParams p;
  p.size_x = 40;
  p.size_y = 40;
  const Terrain t = TerrainGenerator(p).generate(1);
  const auto octree = OctreeTerrain::build(t.heightmap, OctreeParams{0.25, 1});
  std::vector<Eigen::Vector3d> dirs;
  for (int v = 0; v < 48; ++v) {
    for (int u = 0; u < 64; ++u)
      dirs.emplace_back((u - 32) / 60.0, (v - 24) / 60.0 + 0.5, -1.0);
  }
  const Eigen::Vector3d o(0, -5, 15);
  std::vector<RayHit> a(dirs.size());
  std::vector<RayHit> b(dirs.size());
  std::thread th([&] { octree->cast_batch(o, dirs, 60.0, a); });
  octree->cast_batch(o, dirs, 60.0, b);
  th.join();
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const RayHit s = octree->cast(o, dirs[i], 60.0);
    EXPECT_EQ(a[i].hit, s.hit);
    EXPECT_EQ(a[i].distance, s.distance);
    EXPECT_EQ(b[i].distance, s.distance);
  }
}

TEST(OctreeTerrain, ColumnTopsAgreeWithTheHeightmap) {
  const double res = 0.25;
  const Heightmap hm =
      make(161, 0.1, [](double x, double y) { return 0.2 * x - 0.1 * y + 0.3 * std::sin(x); });
  const auto octree = OctreeTerrain::build(hm, OctreeParams{res, 1});
  engine::Rng rng(3);
  for (int i = 0; i < 200; ++i) {
    const double x = rng.uniform(-7.5, 7.5);
    const double y = rng.uniform(-7.5, 7.5);
    const auto top = octree->top_height(x, y);
    ASSERT_TRUE(top.has_value());
    const double h = hm.height_at(x, y);
    // The column covers the surface over its footprint: top >= h, and no more than one voxel
    // plus the surface's rise across the voxel (|grad| <= 0.53, half-diagonal 0.177 m).
    EXPECT_GE(*top, h - 1e-5);
    EXPECT_LE(*top - h, res + 2.0 * 0.53 * 0.177 + 1e-6);
    EXPECT_TRUE(octree->occupied({x, y, h}));
    EXPECT_FALSE(octree->occupied({x, y, *top + 0.5 * res}));
  }
  EXPECT_GT(octree->leaf_count(), 0U);
}

TEST(OctreeTerrain, DiskCacheRoundTrip) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("msh_octree_cache_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const Heightmap hm = make(81, 0.25, [](double x, double y) { return 0.1 * x * y; });
  bool cached = true;
  const auto a = OctreeTerrain::load_or_build(hm, OctreeParams{0.25, 1}, dir, &cached);
  EXPECT_FALSE(cached);
  const auto b = OctreeTerrain::load_or_build(hm, OctreeParams{0.25, 1}, dir, &cached);
  EXPECT_TRUE(cached);
  EXPECT_EQ(a->leaf_count(), b->leaf_count());
  for (double x = -8; x <= 8; x += 1.3) {
    const RayHit ha = a->cast({x, 0, 10}, {0.3, 0.2, -1}, 50);
    const RayHit hb = b->cast({x, 0, 10}, {0.3, 0.2, -1}, 50);
    EXPECT_EQ(ha.hit, hb.hit);
    EXPECT_EQ(ha.distance, hb.distance);
  }
  // Another DEM or other parameters: another key.
  Heightmap other = hm;
  other.set_cell(3, 3, 7.0F);
  EXPECT_NE(OctreeTerrain::cache_key(hm, {0.25, 1}), OctreeTerrain::cache_key(other, {0.25, 1}));
  EXPECT_NE(OctreeTerrain::cache_key(hm, {0.25, 1}), OctreeTerrain::cache_key(hm, {0.25, 2}));
  // A corrupt file is an error naming it; a corrupt cache entry is rebuilt.
  const auto bad = dir / "bad.bt";
  std::ofstream(bad) << "not an octree";
  EXPECT_THROW(OctreeTerrain::load_bt(bad), std::runtime_error);
  const auto entry =
      dir / ("terrain_" + [&] {
        char buf[17];
        std::snprintf(buf, sizeof buf, "%016llx",
                      static_cast<unsigned long long>(OctreeTerrain::cache_key(hm, {0.25, 1})));
        return std::string(buf);
      }() + ".bt");
  ASSERT_TRUE(std::filesystem::exists(entry));
  std::ofstream(entry, std::ios::trunc) << "garbage";
  const auto c = OctreeTerrain::load_or_build(hm, OctreeParams{0.25, 1}, dir, &cached);
  EXPECT_FALSE(cached);
  EXPECT_EQ(c->leaf_count(), a->leaf_count());
  std::filesystem::remove_all(dir);
}

TEST(OctreeTerrain, RejectsBadParameters) {
  const Heightmap hm = make(11, 1.0, [](double, double) { return 0.0; });
  EXPECT_THROW(OctreeTerrain::build(hm, OctreeParams{0.0, 1}), std::invalid_argument);
  EXPECT_THROW(OctreeTerrain::build(hm, OctreeParams{1e-5, 1}), std::invalid_argument);
  EXPECT_THROW(OctreeTerrain::build(hm, OctreeParams{0.25, -1}), std::invalid_argument);
}

}  // namespace
}  // namespace msh::terrain
