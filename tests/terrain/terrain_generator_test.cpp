#include "terrain/terrain_generator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>

namespace msh::terrain {
namespace {

GeneratorParams small_params() {
  GeneratorParams p;
  p.size_x = 64.0;
  p.size_y = 48.0;
  p.resolution = 0.25;
  p.crater_density = 2000.0;
  p.rock_abundance = 0.08;
  return p;
}

TEST(TerrainGenerator, SameSeedSameTerrainBitForBit) {
  const TerrainGenerator gen(small_params());
  const Terrain a = gen.generate(42);
  const Terrain b = gen.generate(42);
  ASSERT_EQ(a.heightmap.data().size(), b.heightmap.data().size());
  EXPECT_EQ(0, std::memcmp(a.heightmap.data().data(), b.heightmap.data().data(),
                           a.heightmap.data().size() * sizeof(float)));
  ASSERT_EQ(a.rocks.size(), b.rocks.size());
  ASSERT_EQ(a.craters.size(), b.craters.size());
  ASSERT_FALSE(a.rocks.empty());
  ASSERT_FALSE(a.craters.empty());
  for (std::size_t i = 0; i < a.rocks.size(); ++i) {
    EXPECT_EQ(a.rocks[i].center, b.rocks[i].center);
    EXPECT_EQ(a.rocks[i].diameter, b.rocks[i].diameter);
  }
  const Terrain c = gen.generate(43);
  EXPECT_NE(0, std::memcmp(a.heightmap.data().data(), c.heightmap.data().data(),
                           a.heightmap.data().size() * sizeof(float)));
}

TEST(TerrainGenerator, GridMatchesParams) {
  GeneratorParams p = small_params();
  p.center = Eigen::Vector2d(10.0, -5.0);
  const Terrain t = TerrainGenerator(p).generate(1);
  EXPECT_EQ(t.heightmap.cols(), 257);
  EXPECT_EQ(t.heightmap.rows(), 193);
  EXPECT_DOUBLE_EQ(t.heightmap.resolution(), 0.25);
  EXPECT_NEAR(t.heightmap.min_xy().x(), 10.0 - 32.0, 1e-12);
  EXPECT_NEAR(t.heightmap.max_xy().y(), -5.0 + 24.0, 1e-12);
}

TEST(TerrainGenerator, RegionalSlopeIsThePlaneAsked) {
  GeneratorParams p = small_params();
  p.fbm_amplitude = 0.0;
  p.crater_density = 0.0;
  p.rock_abundance = 0.0;
  p.slope_deg = 10.0;
  p.slope_azimuth_deg = 90.0;  // downhill to the east
  const Terrain t = TerrainGenerator(p).generate(3);
  const double drop = t.heightmap.height_at(-10.0, 0.0) - t.heightmap.height_at(10.0, 0.0);
  EXPECT_NEAR(drop, 20.0 * std::tan(10.0 * std::numbers::pi / 180.0), 1e-4);
  EXPECT_NEAR(t.heightmap.height_at(0.0, -10.0), t.heightmap.height_at(0.0, 10.0), 1e-4);
}

// Crater size-frequency: N(>=D) / N(>=Dmin) = (D / Dmin)^-b (power law, cumulative).
TEST(TerrainGenerator, CraterCountAndSizeFrequencyFollowThePowerLaw) {
  GeneratorParams p;
  p.size_x = 200.0;
  p.size_y = 200.0;
  p.resolution = 1.0;
  p.fbm_octaves = 0;
  p.rock_abundance = 0.0;
  p.crater_density = 20000.0;  // per km^2 with D >= 2 m
  p.crater_min_diameter = 2.0;
  p.crater_max_diameter = 40.0;
  p.crater_sfd_slope = 2.0;
  const TerrainGenerator gen(p);
  const double expected = gen.expected_crater_count();
  EXPECT_NEAR(expected, 20000.0 * 0.04 * (1.0 - 0.0025), 1e-6);
  const Terrain t = gen.generate(7);
  const auto n = static_cast<double>(t.craters.size());
  EXPECT_NEAR(n, expected, 4.0 * std::sqrt(expected));
  const auto n4 = static_cast<double>(std::count_if(
      t.craters.begin(), t.craters.end(), [](const Crater& c) { return c.diameter >= 4.0; }));
  const auto n8 = static_cast<double>(std::count_if(
      t.craters.begin(), t.craters.end(), [](const Crater& c) { return c.diameter >= 8.0; }));
  // Truncated at Dmax: P(D >= x) = (x^-b - Dmax^-b) / (Dmin^-b - Dmax^-b).
  auto frac = [](double x) {
    return (std::pow(x, -2.0) - std::pow(40.0, -2.0)) / (0.25 - std::pow(40.0, -2.0));
  };
  EXPECT_NEAR(n4 / n, frac(4.0), 4.0 * std::sqrt(frac(4.0) * (1 - frac(4.0)) / n));
  EXPECT_NEAR(n8 / n, frac(8.0), 4.0 * std::sqrt(frac(8.0) * (1 - frac(8.0)) / n));
  for (const Crater& c : t.craters) {
    EXPECT_GE(c.diameter, 2.0);
    EXPECT_LE(c.diameter, 40.0);
    EXPECT_LE(c.depth, 0.196 * c.diameter + 1e-12);
    EXPECT_GE(c.depth, 0.196 * (1.0 - p.crater_degradation) * c.diameter - 1e-12);
  }
}

// Profile of an isolated crater: floor at rim - depth, rim crest at the rim height, ejecta
// (r/R)^-3 (McGetchin et al. 1973) blended to zero at 3 R.
TEST(TerrainGenerator, IsolatedCraterHasPikeDepthAndRim) {
  GeneratorParams p;
  p.size_x = 200.0;
  p.size_y = 200.0;
  p.resolution = 0.1;
  p.fbm_octaves = 0;
  p.rock_abundance = 0.0;
  p.crater_density = 300.0;
  p.crater_min_diameter = 10.0;
  p.crater_max_diameter = 20.0;
  p.crater_degradation = 0.0;
  const Terrain t = TerrainGenerator(p).generate(11);
  ASSERT_GE(t.craters.size(), 2U);
  bool checked = false;
  for (const Crater& c : t.craters) {
    const double reach = 1.5 * c.diameter;
    bool isolated = c.center.x() - reach > t.heightmap.min_xy().x() &&
                    c.center.x() + reach < t.heightmap.max_xy().x() &&
                    c.center.y() - reach > t.heightmap.min_xy().y() &&
                    c.center.y() + reach < t.heightmap.max_xy().y();
    for (const Crater& o : t.craters) {
      if (&o != &c && (o.center - c.center).norm() < 1.5 * (c.diameter + o.diameter))
        isolated = false;
    }
    if (!isolated) continue;
    // Pike (1977): d = 0.196 D, h = 0.036 D for a fresh crater.
    EXPECT_NEAR(c.depth, 0.196 * c.diameter, 1e-12);
    EXPECT_NEAR(c.rim_height, 0.036 * c.diameter, 1e-12);
    const Eigen::Vector2d x0 = c.center;
    const double r = c.diameter / 2.0;
    EXPECT_NEAR(t.heightmap.height_at(x0.x(), x0.y()), c.rim_height - c.depth, 0.01 * c.depth);
    EXPECT_NEAR(t.heightmap.height_at(x0.x() + r, x0.y()), c.rim_height,
                0.05 * c.rim_height + 0.01);
    const double ej = c.rim_height * (1.0 / 8.0 - 1.0 / 27.0) / (1.0 - 1.0 / 27.0);
    EXPECT_NEAR(t.heightmap.height_at(x0.x(), x0.y() + 2.0 * r), ej, 0.02 * c.rim_height + 1e-3);
    EXPECT_NEAR(t.heightmap.height_at(x0.x() - 3.2 * r, x0.y()), 0.0, 1e-6);
    checked = true;
  }
  EXPECT_TRUE(checked) << "no isolated crater to check";
}

TEST(TerrainGenerator, GolombekRappModelValues) {
  // q(k) = 1.79 + 0.152 / k; at k = 0.05: q = 4.83, F(1 m) = 0.05 exp(-4.83).
  EXPECT_NEAR(rock_cumulative_area(0.05, 1.0), 0.05 * std::exp(-4.83), 1e-15);
  EXPECT_NEAR(rock_cumulative_area(0.1, 0.0), 0.1, 1e-15);
  EXPECT_NEAR(rock_cumulative_area(0.2, 0.5), 0.2 * std::exp(-0.5 * 2.55), 1e-15);
}

// Rock statistics: the generated rocks' cumulative fractional area F(>=D) matches
// Golombek & Rapp (1997) F_k(D) - F_k(Dmax).
TEST(TerrainGenerator, RockFractionalAreaMatchesGolombekRapp) {
  GeneratorParams p;
  p.size_x = 120.0;
  p.size_y = 120.0;
  p.resolution = 0.5;
  p.fbm_octaves = 0;
  p.crater_density = 0.0;
  p.rock_abundance = 0.12;
  p.rock_min_diameter = 0.2;
  p.rock_max_diameter = 3.0;
  const TerrainGenerator gen(p);
  const Terrain t = gen.generate(5);
  EXPECT_NEAR(static_cast<double>(t.rocks.size()), gen.expected_rock_count(),
              4.0 * std::sqrt(gen.expected_rock_count()));
  const double area = p.size_x * p.size_y;
  for (double d0 : {0.2, 0.4, 0.8}) {
    double covered = 0.0;
    int n = 0;
    for (const Rock& r : t.rocks) {
      if (r.diameter >= d0) {
        covered += std::numbers::pi * r.diameter * r.diameter / 4.0;
        ++n;
      }
    }
    const double model = rock_cumulative_area(0.12, d0) - rock_cumulative_area(0.12, 3.0);
    // Relative tolerance: a few times the Poisson error of the count (area is dominated by few).
    const double tol = std::max(0.08, 4.0 / std::sqrt(std::max(n, 1)));
    EXPECT_NEAR(covered / area / model, 1.0, tol) << "D >= " << d0 << " (" << n << " rocks)";
  }
  for (const Rock& r : t.rocks) {
    EXPECT_DOUBLE_EQ(r.height, 0.5 * r.diameter);  // Golombek et al. 2003: h ~ 0.5 D
  }
  // Each rock stands in the heightmap: the surface at its centre reaches its top (cells near it).
  int tall = 0;
  for (const Rock& r : t.rocks) {
    if (r.diameter < 1.0) continue;
    EXPECT_GE(t.heightmap.height_at(r.center.x(), r.center.y()), r.base_z + 0.5 * r.height);
    ++tall;
  }
  EXPECT_GT(tall, 0);
}

TEST(TerrainGenerator, RejectsBadParameters) {
  auto bad = [](auto mutate) {
    GeneratorParams p;
    mutate(p);
    EXPECT_THROW(TerrainGenerator{p}, std::invalid_argument);
  };
  bad([](GeneratorParams& p) { p.resolution = 0.0; });
  bad([](GeneratorParams& p) { p.resolution = std::nan(""); });
  bad([](GeneratorParams& p) { p.size_x = -1.0; });
  bad([](GeneratorParams& p) {
    p.size_x = 1e6;
    p.resolution = 0.01;
  });
  bad([](GeneratorParams& p) { p.fbm_roughness = 1.5; });
  bad([](GeneratorParams& p) {
    p.crater_min_diameter = 50.0;
    p.crater_max_diameter = 10.0;
  });
  bad([](GeneratorParams& p) { p.rock_abundance = 0.9; });
  bad([](GeneratorParams& p) { p.rock_min_diameter = 1e-4; });
  bad([](GeneratorParams& p) { p.slope_deg = 90.0; });
}

}  // namespace
}  // namespace msh::terrain
