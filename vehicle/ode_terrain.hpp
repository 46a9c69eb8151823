#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "terrain/hazard_map.hpp"
#include "terrain/heightmap.hpp"
#include "terrain/terrain.hpp"

struct dxSpace;
struct dxGeom;
struct dxHeightfieldData;

namespace msh::vehicle {

/// A listed rock as the contacts see it: the sphere whose cap above the rock's base is the rock.
/// A rock of diameter D = 2a and height H (terrain::Rock) is the cap of height H and base radius
/// a of the sphere of radius R = (a^2 + H^2) / (2H) centred at base_z + H - R: exactly the
/// generator's half-ellipsoid when H = a (rock_height_ratio 0.5, a hemisphere on its base),
/// a rounder or flatter cap of the same base and top otherwise. The sphere's part below the
/// base is buried in the terrain under it.
struct RockSphere {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // [m]
  double radius = 0.0;                               // R [m]
  double top = 0.0;                                  // base_z + H, the highest point [m]
};

/// ODE collision geometry of the terrain, built once from a Heightmap (and, for generated
/// terrain, its rock list) and shared read-only by every trial (the height samples are
/// referenced, not copied, by each trial's heightfield).
///
/// ODE heightfields are y-up; the geom is rotated so that its local y is world +z, which maps
/// its local z to world -y: sample (i, j) is heightmap cell (i, rows - 1 - j). ODE triangulates
/// each cell, so heights between samples differ from the heightmap's bilinear interpolation by
/// at most the cell's twist.
///
/// Rocks: the generator stamps its rocks into the heightmap, which at 0.25-0.5 m cells turns a
/// 0.3-0.6 m rock into a spike of one or a few samples: a foot lands beside its top or on a
/// triangle slope instead of on the rock. Rocks taller than a minimum height are therefore also
/// kept as exact spheres (RockSphere), bucketed on a coarse grid for the contact query; the
/// vehicle collides its shapes with them as with the heightfield (VehicleSim::collide). The
/// stamped samples stay in the heightfield (the ground under a rock is not known apart from
/// it); they lie on or under the cap except for the sample nearest the centre, which carries
/// the rock's top even when it lies outside a rock smaller than a cell.
class OdeTerrain {
 public:
  /// One trial's heightfield geom in a space; destroys geom and data with it.
  class Geom {
   public:
    Geom(const OdeTerrain& terrain, dxSpace* space);
    Geom(const Geom&) = delete;
    Geom& operator=(const Geom&) = delete;
    Geom(Geom&&) = delete;
    Geom& operator=(Geom&&) = delete;
    ~Geom();
    [[nodiscard]] dxGeom* geom() const { return geom_; }

   private:
    dxHeightfieldData* data_ = nullptr;
    dxGeom* geom_ = nullptr;
  };

  /// Rocks taller than this become contact geometry by default [m]: the truth hazard map's
  /// default clearance (terrain::HazardLimits), so that what the hazard map calls a rock is a
  /// rock to the landing gear too. For the msh_hexacopter gear (vehicle/data/msh_hexacopter.yaml:
  /// feet 1.2 m apart, foot radius 0.05 m) it is two foot radii, and a rock of that height under
  /// one foot tilts the vehicle by atan(0.10 / 1.2) = 4.8 deg, a quarter of max_touchdown_tilt
  /// (0.35 rad): lower rocks are left to the heightfield.
  static constexpr double kMinRockHeight = terrain::HazardLimits{}.clearance;

  /// `rocks`: the terrain's rock list (terrain::Terrain::rocks); those taller than
  /// `min_rock_height` [m] become RockSpheres, the others are ignored (they are in the
  /// heightmap already). Without rocks the contact geometry is the heightfield alone.
  explicit OdeTerrain(const terrain::Heightmap& heightmap,
                      std::span<const terrain::Rock> rocks = {},
                      double min_rock_height = kMinRockHeight);
  /// Upper bound of the highest terrain sample or rock sphere in the square of half-side
  /// `radius` around (x, y) [m]: the largest maximum of the kBlock x kBlock sample blocks the
  /// square overlaps (the border clamps as in Heightmap; a rock sphere raises every block its
  /// horizontal disc overlaps to its top). Never below the exact maximum, so a contact cull on
  /// it never skips a touching shape; a few lookups instead of a scan of every sample.
  [[nodiscard]] double max_height_near(double x, double y, double radius) const;
  /// The exact highest sample in that square (reference for tests; rocks not included) [m].
  [[nodiscard]] double max_sample_near(double x, double y, double radius) const;
  static constexpr int kBlock = 4;  // samples per block side [-]
  /// Terrain height at (x, y) (bilinear, as the heightmap; rocks not included) [m].
  [[nodiscard]] double height_at(double x, double y) const;
  /// height_at(x, y) or the top of a rock sphere over (x, y), whichever is higher [m].
  [[nodiscard]] double surface_at(double x, double y) const;
  /// Highest sample or rock top [m].
  [[nodiscard]] double max_height() const { return max_top_; }
  [[nodiscard]] double min_height() const { return min_h_; }

  /// The rocks kept as geometry, in the order of the rock list.
  [[nodiscard]] std::span<const RockSphere> rocks() const { return rocks_; }
  /// Appends to `out` the indices into rocks() of the spheres whose bounding box overlaps the
  /// box [lo, hi] (world, m): every sphere that can touch a shape inside it, a few others.
  /// Fixed order (bucket rows, bucket columns, then rock-list order): deterministic.
  void rocks_near(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                  std::vector<std::uint32_t>* out) const;
  static constexpr double kRockBucket = 2.0;  // rock bucket side [m]

 private:
  friend class Geom;
  terrain::Heightmap heightmap_;
  /// Sample range [c0, c1] x [r0, r1] covering the square around (x, y).
  void sample_window(double x, double y, double radius, int* c0, int* c1, int* r0, int* r1) const;
  void index_rocks(std::span<const terrain::Rock> rocks, double min_rock_height);
  std::vector<double> samples_;   // ODE order (rows flipped)
  std::vector<float> block_max_;  // per kBlock x kBlock block of samples, row-major
  int block_cols_ = 0;
  double min_h_ = 0.0;
  double max_h_ = 0.0;    // highest sample (the heightfield's bounds)
  double max_top_ = 0.0;  // highest sample or rock top
  // Rock spheres bucketed by centre on a kRockBucket grid from the map's min corner (centres
  // outside the map clamp to the border buckets), compressed rows: bucket b holds
  // bucket_rocks_[bucket_start_[b] .. bucket_start_[b + 1]).
  std::vector<RockSphere> rocks_;
  int bucket_cols_ = 0;
  int bucket_rows_ = 0;
  double max_rock_radius_ = 0.0;
  std::vector<std::uint32_t> bucket_start_;
  std::vector<std::uint32_t> bucket_rocks_;
};

}  // namespace msh::vehicle
