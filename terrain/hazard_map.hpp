#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "terrain/heightmap.hpp"
#include "terrain/terrain.hpp"

namespace msh::terrain {

/// What the vehicle tolerates at touchdown. Scenario parameters (vehicle landing-gear spec),
/// not physical constants; the defaults are placeholders of the order used for Mars rotorcraft.
struct HazardLimits {
  double max_slope_deg = 10.0;    // plane-fit slope over the footprint [deg]
  double max_roughness = 0.10;    // max |terrain - fitted plane| within the footprint [m]
  double clearance = 0.10;        // rocks taller than this within the footprint are hazards [m]
  double footprint_radius = 1.0;  // landing footprint radius [m]
};

/// Reasons a site is unsafe (bit flags).
enum HazardFlag : std::uint8_t {
  kHazardNone = 0,
  kHazardSlope = 1U << 0U,
  kHazardRoughness = 1U << 1U,
  kHazardRock = 1U << 2U,
  kHazardOutside = 1U << 3U,  // footprint not fully inside the map
  kHazardUnknown = 1U << 4U,  // footprint touches a cell the source had no data for (DEM nodata)
};

/// Ground-truth assessment of one landing site.
struct HazardAssessment {
  double slope_deg = 0.0;        // [deg]
  double roughness = 0.0;        // [m]
  double max_rock_height = 0.0;  // tallest listed rock touching the footprint [m]
  std::uint8_t flags = kHazardNone;
  [[nodiscard]] bool safe() const { return flags == kHazardNone; }
};

/// Ground-truth hazard map: per heightmap cell, slope of the least-squares plane over the
/// footprint disc, roughness (max deviation from that plane) and rocks above the clearance
/// height (from the rock list, which an imported DEM does not have: then roughness carries
/// them). Independent of what the autonomy's LSD believes. A footprint that holds an unknown
/// cell (Terrain::known, an imported DEM's nodata) is unsafe whatever its fill looks like: the
/// fill is invented ground. Immutable; safe to share.
class HazardMap {
 public:
  /// Computes the map for every cell of the heightmap. Throws std::invalid_argument for
  /// non-positive or non-finite limits.
  /// Whether the per-cell grid is computed up front (images, statistics) or only assess() is
  /// wanted (per-trial truth at a few touchdown points; cell() then computes on demand).
  enum class Grid : std::uint8_t { kPrecompute, kOnDemand };

  /// known: per heightmap cell, 0 = no data (as Terrain::known); empty = every cell known.
  HazardMap(const Heightmap& heightmap, std::span<const Rock> rocks, const HazardLimits& limits,
            Grid grid = Grid::kPrecompute, std::span<const std::uint8_t> known = {});
  /// Convenience: terrain.heightmap with terrain.rocks and terrain.known.
  HazardMap(const Terrain& terrain, const HazardLimits& limits, Grid grid = Grid::kPrecompute);

  /// Exact assessment of the footprint centred at world (x, y) (not snapped to a cell). The
  /// footprint holds the cells whose centres lie within footprint_radius (at least one cell
  /// size, so a fit always has the 4 surrounding cells).
  [[nodiscard]] HazardAssessment assess(double x, double y) const;
  /// assess(x, y).safe().
  [[nodiscard]] bool is_safe(double x, double y) const { return assess(x, y).safe(); }

  /// Precomputed per-cell values (cell indices of the heightmap).
  /// Assessment of the footprint centred on heightmap cell (c, r) (equal to assess() there).
  [[nodiscard]] HazardAssessment cell(int c, int r) const;
  [[nodiscard]] const Heightmap& heightmap() const { return heightmap_; }
  [[nodiscard]] const HazardLimits& limits() const { return limits_; }
  /// Fraction of cells that are safe (computes every cell if the grid is on demand).
  [[nodiscard]] double safe_fraction() const;
  /// Whether heightmap cell (c, r) was measured.
  [[nodiscard]] bool known(int c, int r) const {
    return known_.empty() ||
           known_[static_cast<std::size_t>(r) * static_cast<std::size_t>(heightmap_.cols()) +
                  static_cast<std::size_t>(c)] != 0;
  }

 private:
  void index_rocks();
  [[nodiscard]] double max_rock_height(double x, double y) const;
  [[nodiscard]] std::uint8_t flags_for(const HazardAssessment& a) const;

  Heightmap heightmap_;
  std::vector<Rock> rocks_;
  std::vector<std::uint8_t> known_;  // empty: all known
  HazardLimits limits_;
  // Rocks above the clearance, bucketed on a coarse grid for the footprint query.
  double bucket_size_ = 1.0;
  int bucket_cols_ = 0;
  int bucket_rows_ = 0;
  double max_rock_radius_ = 0.0;
  std::vector<std::vector<std::uint32_t>> buckets_;
  std::vector<HazardAssessment> cells_;
};

}  // namespace msh::terrain
