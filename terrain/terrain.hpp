#pragma once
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
  std::vector<Crater> craters;
  std::vector<Rock> rocks;
  std::string crs;     // description of the source CRS ("local ENU (generated)" for generated)
  std::string source;  // file path or "generated(seed=...)"
};

}  // namespace msh::terrain
