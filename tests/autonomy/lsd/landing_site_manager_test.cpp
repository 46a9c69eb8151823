#include <cmath>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "autonomy/lsd/landing_site_manager.hpp"
#include "lsd_test_support.hpp"

namespace msh::autonomy::lsd {
namespace {

constexpr TimeNs kSecond = 1'000'000'000;

LsdParams roomy() {
  LsdParams p;
  p.max_sites = 128;
  p.max_candidates_per_update = 128;
  return p;
}

/// Two nadir frames over `height` from 10 m above (x, y).
void observe(LandingSiteManager* lsm, const test::HeightFn& height, double x, double y, float k,
             TimeNs stamp, std::uint64_t seed = 1) {
  for (int i = 0; i < 2; ++i) {
    test::FrameSpec spec;
    spec.p_WC = Eigen::Vector3d(x, y, height(x, y) + 10.0);
    spec.min_xy = Eigen::Vector2d(x - 9.0, y - 9.0);
    spec.max_xy = Eigen::Vector2d(x + 9.0, y + 9.0);
    spec.k = k;
    spec.noise_seed = seed * 100 + static_cast<std::uint64_t>(i);
    spec.stamp = stamp + i * kSecond / 10;
    lsm->update(test::make_frame(height, spec));
  }
}

TEST(LandingSiteManager, FlatPlaneHasSitesEverywhere) {
  LandingSiteManager lsm(roomy());
  const auto flat = [](double, double) { return 2.0; };
  observe(&lsm, flat, 0.0, 0.0, 0.0002F, 0);
  ASSERT_FALSE(lsm.sites().empty());
  for (const LandingSite& s : lsm.sites()) {
    EXPECT_NEAR(s.position.z(), 2.0, 0.02);
    EXPECT_LT(s.slope, 1.0 * M_PI / 180.0);
    EXPECT_GE(s.clearance, lsm.params().min_clearance);
    EXPECT_GT(s.confidence, lsm.params().min_confidence);
  }
  // Every point of the observed interior has a site close by.
  for (double y = -5.0; y <= 5.0; y += 1.0) {
    for (double x = -5.0; x <= 5.0; x += 1.0) {
      const auto c = lsm.closest_safe(Eigen::Vector3d(x, y, 0.0));
      ASSERT_TRUE(c.has_value());
      EXPECT_LT((c->position.head<2>() - Eigen::Vector2d(x, y)).norm(),
                2.0 * lsm.params().site_separation)
          << x << "," << y;
    }
  }
}

TEST(LandingSiteManager, SlopeLimitDecides) {
  const auto plane = [](double deg) {
    const double g = std::tan(deg * M_PI / 180.0);
    return [g](double x, double y) { return g * (0.8 * x - 0.6 * y); };
  };
  LandingSiteManager steep(roomy());
  observe(&steep, plane(14.0), 0.0, 0.0, 0.0002F, 0);
  EXPECT_TRUE(steep.sites().empty());
  EXPECT_FALSE(steep.most_confident().has_value());
  LandingSiteManager gentle(roomy());
  observe(&gentle, plane(5.0), 0.0, 0.0, 0.0002F, 0);
  ASSERT_FALSE(gentle.sites().empty());
  for (const LandingSite& s : gentle.sites()) {
    EXPECT_NEAR(s.slope, 5.0 * M_PI / 180.0, 0.5 * M_PI / 180.0);
  }
}

std::vector<test::Rock> rocks() {
  // A deterministic field: big rocks (hazards) and pebbles (below the rock limit).
  std::vector<test::Rock> out;
  test::TestRng rng(42);
  for (int i = 0; i < 14; ++i) {
    // One draw per statement (DESIGN.md), in the braced list's left-to-right order.
    const double x = -8.0 + 16.0 * rng.uniform();
    const double y = -8.0 + 16.0 * rng.uniform();
    const double h = 0.1 + 0.2 * rng.uniform();
    const double r = 0.2 + 0.4 * rng.uniform();
    out.push_back({x, y, h, r});
  }
  for (int i = 0; i < 10; ++i) {
    const double x = -8.0 + 16.0 * rng.uniform();
    const double y = -8.0 + 16.0 * rng.uniform();
    out.push_back({x, y, 0.1, 0.03});
  }
  return out;
}

TEST(LandingSiteManager, RockFieldNoSiteHoldsARock) {
  const auto field = rocks();
  LandingSiteManager lsm(roomy());
  observe(&lsm, test::rock_field(field, 0.0), 0.0, 0.0, 0.0002F, 0);
  ASSERT_FALSE(lsm.sites().empty());
  const double r = lsm.params().footprint_radius;
  int hazardous = 0;
  for (const test::Rock& k : field) {
    hazardous += k.height > lsm.params().max_rock_height ? 1 : 0;
  }
  ASSERT_GT(hazardous, 10);
  for (const LandingSite& s : lsm.sites()) {
    for (const test::Rock& k : field) {
      if (k.height <= lsm.params().max_rock_height) {
        continue;
      }
      // Distance from the site centre to the rock's square.
      const double dx = std::max(0.0, std::abs(s.position.x() - k.x) - k.half);
      const double dy = std::max(0.0, std::abs(s.position.y() - k.y) - k.half);
      EXPECT_GT(std::hypot(dx, dy), r)
          << "site " << s.id << " holds a rock of " << k.height << " m at " << k.x << "," << k.y;
    }
  }
}

TEST(LandingSiteManager, NoisierDepthLowersConfidence) {
  const auto flat = [](double, double) { return 0.0; };
  LandingSiteManager clean(roomy());
  LandingSiteManager noisy(roomy());
  observe(&clean, flat, 0.0, 0.0, 0.0001F, 0);
  observe(&noisy, flat, 0.0, 0.0, 0.0003F, 0);
  ASSERT_TRUE(clean.most_confident().has_value());
  ASSERT_TRUE(noisy.most_confident().has_value());
  EXPECT_LT(noisy.most_confident()->confidence, clean.most_confident()->confidence);
  EXPECT_GT(noisy.most_confident()->sigma, clean.most_confident()->sigma);
  double mean_clean = 0.0;
  for (const auto& s : clean.sites()) {
    mean_clean += s.confidence / static_cast<double>(clean.sites().size());
  }
  double mean_noisy = 0.0;
  for (const auto& s : noisy.sites()) {
    mean_noisy += s.confidence / static_cast<double>(noisy.sites().size());
  }
  EXPECT_LT(mean_noisy, mean_clean);
}

TEST(LandingSiteManager, FinalCheckPassesOnFlatGround) {
  LandingSiteManager lsm(roomy());
  observe(
      &lsm, [](double, double) { return 1.0; }, 0.0, 0.0, 0.0002F, 0);
  const auto best = lsm.most_confident();
  ASSERT_TRUE(best.has_value());
  const FinalCheckResult r = lsm.final_check(best->id, 5 * kSecond);
  EXPECT_TRUE(r.ok) << r.reason;
  EXPECT_GE(r.points, lsm.params().final_check_min_points);
  EXPECT_GT(r.inlier_fraction, 0.9);
  EXPECT_TRUE(lsm.take_events().empty());
  EXPECT_TRUE(lsm.site(best->id).has_value());
}

TEST(LandingSiteManager, RejectedSiteIsNeverOfferedAgain) {
  LsdParams p = roomy();
  p.final_check_min_inliers = 1.0;  // nothing real passes: every check fails
  p.ransac_threshold = 1e-4;
  LandingSiteManager lsm(p);
  const auto flat = [](double, double) { return 1.0; };
  observe(&lsm, flat, 0.0, 0.0, 0.0003F, 0);
  const auto best = lsm.most_confident();
  ASSERT_TRUE(best.has_value());
  Event ev;
  const FinalCheckResult r = lsm.final_check(best->id, 3 * kSecond, &ev);
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.reason.empty());
  EXPECT_EQ(ev.name, events::kLandingSiteCheckFailed);
  EXPECT_EQ(ev.source, EventSource::kLandingSiteManager);
  EXPECT_EQ(ev.stamp, 3 * kSecond);
  const auto queued = lsm.take_events();
  ASSERT_EQ(queued.size(), 1U);
  EXPECT_EQ(queued[0].name, events::kLandingSiteCheckFailed);
  EXPECT_TRUE(lsm.is_rejected(best->id));
  EXPECT_FALSE(lsm.site(best->id).has_value());
  // The same ground seen again: no site on top of the rejected one.
  observe(&lsm, flat, 0.0, 0.0, 0.0003F, 4 * kSecond, 2);
  for (const LandingSite& s : lsm.sites()) {
    EXPECT_NE(s.id, best->id);
    EXPECT_GE((s.position - best->position).head<2>().norm(), p.merge_radius);
  }
  EXPECT_FALSE(lsm.final_check(best->id, 5 * kSecond).ok);
  EXPECT_TRUE(lsm.take_events().empty());  // no event for an already-rejected id
}

TEST(LandingSiteManager, SearchEndingEmptyRaisesNoLandingSitesFound) {
  LandingSiteManager lsm(roomy());
  lsm.begin_search(kSecond);
  const auto steep = [](double x, double) { return 0.5 * x; };
  observe(&lsm, steep, 0.0, 0.0, 0.0002F, kSecond);
  Event ev;
  EXPECT_FALSE(lsm.end_search(3 * kSecond, &ev));
  EXPECT_EQ(ev.name, events::kNoLandingSitesFound);
  EXPECT_NEAR(ev.measurement, 2.0, 1e-9);
  ASSERT_EQ(lsm.take_events().size(), 1U);

  lsm.begin_search(4 * kSecond);
  observe(
      &lsm, [](double, double) { return 0.0; }, 100.0, 0.0, 0.0002F, 4 * kSecond);
  EXPECT_TRUE(lsm.end_search(5 * kSecond));
  EXPECT_TRUE(lsm.take_events().empty());
}

TEST(LandingSiteManager, SitesAlongTheFlightSurviveTheRollingMapThenAge) {
  LsdParams p = roomy();
  p.max_site_age_ns = 20 * kSecond;
  LandingSiteManager lsm(p);
  const auto flat = [](double, double) { return 0.0; };
  // Fly 60 m east in 6 m steps, one pair of frames every second.
  for (int i = 0; i <= 10; ++i) {
    observe(&lsm, flat, 6.0 * i, 0.0, 0.0002F, i * kSecond, static_cast<std::uint64_t>(i) + 1);
  }
  EXPECT_GT(lsm.map_centre().x(), 50.0);
  const auto behind = lsm.closest_safe(Eigen::Vector3d(0.0, 0.0, 0.0));
  ASSERT_TRUE(behind.has_value());
  EXPECT_LT(behind->position.head<2>().norm(), 3.0);  // kept although out of the map
  EXPECT_LT(behind->last_seen, 6 * kSecond);          // confirmed only while the map held it
  // Hover at the end long enough: sites behind age out, those under the vehicle stay.
  for (int i = 11; i <= 35; i += 4) {
    observe(&lsm, flat, 60.0, 0.0, 0.0002F, i * kSecond, static_cast<std::uint64_t>(i) + 1);
  }
  ASSERT_FALSE(lsm.sites().empty());
  for (const LandingSite& s : lsm.sites()) {
    EXPECT_GT(s.position.x(), 40.0);
  }
  EXPECT_LE(static_cast<int>(lsm.sites().size()), p.max_sites);
}

/// Frames of the 45-degree-down camera flying east at `agl` over `height`, 2 m apart (the
/// search speed at 1 Hz), from x0 to x1.
/// Ground samples `spacing` apart: 0.15 m is about the vehicle camera's pixel footprint at 8 m
/// (slant range / 55.4 px), 0.5 m at 20 m.
TimeNs fly_tilted(LandingSiteManager* lsm, const test::HeightFn& height, double x0, double x1,
                  double agl, float k, TimeNs stamp, double spacing = 0.15) {
  for (double x = x0; x <= x1; x += 2.0) {
    test::FrameSpec spec;
    spec.p_WC = Eigen::Vector3d(x, 0.0, height(x, 0.0) + agl);
    spec.q_WC = test::tilted(M_PI / 4.0, 0.0);
    spec.min_xy = Eigen::Vector2d(x - 2.0, -12.0);
    spec.max_xy = Eigen::Vector2d(x + 30.0, 12.0);
    spec.spacing = spacing;
    spec.half_fov = 0.5;
    spec.k = k;
    spec.noise_seed = static_cast<std::uint64_t>(stamp / kSecond) + 1;
    spec.stamp = stamp;
    lsm->update(test::make_frame(height, spec));
    stamp += kSecond;
  }
  return stamp;
}

TEST(LandingSiteManager, FinalCheckAgreesWithTheSegmentationOnAndOffTheMap) {
  // Flat ground seen from 8 m by the tilted camera with the scenarios' SfM noise: far points
  // are too noisy for the finest layer, and a check that counted them (alone in a rock-sized
  // cell, one reads as a rock at 2 sigma) refused sites the map had rightly offered.
  const auto flat = [](double, double) { return 1.0; };
  LandingSiteManager on_map(roomy());
  fly_tilted(&on_map, flat, 0.0, 10.0, 8.0, 0.0002F, 0);
  ASSERT_FALSE(on_map.sites().empty());
  const std::vector<LandingSite> found = on_map.sites();
  for (const LandingSite& s : found) {
    const FinalCheckResult r = on_map.final_check(s.id, 20 * kSecond);
    EXPECT_TRUE(r.ok) << "site " << s.id << " on the map: " << r.reason;
  }
  // The same sites once the vehicle has flown on and the rolling map no longer holds them:
  // the check builds a map of the same kind from the kept raw points.
  LandingSiteManager off_map(roomy());
  const TimeNs t = fly_tilted(&off_map, flat, 0.0, 10.0, 8.0, 0.0002F, 0);
  fly_tilted(&off_map, flat, 12.0, 80.0, 30.0, 0.0002F, t, 0.7);  // blind: nothing new
  EXPECT_GT(off_map.map_centre().x(), 60.0);
  ASSERT_FALSE(off_map.sites().empty());
  int checked = 0;
  for (const LandingSite& s : off_map.sites()) {
    if (s.position.x() > 30.0) continue;
    const FinalCheckResult r = off_map.final_check(s.id, 200 * kSecond);
    EXPECT_TRUE(r.ok) << "site " << s.id << " off the map: " << r.reason;
    ++checked;
  }
  EXPECT_GT(checked, 0);
  // A rock the size of the limit in a site's footprint fails the check off the map too.
  const LandingSite victim = off_map.sites().front();
  const auto rocky = test::rock_field(
      {test::Rock{victim.position.x() + 0.3, victim.position.y(), 0.15, 0.25}}, 1.0);
  LandingSiteManager rock_lsm(roomy());
  fly_tilted(&rock_lsm, rocky, 0.0, 10.0, 8.0, 0.0002F, 0);
  for (const LandingSite& s : rock_lsm.sites()) {
    EXPECT_GT((s.position - victim.position).head<2>().norm(), rock_lsm.params().footprint_radius)
        << "a site offered with the rock in its footprint";
  }
}

TEST(LandingSiteManager, FailedSiteDownWeightsItsNeighbourhood) {
  LsdParams p = roomy();
  p.final_check_min_inliers = 1.0;  // nothing real passes: every check fails
  p.ransac_threshold = 1e-4;
  LandingSiteManager lsm(p);
  observe(
      &lsm, [](double, double) { return 1.0; }, 0.0, 0.0, 0.0003F, 0);
  const auto best = lsm.most_confident();
  ASSERT_TRUE(best.has_value());
  const std::vector<LandingSite> before = lsm.sites();
  ASSERT_FALSE(lsm.final_check(best->id, 3 * kSecond).ok);
  int near = 0;
  for (const LandingSite& s : lsm.sites()) {
    const double d = (s.position - best->position).head<2>().norm();
    for (const LandingSite& b : before) {
      if (b.id != s.id) continue;
      if (d < p.rejected_falloff) {
        EXPECT_NEAR(s.confidence, b.confidence * d / p.rejected_falloff, 1e-9) << s.id;
        ++near;
      } else {
        EXPECT_DOUBLE_EQ(s.confidence, b.confidence) << s.id;
      }
    }
  }
  EXPECT_GT(near, 0);
  // Seen again, the neighbours keep the weight (the map re-assesses them every frame).
  observe(
      &lsm, [](double, double) { return 1.0; }, 0.0, 0.0, 0.0003F, 4 * kSecond, 2);
  for (const LandingSite& s : lsm.sites()) {
    const double d = (s.position - best->position).head<2>().norm();
    if (d < p.rejected_falloff) {
      EXPECT_LE(s.confidence, d / p.rejected_falloff + 1e-9) << s.id;
    }
  }
}

TEST(LandingSiteManager, FallbackSitesFoundLowAreKeptThroughACruise) {
  // Sites seen around the takeoff point (the climb's low frames) stay offered through a
  // 15-minute cruise at 20 m, where the camera resolves no rock and confirms nothing
  // (docs/decisions.md "LSD and the cruise height").
  LandingSiteManager lsm;  // the shipped parameters
  const auto flat = [](double, double) { return 0.0; };
  TimeNs t = fly_tilted(&lsm, flat, -10.0, 0.0, 6.0, 0.0002F, 0);
  std::vector<int> found;
  for (const LandingSite& s : lsm.sites())
    found.push_back(s.id);
  ASSERT_FALSE(found.empty());
  for (int leg = 0; leg < 15; ++leg) {  // 15 x 60 frames of cruise, one per second
    const double x0 = 20.0 + 300.0 * leg;
    t = fly_tilted(&lsm, flat, x0, x0 + 118.0, 20.0, 0.0002F, t, 0.5);
  }
  EXPECT_GE(t, 900 * kSecond);
  for (const int id : found)
    EXPECT_TRUE(lsm.site(id).has_value()) << "site " << id;
  const auto home = lsm.closest_safe(Eigen::Vector3d::Zero());
  ASSERT_TRUE(home.has_value());
  EXPECT_LT(home->position.head<2>().norm(), 30.0);
}

TEST(LandingSiteManager, BoundedList) {
  LsdParams p;
  p.max_sites = 5;
  LandingSiteManager lsm(p);
  observe(
      &lsm, [](double, double) { return 0.0; }, 0.0, 0.0, 0.0002F, 0);
  EXPECT_EQ(lsm.sites().size(), 5U);
  for (std::size_t i = 1; i < lsm.sites().size(); ++i) {
    EXPECT_GE(lsm.sites()[i - 1].confidence, lsm.sites()[i].confidence);
  }
}

TEST(LandingSiteManager, DeterministicBitForBit) {
  const auto field = test::rock_field(rocks(), 0.5);
  auto run = [&field]() {
    LandingSiteManager lsm(roomy());
    for (int i = 0; i < 4; ++i) {
      test::FrameSpec spec;
      spec.p_WC = Eigen::Vector3d(-6.0 + 4.0 * i, 1.0, 12.0);
      spec.q_WC = test::tilted(M_PI / 4.0, 0.0);
      spec.min_xy = Eigen::Vector2d(-12.0, -12.0);
      spec.max_xy = Eigen::Vector2d(20.0, 14.0);
      spec.half_fov = 0.5;
      spec.k = 0.0001F;
      spec.noise_seed = 11 + static_cast<std::uint64_t>(i);
      spec.stamp = i * kSecond;
      lsm.update(test::make_frame(field, spec));
    }
    std::vector<LandingSite> out = lsm.sites();
    if (!out.empty()) {
      const FinalCheckResult r = lsm.final_check(out.front().id, 10 * kSecond);
      out.push_back(LandingSite{});
      out.back().confidence = r.inlier_fraction;
      out.back().slope = r.slope;
    }
    return out;
  };
  const auto a = run();
  const auto b = run();
  ASSERT_GT(a.size(), 1U);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);
    EXPECT_EQ(std::memcmp(a[i].position.data(), b[i].position.data(), sizeof(double) * 3), 0);
    EXPECT_EQ(std::memcmp(&a[i].confidence, &b[i].confidence, sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(&a[i].slope, &b[i].slope, sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(&a[i].roughness, &b[i].roughness, sizeof(double)), 0);
    EXPECT_EQ(a[i].first_seen, b[i].first_seen);
    EXPECT_EQ(a[i].last_seen, b[i].last_seen);
  }
}

}  // namespace
}  // namespace msh::autonomy::lsd
