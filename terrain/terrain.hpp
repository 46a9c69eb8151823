#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "terrain/heightmap.hpp"

namespace msh::terrain {

/// An impact crater placed by the generator (world frame, metres).
struct Crater {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  // [m]
  double diameter = 0.0;                             // rim-to-rim [m]
  double depth = 0.0;                                // rim crest to floor [m]
  double rim_height = 0.0;                           // rim crest above the pre-impact surface [m]
};

/// A rock placed by the generator: a half-ellipsoid standing on the terrain.
struct Rock {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  // [m]
  double base_z = 0.0;                               // terrain height under its centre [m]
  double diameter = 0.0;                             // [m]
  double height = 0.0;                               // top above base_z [m]
};

/// A terrain as the simulator uses it: the heightmap plus what is known about its features
/// (craters and rocks for generated terrain; empty for imported DEMs) and where it came from.
struct Terrain {
  Heightmap heightmap;
  /// Per heightmap cell (row-major, as the heights): 1 where the height was measured, 0 where
  /// the source had no data and the height is a fill the physics needs (an imported DEM's
  /// nodata, carried through resampling). Empty: every cell is known (generated terrain).
  std::vector<std::uint8_t> known;
  std::vector<Crater> craters;
  std::vector<Rock> rocks;
  std::string crs;     // description of the source CRS ("local ENU (generated)" for generated)
  std::string source;  // file path or "generated(seed=...)"

  /// Whether cell (c, r) was measured (true for every cell when `known` is empty).
  [[nodiscard]] bool is_known(int c, int r) const {
    return known.empty() ||
           known[static_cast<std::size_t>(r) * static_cast<std::size_t>(heightmap.cols()) +
                 static_cast<std::size_t>(c)] != 0;
  }
  /// Whether any cell is unknown.
  [[nodiscard]] bool has_unknown() const {
    return std::find(known.begin(), known.end(), std::uint8_t{0}) != known.end();
  }
};

}  // namespace msh::terrain
