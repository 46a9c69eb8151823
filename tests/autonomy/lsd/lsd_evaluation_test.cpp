// LSD scored against ground truth: 20 generated Mars terrains, depth frames ray-cast from the
// vehicle's 45-degree-down camera along a flight line at each of several heights above ground;
// per frame every cell of the hazard layer, and per site every detected and every selected
// site, scored with the terrain's HazardMap. Prints precision and recall by height; asserts
// zero unsafe sites among those selected for landing (docs/lsd.md "Evaluation").
#include <array>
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
// The vehicle's depth camera (vehicle/data/msh_hexacopter.yaml: 64 x 48 px, fx = fy = 55.4 px,
// pitched 45 deg down, 1 Hz) with the scenarios' SfM noise (scenarios/data/default.yaml:
// k = 2e-4 1/m), flown at the search speed (autonomy/data/params.yaml: 2 m/s, so 2 m between
// frames).
constexpr int kWidth = 64;
constexpr int kHeight = 48;
constexpr double kFocal = 55.4;  // [px]
constexpr float kSigmaPerM = 2e-4F;
constexpr double kFrameSpacing = 2.0;           // [m]
constexpr TimeNs kFramePeriod = 1'000'000'000;  // [ns]
// Heights above ground flown: the search height (8 m), below and above it up to the cruise
// height of the shipped plans (20 m).
constexpr std::array<double, 6> kAltitudes = {6.0, 8.0, 10.0, 12.0, 15.0, 20.0};

struct Score {
  // Per frame, LSD's hazard layer cell by cell against the truth at the cell centre.
  long frames = 0;
  long frame_safe_true = 0;   // marked safe, safe in truth
  long frame_safe_false = 0;  // marked safe, unsafe in truth
  long frame_missed = 0;      // observed, not marked safe, safe in truth
  // Per site.
  int detected = 0;
  int detected_unsafe = 0;
  int selected = 0;
  int selected_unsafe = 0;
  int rejected_truly_safe = 0;    // failed the final check, safe in truth
  int rejected_truly_unsafe = 0;  // failed the final check, unsafe in truth
  // The area observed over the whole flight line.
  long truly_safe_cells = 0;     // observed by LSD and safe in truth
  long recalled_cells = 0;       // ... and marked safe by LSD
  long lsd_safe_cells = 0;       // marked safe by LSD
  long lsd_safe_but_unsafe = 0;  // ... but unsafe in truth

  void add(const Score& s) {
    frames += s.frames;
    frame_safe_true += s.frame_safe_true;
    frame_safe_false += s.frame_safe_false;
    frame_missed += s.frame_missed;
    detected += s.detected;
    detected_unsafe += s.detected_unsafe;
    selected += s.selected;
    selected_unsafe += s.selected_unsafe;
    rejected_truly_safe += s.rejected_truly_safe;
    rejected_truly_unsafe += s.rejected_truly_unsafe;
    truly_safe_cells += s.truly_safe_cells;
    recalled_cells += s.recalled_cells;
    lsd_safe_cells += s.lsd_safe_cells;
    lsd_safe_but_unsafe += s.lsd_safe_but_unsafe;
  }
};

double ratio(long num, long den) {
  return den > 0 ? static_cast<double>(num) / static_cast<double>(den) : 0.0;
}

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

/// One frame of the vehicle's depth camera, as a DepthFrame (points in the camera frame).
DepthFrame cast_frame(const terrain::RayCaster& caster, const Eigen::Vector3d& p_WC,
                      const Eigen::Quaterniond& q_WC, float k, test::TestRng* rng, TimeNs stamp) {
  DepthFrame f;
  f.stamp = stamp;
  f.p_WC = p_WC;
  f.q_WC = q_WC;
  f.range_sigma_per_m = k;
  const Eigen::Matrix3d r_wc = q_WC.toRotationMatrix();
  std::vector<Eigen::Vector3d> dirs;
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u) {
      dirs.push_back(r_wc * Eigen::Vector3d((u - 0.5 * (kWidth - 1)) / kFocal,
                                            (v - 0.5 * (kHeight - 1)) / kFocal, 1.0)
                                .normalized());
    }
  }
  std::vector<terrain::RayHit> hits(dirs.size());
  caster.cast_batch(p_WC, dirs, 60.0, hits);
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

/// Truth at the centres of LSD's cells, computed once per cell: a dense grid over the terrain
/// grown by the map's extent, in world cells of LSD's resolution.
class TruthCells {
 public:
  TruthCells(const terrain::HazardMap& truth, const terrain::Heightmap& hm, double res,
             double reach)
      : truth_(truth), res_(res) {
    kx0_ = std::lround(std::floor((hm.min_xy().x() - reach) / res));
    ky0_ = std::lround(std::floor((hm.min_xy().y() - reach) / res));
    nx_ = std::lround(std::ceil((hm.max_xy().x() + reach) / res)) - kx0_;
    ny_ = std::lround(std::ceil((hm.max_xy().y() + reach) / res)) - ky0_;
    state_.assign(static_cast<std::size_t>(nx_ * ny_), kUnknown);
  }
  static constexpr std::int8_t kUnknown = -1;
  static constexpr std::int8_t kUnsafe = 0;
  static constexpr std::int8_t kSafe = 1;
  static constexpr std::int8_t kOutside = 2;
  /// Index of the world cell holding xy, or -1 beyond the grid.
  [[nodiscard]] long index(const Eigen::Vector2d& xy) const {
    const long kx = std::lround(std::floor(xy.x() / res_)) - kx0_;
    const long ky = std::lround(std::floor(xy.y() / res_)) - ky0_;
    return kx < 0 || ky < 0 || kx >= nx_ || ky >= ny_ ? -1 : ky * nx_ + kx;
  }
  [[nodiscard]] long size() const { return nx_ * ny_; }
  std::int8_t at(long i) {
    std::int8_t& s = state_[static_cast<std::size_t>(i)];
    if (s == kUnknown) {
      const double cx = (static_cast<double>(kx0_ + i % nx_) + 0.5) * res_;
      const double cy = (static_cast<double>(ky0_ + i / nx_) + 0.5) * res_;
      const terrain::HazardAssessment a = truth_.assess(cx, cy);
      s = (a.flags & terrain::kHazardOutside) != 0 ? kOutside : a.safe() ? kSafe : kUnsafe;
    }
    return s;
  }

 private:
  const terrain::HazardMap& truth_;
  double res_;
  long kx0_ = 0;
  long ky0_ = 0;
  long nx_ = 0;
  long ny_ = 0;
  std::vector<std::int8_t> state_;
};

Score evaluate(int index, double altitude, const LsdParams& params,
               const terrain::HazardLimits& limits) {
  const terrain::Terrain world = terrain::TerrainGenerator(terrain_params(index))
                                     .generate(1000 + static_cast<std::uint64_t>(index));
  // assess() / is_safe() are exact and never read the precomputed grid: on demand skips it.
  const terrain::HazardMap truth(world, limits, terrain::HazardMap::Grid::kOnDemand);
  const terrain::HeightmapRayCaster caster(world.heightmap);
  LandingSiteManager lsm(params);
  test::TestRng rng(77 + static_cast<std::uint64_t>(index));
  Score score;
  std::map<int, LandingSite> detected;  // every site ever offered, as last seen
  TruthCells cells(truth, world.heightmap, params.map_resolution,
                   params.map_resolution * params.map_cells);
  // Every LSD cell ever observed / ever marked safe, by world cell.
  constexpr std::uint8_t kObserved = 1U;
  constexpr std::uint8_t kMarkedSafe = 2U;
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(cells.size()), 0U);
  const Eigen::Quaterniond q = test::tilted(M_PI / 4.0, 0.0);  // 45 deg down, looking east
  TimeNs stamp = 0;
  for (double x = -32.0; x <= 8.0; x += kFrameSpacing) {
    const double y = 0.0;
    const Eigen::Vector3d p(x, y, world.heightmap.height_at(x, y) + altitude);
    lsm.update(cast_frame(caster, p, q, kSigmaPerM, &rng, stamp));
    stamp += kFramePeriod;
    ++score.frames;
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
        const long i = cells.index(g.centre(c, r));
        if (i < 0) {
          ADD_FAILURE() << "LSD cell beyond the tally grid";
          continue;
        }
        seen[static_cast<std::size_t>(i)] |= h.safe ? kObserved | kMarkedSafe : kObserved;
        const std::int8_t t = cells.at(i);
        if (t == TruthCells::kOutside) {
          continue;
        }
        if (h.safe) {
          ++(t == TruthCells::kSafe ? score.frame_safe_true : score.frame_safe_false);
        } else if (t == TruthCells::kSafe) {
          ++score.frame_missed;
        }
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
  for (long i = 0; i < cells.size(); ++i) {
    const std::uint8_t f = seen[static_cast<std::size_t>(i)];
    if ((f & kObserved) == 0U) {
      continue;
    }
    const std::int8_t t = cells.at(i);
    if (t == TruthCells::kOutside) {
      continue;
    }
    const bool lsd_safe = (f & kMarkedSafe) != 0U;
    if (t == TruthCells::kSafe) {
      ++score.truly_safe_cells;
      score.recalled_cells += lsd_safe ? 1 : 0;
    }
    if (lsd_safe) {
      ++score.lsd_safe_cells;
      score.lsd_safe_but_unsafe += t == TruthCells::kSafe ? 0 : 1;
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
      const bool truly_safe = truth.is_safe(pick->position.x(), pick->position.y());
      const FinalCheckResult check = lsm.final_check(pick->id, stamp);
      if (!check.ok) {
        ++(truly_safe ? score.rejected_truly_safe : score.rejected_truly_unsafe);
        continue;
      }
      ++score.selected;
      if (!truly_safe) {
        ++score.selected_unsafe;
        const terrain::HazardAssessment a = truth.assess(pick->position.x(), pick->position.y());
        std::printf(
            "  terrain %d at %.0f m: UNSAFE selected site %d at (%.2f, %.2f): slope %.1f deg, "
            "roughness %.3f m, rock %.2f m, flags %u\n",
            index, altitude, pick->id, pick->position.x(), pick->position.y(), a.slope_deg,
            a.roughness, a.max_rock_height, static_cast<unsigned>(a.flags));
      }
      break;
    }
  }
  return score;
}

TEST(LsdEvaluation, GeneratedTerrainsScoredAgainstTheHazardMapByAltitude) {
  LsdParams params;
  terrain::HazardLimits limits;  // slope 10 deg, roughness 0.10 m, rocks > 0.10 m, r = 1 m
  limits.footprint_radius = params.footprint_radius;
  limits.max_slope_deg = params.max_slope * 180.0 / M_PI;
  limits.clearance = params.max_rock_height;
  Score all;
  std::printf(
      "AGL [m]  frame precision  frame recall  area recall  sites  unsafe  selected  unsafe  "
      "terrains  rejected (truly safe / unsafe)\n");
  for (const double altitude : kAltitudes) {
    Score total;
    int terrains_with_selection = 0;
    for (int i = 0; i < kTerrains; ++i) {
      const Score s = evaluate(i, altitude, params, limits);
      total.add(s);
      terrains_with_selection += s.selected > 0 ? 1 : 0;
    }
    std::printf("%7.0f  %15.3f  %12.3f  %11.3f  %5d  %6d  %8d  %6d  %8d  %d / %d\n", altitude,
                1.0 - ratio(total.frame_safe_false, total.frame_safe_true + total.frame_safe_false),
                ratio(total.frame_safe_true, total.frame_safe_true + total.frame_missed),
                ratio(total.recalled_cells, total.truly_safe_cells), total.detected,
                total.detected_unsafe, total.selected, total.selected_unsafe,
                terrains_with_selection, total.rejected_truly_safe, total.rejected_truly_unsafe);
    if (altitude == 8.0) {
      // The search height: sites are found over most terrains.
      EXPECT_GE(terrains_with_selection, kTerrains / 2) << "at " << altitude << " m";
      EXPECT_GT(ratio(total.recalled_cells, total.truly_safe_cells), 0.0);
    }
    all.add(total);
  }
  std::printf("all heights: %d sites selected, %d unsafe; %d detected, %d unsafe\n", all.selected,
              all.selected_unsafe, all.detected, all.detected_unsafe);
  EXPECT_EQ(all.selected_unsafe, 0);  // goal: precision of selected sites 100 %
}

}  // namespace
}  // namespace msh::autonomy::lsd
