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

// Planes are fitted only near observable cells, over a window of the map around them: every
// observed cell, and everything derived from it (rock filter, safety, clearance, candidates),
// equals the fit-everywhere whole-map reference. The window's sums start at its corner, not the
// map's, so doubles agree to rounding (~1e-15) and the cells' float values to a few ulps.
// A segmenter writes only a window of its output grid; reused frame after frame (as the Landing
// Site Manager does) it must leave no cell of an earlier window behind.
TEST(HazardSegmenter, ReusedGridEqualsAFreshSegmentation) {
  LsdParams p;
  auto patch_map = [&](double cx, double cy) {
    ElevationMap map(p);
    map.follow(Eigen::Vector2d::Zero());
    std::vector<HeightSample> s;
    for (double y = cy - 3.0; y <= cy + 3.0; y += 0.05) {
      for (double x = cx - 3.0; x <= cx + 3.0; x += 0.05) {
        s.push_back({Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y), 0.0F), 0.01F});
      }
    }
    map.insert(s);
    return map;
  };
  const ElevationMap west = patch_map(-7.0, 4.0);
  const ElevationMap east = patch_map(6.0, -5.0);
  HazardSegmenter reused(p);
  HazardGrid grid;
  reused.segment(west, &grid);
  int west_safe = 0;
  for (const HazardCell& h : grid.data)
    west_safe += h.safe ? 1 : 0;
  EXPECT_GT(west_safe, 100);
  reused.segment(east, &grid);
  HazardSegmenter fresh(p);
  HazardGrid expected;
  fresh.segment(east, &expected);
  ASSERT_EQ(grid.data.size(), expected.data.size());
  for (std::size_t i = 0; i < grid.data.size(); ++i) {
    const HazardCell& a = grid.data[i];
    const HazardCell& b = expected.data[i];
    ASSERT_EQ(a.observed, b.observed) << i;
    ASSERT_EQ(a.safe, b.safe) << i;
    ASSERT_EQ(a.clearance, b.clearance) << i;
    ASSERT_EQ(a.rock, b.rock) << i;
    ASSERT_EQ(a.slope, b.slope) << i;
  }
  // And after a frame with nothing observable, nothing is left at all.
  reused.segment(ElevationMap(p), &grid);
  for (const HazardCell& h : grid.data)
    ASSERT_FALSE(h.observed || h.safe || h.clearance > 0.0F);
}

TEST(HazardSegmenter, FittingOnlyNearObservableCellsChangesNoObservedCell) {
  LsdParams p;
  ElevationMap map(p);
  map.follow(Eigen::Vector2d::Zero());
  std::vector<HeightSample> s;
  // Precise points (finest layer) over a 6 x 6 m patch with a rock; noisy points (coarse layers
  // only) over the rest of the map.
  for (double y = -12.0; y <= 12.0; y += 0.05) {
    for (double x = -12.0; x <= 12.0; x += 0.05) {
      const bool patch = std::abs(x - 3.0) < 3.0 && std::abs(y + 2.0) < 3.0;
      const double z = 0.05 * x + (std::hypot(x - 4.0, y + 1.0) < 0.15 ? 0.2 : 0.0);
      s.push_back(
          {Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)),
           patch ? 0.01F : 0.15F});
    }
  }
  map.insert(s);
  HazardSegmenter fast(p);
  HazardSegmenter reference(p, /*everywhere=*/true);
  HazardGrid a;
  HazardGrid b;
  fast.segment(map, &a);
  reference.segment(map, &b);
  ASSERT_EQ(a.data.size(), b.data.size());
  int observed = 0;
  int safe = 0;
  int skipped = 0;
  for (std::size_t i = 0; i < a.data.size(); ++i) {
    const HazardCell& x = a.data[i];
    const HazardCell& y = b.data[i];
    ASSERT_EQ(x.observed, y.observed) << i;
    if (!y.observed) {
      // Unobserved cells carry no hazard values, fitted or not.
      EXPECT_EQ(x.slope, 0.0F) << i;
      EXPECT_EQ(y.slope, 0.0F) << i;
      EXPECT_EQ(x.coverage, 0.0F) << i;
      // A plane the reference fitted and the fast path did not: footprint_deviation says +inf.
      const Eigen::Vector2d xy =
          a.centre(static_cast<int>(i) % a.cells, static_cast<int>(i) / a.cells);
      skipped += std::isinf(fast.footprint_deviation(xy)) &&
                         std::isfinite(reference.footprint_deviation(xy))
                     ? 1
                     : 0;
      continue;
    }
    ++observed;
    safe += y.safe ? 1 : 0;
    EXPECT_FLOAT_EQ(x.slope, y.slope) << i;
    EXPECT_FLOAT_EQ(x.roughness, y.roughness) << i;
    EXPECT_FLOAT_EQ(x.rock, y.rock) << i;
    EXPECT_FLOAT_EQ(x.sigma, y.sigma) << i;
    EXPECT_FLOAT_EQ(x.plane_z, y.plane_z) << i;
    EXPECT_EQ(x.safe, y.safe) << i;
    EXPECT_FLOAT_EQ(x.clearance, y.clearance) << i;
    EXPECT_FLOAT_EQ(x.confidence, y.confidence) << i;
  }
  EXPECT_GT(observed, 300);
  EXPECT_GT(safe, 0);
  EXPECT_GT(skipped, 1000);  // the coarse-only rest was not fitted
  const auto ca = fast.candidates(a);
  const auto cb = reference.candidates(b);
  ASSERT_EQ(ca.size(), cb.size());
  for (std::size_t k = 0; k < ca.size(); ++k)
    EXPECT_EQ(ca[k].p_W, cb[k].p_W);
  // (The planes are kept as floats: 1e-6 m.)
  EXPECT_NEAR(fast.footprint_deviation({3.0, -2.0}), reference.footprint_deviation({3.0, -2.0}),
              1e-6);

  // Only coarse data: nothing observable, nothing fitted, nothing safe.
  ElevationMap coarse(p);
  coarse.follow(Eigen::Vector2d::Zero());
  for (HeightSample& h : s)
    h.sigma = 0.15F;
  coarse.insert(s);
  fast.segment(coarse, &a);
  for (const HazardCell& h : a.data)
    ASSERT_FALSE(h.observed);
  EXPECT_TRUE(fast.candidates(a).empty());
}

}  // namespace
}  // namespace msh::autonomy::lsd
