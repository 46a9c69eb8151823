#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "autonomy/lsd/hazard_segmenter.hpp"
#include "lsd_test_support.hpp"

namespace msh::autonomy::lsd {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// A map filled from `height` on a 5 cm grid over +-extent, sigma 1 cm.
ElevationMap filled_map(const LsdParams& p, const test::HeightFn& height, double extent) {
  ElevationMap map(p);
  map.follow(Eigen::Vector2d::Zero());
  std::vector<HeightSample> s;
  for (double y = -extent; y <= extent; y += 0.05) {
    for (double x = -extent; x <= extent; x += 0.05) {
      s.push_back({Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y),
                                   static_cast<float>(height(x, y))),
                   0.01F});
    }
  }
  map.insert(s);
  return map;
}

TEST(HazardSegmenter, SlopeOfATiltedPlaneIsItsTilt) {
  LsdParams p;
  for (double deg : {0.0, 5.0, 8.0, 15.0}) {
    const double g = std::tan(deg * kDeg);
    const ElevationMap map = filled_map(
        p, [g](double x, double y) { return 3.0 + g * (0.6 * x + 0.8 * y); }, 10.0);
    HazardSegmenter seg(p);
    HazardGrid grid;
    seg.segment(map, &grid);
    const HazardCell* h = grid.at(1.1, -0.9);
    ASSERT_NE(h, nullptr);
    ASSERT_TRUE(h->observed);
    EXPECT_NEAR(h->slope, deg * kDeg, 0.05 * kDeg) << deg;
    // The slope inside a 0.2 m cell counts as spread: 0.2 tan(15 deg) / sqrt(12) = 0.015 m.
    EXPECT_LT(h->roughness, deg <= 5.0 ? 0.006 : 0.02) << deg;
    EXPECT_LT(h->rock, deg <= 5.0 ? 0.012 : 0.04) << deg;
    const Eigen::Vector2d c =
        grid.centre(static_cast<int>((1.1 - grid.origin.x()) / grid.resolution),
                    static_cast<int>((-0.9 - grid.origin.y()) / grid.resolution));
    EXPECT_NEAR(h->plane_z, 3.0 + g * (0.6 * c.x() + 0.8 * c.y()), 1e-3);
    EXPECT_EQ(h->safe, deg < 10.0) << deg;
  }
}

TEST(HazardSegmenter, StepIsARockOverTheFootprintOnly) {
  LsdParams p;
  const ElevationMap map = filled_map(
      p, [](double x, double) { return x > 0.0 ? 0.3 : 0.0; }, 10.0);
  HazardSegmenter seg(p);
  HazardGrid grid;
  seg.segment(map, &grid);
  const HazardCell* at_step = grid.at(-0.1, 0.0);
  ASSERT_NE(at_step, nullptr);
  EXPECT_GT(at_step->rock, 0.1);
  EXPECT_FALSE(at_step->safe);
  const HazardCell* far = grid.at(-4.0, 0.0);
  ASSERT_NE(far, nullptr);
  EXPECT_TRUE(far->safe);
  EXPECT_LT(far->rock, 0.01);
  // Clearance of a cell 4 m from the step: about 4 m less the footprint-wide unsafe band.
  EXPECT_GT(far->clearance, 2.0);
  EXPECT_LT(far->clearance, 4.0);
}

TEST(HazardSegmenter, CandidatesAreSpacedAndClear) {
  LsdParams p;
  const ElevationMap map = filled_map(
      p, [](double, double) { return 0.0; }, 10.0);
  HazardSegmenter seg(p);
  HazardGrid grid;
  seg.segment(map, &grid);
  const auto cands = seg.candidates(grid);
  ASSERT_FALSE(cands.empty());
  EXPECT_LE(static_cast<int>(cands.size()), p.max_candidates_per_update);
  for (std::size_t i = 0; i < cands.size(); ++i) {
    EXPECT_GE(cands[i].hazard.clearance, p.min_clearance);
    if (i > 0) {
      EXPECT_LE(cands[i].hazard.confidence, cands[i - 1].hazard.confidence);
    }
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GE((cands[i].p_W - cands[j].p_W).head<2>().norm(), p.site_separation - 1e-9);
    }
  }
  // The first is the most confident of all candidate cells.
  float best = 0.0F;
  for (const HazardCell& h : grid.data) {
    if (h.safe && h.clearance >= p.min_clearance) {
      best = std::max(best, h.confidence);
    }
  }
  EXPECT_EQ(cands.front().hazard.confidence, best);
}

TEST(HazardSegmenter, UnobservedMapHasNoSafeCell) {
  LsdParams p;
  ElevationMap map(p);
  map.follow(Eigen::Vector2d::Zero());
  HazardSegmenter seg(p);
  HazardGrid grid;
  seg.segment(map, &grid);
  for (const HazardCell& h : grid.data) {
    ASSERT_FALSE(h.safe);
  }
  EXPECT_TRUE(seg.candidates(grid).empty());
}

}  // namespace
}  // namespace msh::autonomy::lsd
