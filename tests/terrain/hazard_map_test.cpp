#include "terrain/hazard_map.hpp"
#include "terrain/terrain_generator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>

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

double tan_deg(double d) {
  return std::tan(d * std::numbers::pi / 180.0);
}

TEST(HazardMap, SlopeOfAnalyticPlanes) {
  HazardLimits lim;
  lim.max_slope_deg = 10.0;
  for (double deg : {0.0, 5.0, 15.0, 30.0}) {
    // Tilted along a diagonal direction, so both gradient components count.
    const double g = tan_deg(deg) / std::sqrt(2.0);
    const Heightmap hm = make(41, 0.25, [g](double x, double y) { return 3.0 + g * (x + y); });
    const HazardMap map(hm, {}, lim);
    const HazardAssessment a = map.assess(0.3, -0.2);
    EXPECT_NEAR(a.slope_deg, deg, 0.01) << deg;
    EXPECT_LT(a.roughness, 1e-4);
    EXPECT_EQ(a.safe(), deg <= 10.0) << deg;
    EXPECT_EQ((a.flags & kHazardSlope) != 0, deg > 10.0);
    EXPECT_NEAR(map.cell(20, 20).slope_deg, deg, 0.01);
  }
}

TEST(HazardMap, SingleKnownRock) {
  const Heightmap hm = make(81, 0.1, [](double, double) { return 0.0; });
  HazardLimits lim;
  lim.clearance = 0.1;
  lim.footprint_radius = 1.0;
  lim.max_roughness = 10.0;  // judge the rock by the list here, not by roughness
  const Rock rock{Eigen::Vector2d(0.5, 0.0), 0.0, 0.4, 0.2};
  const std::vector<Rock> rocks{rock};
  const HazardMap map(hm, rocks, lim);
  // Touches when the centre distance < footprint radius + rock radius = 1.2 m.
  EXPECT_FALSE(map.is_safe(0.5, 0.0));
  EXPECT_EQ(map.assess(0.5 - 1.15, 0.0).flags, kHazardRock);
  EXPECT_DOUBLE_EQ(map.assess(0.5 - 1.15, 0.0).max_rock_height, 0.2);
  EXPECT_TRUE(map.is_safe(0.5 - 1.25, 0.0));
  EXPECT_TRUE(map.is_safe(0.5, 1.25));
  // A rock lower than the clearance is no hazard.
  const std::vector<Rock> low{Rock{Eigen::Vector2d(0.5, 0.0), 0.0, 0.16, 0.08}};
  EXPECT_TRUE(HazardMap(hm, low, lim).is_safe(0.5, 0.0));
}

TEST(HazardMap, RoughnessIsMaxDeviationFromThePlane) {
  // Flat 5 deg plane with one 0.3 m spike at the origin cell.
  const double g = tan_deg(5.0);
  Heightmap hm = make(41, 0.25, [g](double x, double) { return g * x; });
  hm.set_cell(20, 20, hm.cell(20, 20) + 0.3F);
  HazardLimits lim;
  lim.max_roughness = 0.1;
  const HazardMap map(hm, {}, lim);
  const HazardAssessment a = map.assess(0.0, 0.0);
  // n cells in a 1 m disc at 0.25 m: the plane absorbs 0.3 / n; the spike deviates by 0.3 (1 -
  // 1/n).
  EXPECT_GT(a.roughness, 0.27);
  EXPECT_LT(a.roughness, 0.3);
  EXPECT_TRUE(a.flags & kHazardRoughness);
  EXPECT_TRUE(map.is_safe(3.0, 3.0));
  EXPECT_GT(map.safe_fraction(), 0.3);
  EXPECT_LT(map.safe_fraction(), 1.0);
}

TEST(HazardMap, FootprintOutsideTheMapIsUnsafe) {
  const Heightmap hm = make(21, 0.5, [](double, double) { return 0.0; });
  const HazardMap map(hm, {}, HazardLimits{});
  EXPECT_TRUE(map.is_safe(0.0, 0.0));
  EXPECT_EQ(map.assess(4.5, 0.0).flags, kHazardOutside);
  EXPECT_EQ(map.assess(100.0, 0.0).flags, kHazardOutside);
  EXPECT_EQ(map.assess(std::nan(""), 0.0).flags, kHazardOutside);
  EXPECT_EQ(map.cell(0, 10).flags, kHazardOutside);
}

TEST(HazardMap, PrecomputedCellsEqualThePointAssessment) {
  GeneratorParams p;
  p.size_x = 40;
  p.size_y = 30;
  p.rock_abundance = 0.1;
  p.crater_density = 5000;
  const Terrain t = TerrainGenerator(p).generate(9);
  const HazardMap map(t, HazardLimits{});
  const HazardMap lazy(t, HazardLimits{}, HazardMap::Grid::kOnDemand);
  EXPECT_EQ(map.safe_fraction(), lazy.safe_fraction());
  int unsafe = 0;
  for (int r = 0; r < t.heightmap.rows(); r += 3) {
    for (int c = 0; c < t.heightmap.cols(); c += 3) {
      const Eigen::Vector2d xy = t.heightmap.cell_center(c, r);
      const HazardAssessment a = map.assess(xy.x(), xy.y());
      const HazardAssessment b = map.cell(c, r);
      ASSERT_EQ(lazy.cell(c, r).flags, b.flags);
      ASSERT_EQ(a.flags, b.flags) << c << "," << r;
      ASSERT_NEAR(a.slope_deg, b.slope_deg, 1e-9);
      ASSERT_NEAR(a.roughness, b.roughness, 1e-9);
      ASSERT_EQ(a.max_rock_height, b.max_rock_height);
      unsafe += a.safe() ? 0 : 1;
    }
  }
  EXPECT_GT(unsafe, 0);
}

TEST(HazardMap, RejectsBadLimits) {
  const Heightmap hm = make(5, 1.0, [](double, double) { return 0.0; });
  HazardLimits lim;
  lim.footprint_radius = 0.0;
  EXPECT_THROW(HazardMap(hm, {}, lim), std::invalid_argument);
  lim = HazardLimits{};
  lim.max_slope_deg = std::nan("");
  EXPECT_THROW(HazardMap(hm, {}, lim), std::invalid_argument);
}

// Unknown cells (a DEM's nodata): a footprint holding one is unsafe, however flat the fill
// there looks; a footprint clear of it is judged on its terrain as before.
TEST(HazardMap, UnknownCellsAreUnsafeWithTheirFootprint) {
  HazardLimits lim;
  lim.footprint_radius = 1.0;
  const int n = 41;
  const double res = 0.25;
  const Heightmap hm = make(n, res, [](double, double) { return 12.0; });
  std::vector<std::uint8_t> known(static_cast<std::size_t>(n) * n, 1);
  const int uc = 26;
  const int ur = 20;
  known[static_cast<std::size_t>(ur) * n + uc] = 0;
  const HazardMap map(hm, {}, lim, HazardMap::Grid::kPrecompute, known);
  const HazardMap lazy(hm, {}, lim, HazardMap::Grid::kOnDemand, known);
  const HazardMap all_known(hm, {}, lim);
  EXPECT_FALSE(map.known(uc, ur));
  EXPECT_TRUE(map.known(uc - 1, ur));
  const Eigen::Vector2d hole = hm.cell_center(uc, ur);
  int unsafe = 0;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const Eigen::Vector2d xy = hm.cell_center(c, r);
      const HazardAssessment a = map.cell(c, r);
      const bool inside = (xy - hole).norm() <= lim.footprint_radius + 1e-9;
      if (all_known.cell(c, r).flags & kHazardOutside) continue;
      EXPECT_EQ((a.flags & kHazardUnknown) != 0, inside) << c << "," << r;
      EXPECT_EQ(a.safe(), !inside) << c << "," << r;
      EXPECT_EQ(a.flags, lazy.cell(c, r).flags) << c << "," << r;
      EXPECT_EQ(a.flags, map.assess(xy.x(), xy.y()).flags) << c << "," << r;
      EXPECT_TRUE(all_known.cell(c, r).safe()) << c << "," << r;
      unsafe += a.safe() ? 0 : 1;
    }
  }
  // The footprint disc of r = 1 m on 0.25 m cells holds 49 cells: as many centres see the hole.
  EXPECT_EQ(unsafe, 49);
  // Off-grid points: a touchdown 0.9 m from the hole is unsafe, 1.2 m away safe.
  EXPECT_FALSE(map.assess(hole.x() - 0.9, hole.y()).safe());
  EXPECT_TRUE(map.assess(hole.x() - 1.2, hole.y()).safe());
  EXPECT_EQ(map.assess(hole.x(), hole.y() + 0.5).flags, kHazardUnknown);
  // The mask must match the grid.
  EXPECT_THROW(
      HazardMap(hm, {}, lim, HazardMap::Grid::kPrecompute, std::vector<std::uint8_t>(10, 1)),
      std::invalid_argument);
  // Through Terrain: its known mask is the one used.
  Terrain t;
  t.heightmap = hm;
  t.known = known;
  EXPECT_FALSE(HazardMap(t, lim).is_safe(hole.x(), hole.y()));
  EXPECT_LT(HazardMap(t, lim).safe_fraction(), all_known.safe_fraction());
}

}  // namespace
}  // namespace msh::terrain
