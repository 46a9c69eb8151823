#include "autonomy/lsd/lsd_params.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace msh::autonomy::lsd {
namespace {

[[noreturn]] void bad(const char* field, double value, const char* rule) {
  std::ostringstream os;
  os << "LsdParams." << field << " = " << value << ": " << rule;
  throw std::invalid_argument(os.str());
}

void positive(const char* field, double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    bad(field, value, "must be a finite number > 0");
  }
}

void non_negative(const char* field, double value) {
  if (!std::isfinite(value) || value < 0.0) {
    bad(field, value, "must be a finite number >= 0");
  }
}

void fraction(const char* field, double value) {
  if (!std::isfinite(value) || value < 0.0 || value > 1.0) {
    bad(field, value, "must be in [0, 1]");
  }
}

void at_least(const char* field, long long value, long long min) {
  if (value < min) {
    std::ostringstream rule;
    rule << "must be >= " << min;
    bad(field, static_cast<double>(value), rule.str().c_str());
  }
}

}  // namespace

double LsdParams::rock_read_fraction() const {
  // Mean of z = h sqrt(1 - (r/a)^2) over the disc r <= rho, divided by h:
  // (2 / rho^2) int_0^rho sqrt(1 - (r/a)^2) r dr = (2/3) (1 - (1 - s^2)^1.5) / s^2, s = rho / a.
  const double a = max_rock_height / (2.0 * rock_aspect);
  const double s = std::min(1.0, 0.5 * map_resolution / a);
  if (s < 1e-6) {
    return 1.0;  // cells much finer than the rock read its top
  }
  const double s2 = s * s;
  return (2.0 / 3.0) * (1.0 - std::pow(1.0 - s2, 1.5)) / s2;
}

double LsdParams::rock_test_limit() const {
  return rock_read_fraction() * max_rock_height;
}

void LsdParams::validate() const {
  positive("footprint_radius", footprint_radius);
  if (!std::isfinite(max_slope) || max_slope <= 0.0 || max_slope >= M_PI / 2.0) {
    bad("max_slope", max_slope, "must be in (0, pi/2) rad");
  }
  positive("max_roughness", max_roughness);
  positive("max_rock_height", max_rock_height);
  if (!std::isfinite(min_coverage) || min_coverage <= 0.0 || min_coverage > 1.0) {
    bad("min_coverage", min_coverage, "must be in (0, 1]");
  }
  positive("max_height_sigma", max_height_sigma);
  non_negative("hazard_sigma_margin", hazard_sigma_margin);
  positive("rock_aspect", rock_aspect);
  non_negative("min_clearance", min_clearance);
  positive("voxel_leaf", voxel_leaf);
  positive("map_resolution", map_resolution);
  at_least("map_cells", map_cells, 8);
  if (map_cells % 2 != 0) {
    bad("map_cells", map_cells, "must be even");
  }
  if (map_cells > 4096) {
    bad("map_cells", map_cells, "must be <= 4096");
  }
  at_least("map_levels", map_levels, 1);
  if (map_levels > 6) {
    bad("map_levels", map_levels, "must be <= 6");
  }
  const double fine_extent = map_resolution * map_cells;
  if (footprint_radius * 4.0 > fine_extent) {
    bad("footprint_radius", footprint_radius,
        "must be <= a quarter of the finest layer's extent (map_resolution * map_cells)");
  }
  if (footprint_radius < map_resolution) {
    bad("footprint_radius", footprint_radius, "must be >= map_resolution");
  }
  positive("recentre_distance", recentre_distance);
  if (recentre_distance > fine_extent / 4.0) {
    bad("recentre_distance", recentre_distance,
        "must be <= a quarter of the finest layer's extent");
  }
  positive("max_range", max_range);
  positive("min_point_sigma", min_point_sigma);
  positive("max_point_sigma", max_point_sigma);
  if (max_point_sigma < min_point_sigma) {
    bad("max_point_sigma", max_point_sigma, "must be >= min_point_sigma");
  }
  positive("level_sigma_ratio", level_sigma_ratio);
  at_least("min_cell_points", min_cell_points, 1);
  at_least("min_cell_points_spread", min_cell_points_spread, 2);
  at_least("min_cell_points_spread_rock", min_cell_points_spread_rock, 2);
  non_negative("min_mean_sigma", min_mean_sigma);
  at_least("max_candidates_per_update", max_candidates_per_update, 1);
  positive("site_separation", site_separation);
  positive("full_clearance", full_clearance);
  non_negative("weight_clearance", weight_clearance);
  non_negative("weight_slope", weight_slope);
  non_negative("weight_roughness", weight_roughness);
  non_negative("weight_uncertainty", weight_uncertainty);
  if (weight_clearance + weight_slope + weight_roughness + weight_uncertainty <= 0.0) {
    bad("weight_clearance", weight_clearance, "the four confidence weights must not all be 0");
  }
  fraction("min_confidence", min_confidence);
  at_least("max_sites", max_sites, 1);
  non_negative("merge_radius", merge_radius);
  non_negative("rejected_falloff", rejected_falloff);
  at_least("max_site_age_ns", max_site_age_ns, 1);
  at_least("max_site_points", max_site_points, 3);
  at_least("recent_frames", recent_frames, 0);
  positive("site_points_radius", site_points_radius);
  if (site_points_radius < footprint_radius) {
    bad("site_points_radius", site_points_radius, "must be >= footprint_radius");
  }
  positive("ransac_threshold", ransac_threshold);
  at_least("ransac_max_iterations", ransac_max_iterations, 1);
  at_least("final_check_min_points", final_check_min_points, 3);
  fraction("final_check_min_inliers", final_check_min_inliers);
}

}  // namespace msh::autonomy::lsd
