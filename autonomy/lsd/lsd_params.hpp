#pragma once
#include <string>

namespace msh::autonomy::lsd {

/// Parameters of the Landing Site Detection pipeline and the Landing Site Manager, sized for the
/// vehicle. All lengths in metres, angles in radians, times in nanoseconds.
///
/// Defaults are sized for an MSH-class hexacopter: the landing footprint and hazard limits follow
/// the figures JPL's LSD uses for its rotorcraft (Schoppmann et al. 2021; Proença et al. 2022:
/// slope <= 10 deg, rocks / steps above ~10 cm are hazards). They are design values of this
/// project, not measurements; a mission picks its own through the parameter server.
struct LsdParams {
  // --- vehicle footprint and hazard limits ---
  double footprint_radius = 1.0;           // landing footprint radius, vehicle [m]
  double max_slope = 0.17453292519943295;  // 10 deg (issue 6, Schoppmann 2021) [rad]
  double max_roughness = 0.05;             // RMS residual of the footprint plane fit [m]
  double max_rock_height = 0.10;           // max height of anything above the footprint plane [m]
  double min_coverage = 0.8;               // fraction of footprint cells observed [-]
  double max_height_sigma = 0.10;          // max 1-sigma height uncertainty over the footprint [m]
  double hazard_sigma_margin = 2.0;        // rock / roughness are tested at value + k*sigma [-]
  // Height / diameter of rocks, for the resolution margin of the rock test (rock_test_limit()):
  // 0.5, the Mars rock shape of Golombek & Rapp 1997 that terrain::TerrainGenerator also uses.
  double rock_aspect = 0.5;    // [-]
  double min_clearance = 1.0;  // distance from a site to the nearest unsafe cell [m]

  // --- mapping ---
  double voxel_leaf = 0.10;        // voxel-grid leaf in the camera frame [m]
  double map_resolution = 0.20;    // cell size of the finest layer [m]
  int map_cells = 128;             // cells per side of every layer (even) [-]
  int map_levels = 3;              // layers; layer l has cells map_resolution * 2^l [-]
  double recentre_distance = 4.0;  // recentre the rolling map when the vehicle is this far [m]
  double max_range = 40.0;         // points farther from the camera are dropped [m]
  double min_point_sigma = 0.01;   // floor of a point's height sigma [m]
  double max_point_sigma = 0.30;   // points noisier than this are dropped [m]
  double level_sigma_ratio = 0.5;  // a point enters layer l if sigma <= ratio * cell size [-]
  int min_cell_points = 1;         // points for a cell to count as observed [-]
  // Standard error of a cell's mean height (rock / step tests, docs/lsd.md "Hazards"): the
  // empirical sigma / sqrt(n) of the points counts from this many points on (fewer: the
  // points' own sigma only) [-]
  int min_cell_points_spread = 10;
  int min_cell_points_spread_rock = 3;  // points for a cell's significant spread to count [-]
  double min_mean_sigma = 0.002;        // floor added (in quadrature) to that standard error [m]

  // --- candidate sites and confidence ---
  int max_candidates_per_update = 16;  // new candidates considered per frame [-]
  double site_separation = 2.0;        // minimum distance between candidates of one frame [m]
  double full_clearance = 3.0;         // clearance that earns the full clearance score [m]
  double weight_clearance = 0.25;      // confidence weights (normalised on use) [-]
  double weight_slope = 0.25;
  double weight_roughness = 0.25;
  double weight_uncertainty = 0.25;
  double min_confidence = 0.3;  // sites below are not offered [-]

  // --- Landing Site Manager ---
  int max_sites = 32;         // bounded list of fallback sites [-]
  double merge_radius = 2.0;  // detections closer than this are one site [m]
  // A site that failed its final check is excluded (nothing within merge_radius of it is
  // offered again) and its neighbourhood down-weighted: the confidence of a site at distance
  // d < rejected_falloff from it is scaled by d / rejected_falloff (a failed check says the map
  // misjudged that patch, and ground a few footprints away shares its terrain unit: 3 merge
  // radii, a design value) [m]
  double rejected_falloff = 6.0;
  // Evicted when not confirmed for this long: 30 min, longer than the MSH's endurance, so a
  // site seen low (takeoff, a search task) stays a fallback for the whole flight while the
  // camera, blind at cruise height, confirms nothing (docs/decisions.md) [ns]
  long long max_site_age_ns = 1'800'000'000'000LL;
  int max_site_points = 4000;       // raw points kept per site for the final check [-]
  double site_points_radius = 1.5;  // raw points kept within this of a site [m]
  int recent_frames = 8;            // frames of raw points kept for newly found sites [-]

  // --- final check (PCL RANSAC plane fit on the raw points) ---
  double ransac_threshold = 0.04;   // inlier distance to the plane [m]
  int ransac_max_iterations = 200;  // [-]
  unsigned ransac_seed = 12345U;    // fixed seed of the RANSAC sampler [-]
  // Raw points the finest layer admits within the footprint grown by one cell (r = 1.2 m): the
  // map's own coverage test asks min_coverage (0.8) of that disc's ~113 cells of 0.2 m to hold
  // a point, i.e. ~90 points [-]
  int final_check_min_points = 90;
  double final_check_min_inliers = 0.9;  // inlier fraction [-]

  /// The limit LSD's own rock / step tests use [m]: max_rock_height times the fraction of a
  /// limit-height rock's height a map cell reads (safety margin, docs/lsd.md "Safety margins").
  /// A rock of height h = max_rock_height is a half-ellipsoid z = h sqrt(1 - (r/a)^2) of radius
  /// a = h / (2 rock_aspect); a fine cell averages it over (about) its inscribed disc of radius
  /// rho = map_resolution / 2, which reads the disc mean (2/3) h (1 - (1 - s^2)^1.5) / s^2,
  /// s = min(1, rho / a). With the defaults (h 0.10 m, aspect 0.5, cells 0.20 m): s = 1, the
  /// map reads 2/3 h, so LSD refuses steps above 0.0667 m (value + k sigma).
  [[nodiscard]] double rock_test_limit() const;
  /// The fraction rock_test_limit() / max_rock_height, in [2/3, 1] [-].
  [[nodiscard]] double rock_read_fraction() const;

  /// Throws std::invalid_argument naming the first bad field and its value.
  void validate() const;
};

}  // namespace msh::autonomy::lsd
