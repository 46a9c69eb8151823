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
  /// Highest terrain sample within `radius` of (x, y) [m] (the border clamps as in Heightmap).
  [[nodiscard]] double max_height_near(double x, double y, double radius) const;
  /// Terrain height at (x, y) (bilinear, as the heightmap) [m].
  [[nodiscard]] double height_at(double x, double y) const;
  [[nodiscard]] double max_height() const { return max_h_; }
  [[nodiscard]] double min_height() const { return min_h_; }

 private:
  friend class Geom;
  terrain::Heightmap heightmap_;
  std::vector<double> samples_;  // ODE order (rows flipped)
  double min_h_ = 0.0;
  double max_h_ = 0.0;
};

}  // namespace msh::vehicle
