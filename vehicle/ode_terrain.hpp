#pragma once
#include <vector>

#include "terrain/heightmap.hpp"

struct dxSpace;
struct dxGeom;
struct dxHeightfieldData;

namespace msh::vehicle {

/// ODE collision geometry of the terrain, built once from a Heightmap and shared read-only by
/// every trial (the height samples are referenced, not copied, by each trial's heightfield).
///
/// ODE heightfields are y-up; the geom is rotated so that its local y is world +z, which maps
/// its local z to world -y: sample (i, j) is heightmap cell (i, rows - 1 - j). ODE triangulates
/// each cell, so heights between samples differ from the heightmap's bilinear interpolation by
/// at most the cell's twist.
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

  explicit OdeTerrain(const terrain::Heightmap& heightmap);
  /// Upper bound of the highest terrain sample in the square of half-side `radius` around
  /// (x, y) [m]: the largest maximum of the kBlock x kBlock sample blocks the square overlaps
  /// (the border clamps as in Heightmap). Never below the exact maximum, so a contact cull on it
  /// never skips a touching shape; a few lookups instead of a scan of every sample.
  [[nodiscard]] double max_height_near(double x, double y, double radius) const;
  /// The exact highest sample in that square (reference for tests) [m].
  [[nodiscard]] double max_sample_near(double x, double y, double radius) const;
  static constexpr int kBlock = 4;  // samples per block side [-]
  /// Terrain height at (x, y) (bilinear, as the heightmap) [m].
  [[nodiscard]] double height_at(double x, double y) const;
  [[nodiscard]] double max_height() const { return max_h_; }
  [[nodiscard]] double min_height() const { return min_h_; }

 private:
  friend class Geom;
  terrain::Heightmap heightmap_;
  /// Sample range [c0, c1] x [r0, r1] covering the square around (x, y).
  void sample_window(double x, double y, double radius, int* c0, int* c1, int* r0, int* r1) const;
  std::vector<double> samples_;   // ODE order (rows flipped)
  std::vector<float> block_max_;  // per kBlock x kBlock block of samples, row-major
  int block_cols_ = 0;
  double min_h_ = 0.0;
  double max_h_ = 0.0;
};

}  // namespace msh::vehicle
