// LSD scored against ground truth (issue 6): >= 20 generated Mars terrains, depth frames ray-cast
// from a 45-degree-down camera along a flight line, every detected and every selected site
// scored with the terrain's HazardMap. Prints precision and recall; asserts zero unsafe sites
// among those selected for landing.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "autonomy/lsd/landing_site_manager.hpp"
#include "lsd_test_support.hpp"
#include "terrain/hazard_map.hpp"
#include "terrain/heightmap_ray_caster.hpp"
#include "terrain/terrain_generator.hpp"

namespace msh::autonomy::lsd {
namespace {

constexpr int kTerrains = 20;
constexpr TimeNs kFramePeriod = 500'000'000;  // [ns]

struct Score {
  int detected = 0;
  int detected_unsafe = 0;
  int selected = 0;
  int selected_unsafe = 0;
  int final_check_rejections = 0;
  long truly_safe_cells = 0;     // observed by LSD and safe in truth
  long recalled_cells = 0;       // ... and marked safe by LSD
  long lsd_safe_cells = 0;       // marked safe by LSD
  long lsd_safe_but_unsafe = 0;  // ... but unsafe in truth
};

terrain::GeneratorParams terrain_params(int i) {
  terrain::GeneratorParams g;
  g.size_x = 72.0;
  g.size_y = 40.0;
  g.resolution = 0.1;
  g.fbm_amplitude = 0.6 + 0.1 * (i % 5);
  g.fbm_wavelength = 48.0;
  g.slope_deg = 1.5 * (i % 6);  // 0 .. 7.5 deg regional slope
  g.slope_azimuth_deg = 37.0 * i;
  g.crater_density = 300.0 + 50.0 * (i % 4);
  g.crater_max_diameter = 25.0;
  g.rock_abundance = 0.02 + 0.02 * (i % 4);  // 2 .. 8 % of the area
  g.rock_min_diameter = 0.2;
  g.rock_max_diameter = 1.5;
  return g;
}

/// 55 x 55 rays of a camera pitched 45 deg down, as a DepthFrame (points in the camera frame).
DepthFrame cast_frame(const terrain::RayCaster& caster, const Eigen::Vector3d& p_WC,
                      const Eigen::Quaterniond& q_WC, float k, test::TestRng* rng, TimeNs stamp) {
  DepthFrame f;
  f.stamp = stamp;
  f.p_WC = p_WC;
  f.q_WC = q_WC;
  f.range_sigma_per_m = k;
  const Eigen::Matrix3d r_wc = q_WC.toRotationMatrix();
  constexpr int kRays = 55;
  const double t = std::tan(0.5);
  std::vector<Eigen::Vector3d> dirs;
  for (int j = 0; j < kRays; ++j) {
    for (int i = 0; i < kRays; ++i) {
      dirs.push_back(r_wc * Eigen::Vector3d(t * (2.0 * i / (kRays - 1) - 1.0),
                                            t * (2.0 * j / (kRays - 1) - 1.0), 1.0));
    }
  }
  std::vector<terrain::RayHit> hits(dirs.size());
  caster.cast_batch(p_WC, dirs, 40.0, hits);
  for (const terrain::RayHit& h : hits) {
    if (!h.hit) {
      continue;
    }
    Eigen::Vector3d p_c = r_wc.transpose() * (h.point - p_WC);
    const double range = p_c.norm();
    const double sigma = static_cast<double>(k) * range * range;
    p_c *= (range + sigma * rng->normal()) / range;
    f.points_C.push_back(p_c.cast<float>());
  }
  return f;
}

Score evaluate(int index, const LsdParams& params, const terrain::HazardLimits& limits) {
  const terrain::Terrain world = terrain::TerrainGenerator(terrain_params(index))
                                     .generate(1000 + static_cast<std::uint64_t>(index));
  // assess() / is_safe() are exact and never read the precomputed grid: on demand skips it.
  const terrain::HazardMap truth(world, limits, terrain::HazardMap::Grid::kOnDemand);
  const terrain::HeightmapRayCaster caster(world.heightmap);
  LandingSiteManager lsm(params);
  test::TestRng rng(77 + static_cast<std::uint64_t>(index));
  Score score;
  std::map<int, LandingSite> detected;  // every site ever offered, as last seen
  // Every LSD cell ever observed / ever marked safe, keyed by its world cell index, on a dense
  // grid over the terrain grown by the map's extent (a std::set here cost a tenth of the test).
  const double res = params.map_resolution;
  const double reach = params.map_resolution * params.map_cells;
  const long kx0 = std::lround(std::floor((world.heightmap.min_xy().x() - reach) / res));
  const long ky0 = std::lround(std::floor((world.heightmap.min_xy().y() - reach) / res));
  const long nx = std::lround(std::ceil((world.heightmap.max_xy().x() + reach) / res)) - kx0;
  const long ny = std::lround(std::ceil((world.heightmap.max_xy().y() + reach) / res)) - ky0;
  constexpr std::uint8_t kObserved = 1U;
  constexpr std::uint8_t kMarkedSafe = 2U;
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(nx * ny), 0U);
  const double altitude = 10.0;
  const Eigen::Quaterniond q = test::tilted(M_PI / 4.0, 0.0);  // 45 deg down, looking east
  TimeNs stamp = 0;
  for (double x = -32.0; x <= 8.0; x += 1.0) {
    const double y = 0.0;
    const Eigen::Vector3d p(x, y, world.heightmap.height_at(x, y) + altitude);
    lsm.update(cast_frame(caster, p, q, 0.0001F, &rng, stamp));
    stamp += kFramePeriod;
    for (const LandingSite& s : lsm.sites()) {
      detected[s.id] = s;
    }
    const HazardGrid& g = lsm.hazards();
    for (int r = 0; r < g.cells; ++r) {
      for (int c = 0; c < g.cells; ++c) {
        const HazardCell& h = g.data[static_cast<std::size_t>(r * g.cells + c)];
        if (!h.observed) {
          continue;
        }
        const Eigen::Vector2d xy = g.centre(c, r);
        const long kx = std::lround(std::floor(xy.x() / g.resolution)) - kx0;
        const long ky = std::lround(std::floor(xy.y() / g.resolution)) - ky0;
        if (kx < 0 || ky < 0 || kx >= nx || ky >= ny) {
          ADD_FAILURE() << "LSD cell (" << xy.x() << ", " << xy.y() << ") beyond the tally grid";
          continue;
        }
        seen[static_cast<std::size_t>(ky * nx + kx)] |=
            h.safe ? kObserved | kMarkedSafe : kObserved;
      }
    }
  }
  for (const auto& [id, s] : detected) {
    ++score.detected;
    if (!truth.is_safe(s.position.x(), s.position.y())) {
      ++score.detected_unsafe;
    }
  }
  // Recall of truly safe area among the observed cells (the footprint fully on the map).
  for (long i = 0; i < nx * ny; ++i) {
    const std::uint8_t f = seen[static_cast<std::size_t>(i)];
    if ((f & kObserved) == 0U) {
      continue;
    }
    const double cx = (static_cast<double>(kx0 + i % nx) + 0.5) * res;
    const double cy = (static_cast<double>(ky0 + i / nx) + 0.5) * res;
    const bool lsd_safe = (f & kMarkedSafe) != 0U;
    const terrain::HazardAssessment a = truth.assess(cx, cy);
    if ((a.flags & terrain::kHazardOutside) != 0) {
      continue;
    }
    if (a.safe()) {
      ++score.truly_safe_cells;
      score.recalled_cells += lsd_safe ? 1 : 0;
    }
    if (lsd_safe) {
      ++score.lsd_safe_cells;
      score.lsd_safe_but_unsafe += a.safe() ? 0 : 1;
    }
  }
  // Selection as the Land tree does it: the most confident site, final check, next on failure;
  // then the closest safe site to the vehicle, likewise.
  for (int mode = 0; mode < 2; ++mode) {
    for (int attempt = 0; attempt < 8; ++attempt) {
      const Eigen::Vector3d here(8.0, 0.0, 0.0);
      const auto pick = mode == 0 ? lsm.most_confident() : lsm.closest_safe(here);
      if (!pick) {
        break;
      }
      const FinalCheckResult check = lsm.final_check(pick->id, stamp);
      if (!check.ok) {
        ++score.final_check_rejections;
        continue;
      }
      ++score.selected;
      if (!truth.is_safe(pick->position.x(), pick->position.y())) {
        ++score.selected_unsafe;
        const terrain::HazardAssessment a = truth.assess(pick->position.x(), pick->position.y());
        std::printf(
            "  terrain %d: UNSAFE selected site %d at (%.2f, %.2f): slope %.1f deg, "
            "roughness %.3f m, rock %.2f m, flags %u\n",
            index, pick->id, pick->position.x(), pick->position.y(), a.slope_deg, a.roughness,
            a.max_rock_height, static_cast<unsigned>(a.flags));
        std::printf(
            "    LSD: slope %.1f deg, roughness %.3f m, rock %.3f m, sigma %.3f m, conf %.2f, "
            "%d detections; final check %d points, %d rock points, inliers %.2f\n",
            pick->slope * 180.0 / M_PI, pick->roughness, pick->rock_height, pick->sigma,
            pick->confidence, pick->detections, check.points, check.rock_points,
            check.inlier_fraction);
        for (const terrain::Rock& rk : world.rocks) {
          const double d = (rk.center - pick->position.head<2>()).norm();
          if (d < limits.footprint_radius + 0.5 * rk.diameter && rk.height > 0.05) {
            std::printf("    rock at %.2f m from the centre: height %.3f m, diameter %.2f m\n", d,
                        rk.height, rk.diameter);
          }
        }
      }
      break;
    }
  }
  return score;
}

TEST(LsdEvaluation, GeneratedTerrainsScoredAgainstTheHazardMap) {
  LsdParams params;
  terrain::HazardLimits limits;  // slope 10 deg, roughness 0.10 m, rocks > 0.10 m, r = 1 m
  limits.footprint_radius = params.footprint_radius;
  limits.max_slope_deg = params.max_slope * 180.0 / M_PI;
  limits.clearance = params.max_rock_height;
  Score total;
  int terrains_with_selection = 0;
  std::printf("terrain  detected unsafe  selected unsafe  rejected  recall  safe-area precision\n");
  for (int i = 0; i < kTerrains; ++i) {
    const Score s = evaluate(i, params, limits);
    std::printf("%7d  %8d %6d  %8d %6d  %8d  %6.3f  %6.3f\n", i, s.detected, s.detected_unsafe,
                s.selected, s.selected_unsafe, s.final_check_rejections,
                s.truly_safe_cells > 0 ? static_cast<double>(s.recalled_cells) /
                                             static_cast<double>(s.truly_safe_cells)
                                       : 0.0,
                s.lsd_safe_cells > 0 ? 1.0 - static_cast<double>(s.lsd_safe_but_unsafe) /
                                                 static_cast<double>(s.lsd_safe_cells)
                                     : 1.0);
    total.detected += s.detected;
    total.detected_unsafe += s.detected_unsafe;
    total.selected += s.selected;
    total.selected_unsafe += s.selected_unsafe;
    total.final_check_rejections += s.final_check_rejections;
    total.truly_safe_cells += s.truly_safe_cells;
    total.recalled_cells += s.recalled_cells;
    total.lsd_safe_cells += s.lsd_safe_cells;
    total.lsd_safe_but_unsafe += s.lsd_safe_but_unsafe;
    terrains_with_selection += s.selected > 0 ? 1 : 0;
  }
  const double detected_precision =
      1.0 - static_cast<double>(total.detected_unsafe) / std::max(1, total.detected);
  const double selected_precision =
      1.0 - static_cast<double>(total.selected_unsafe) / std::max(1, total.selected);
  const double recall = static_cast<double>(total.recalled_cells) /
                        static_cast<double>(std::max(1L, total.truly_safe_cells));
  const double area_precision = 1.0 - static_cast<double>(total.lsd_safe_but_unsafe) /
                                          static_cast<double>(std::max(1L, total.lsd_safe_cells));
  std::printf(
      "LSD over %d terrains: detected sites %d, precision %.3f; selected %d, precision "
      "%.3f (%d unsafe); final-check rejections %d; recall of truly safe observed area "
      "%.3f; precision of LSD-safe area %.3f\n",
      kTerrains, total.detected, detected_precision, total.selected, selected_precision,
      total.selected_unsafe, total.final_check_rejections, recall, area_precision);
  EXPECT_EQ(total.selected_unsafe, 0);  // goal: precision of selected sites 100 %
  EXPECT_GE(terrains_with_selection, kTerrains / 2);
  EXPECT_GT(recall, 0.0);
}

}  // namespace
}  // namespace msh::autonomy::lsd
