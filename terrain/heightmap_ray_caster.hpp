#pragma once
#include <vector>

#include "terrain/heightmap.hpp"
#include "terrain/ray_caster.hpp"

namespace msh::terrain {

/// Exact ray casting against the bilinear heightmap surface: a two-level DDA over the grid
/// (8 x 8-cell blocks with their max height, then cells), and within a cell the closed-form
/// first root of the quadratic (ray z minus bilinear height), bisection as a fallback. Rays
/// outside the grid's xy extent see no terrain. Holds a copy of the heightmap; immutable and
/// safe to share between threads.
class HeightmapRayCaster final : public RayCaster {
 public:
  explicit HeightmapRayCaster(const Heightmap& heightmap);

  /// See RayCaster::cast. A ray starting below the surface hits at distance 0.
  [[nodiscard]] RayHit cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                            double max_range) const override;

  [[nodiscard]] const Heightmap& heightmap() const { return heightmap_; }

 private:
  static constexpr int kBlock = 8;

  Heightmap heightmap_;
  double z_min_ = 0.0;
  double z_max_ = 0.0;
  int block_cols_ = 0;
  int block_rows_ = 0;
  std::vector<float> block_max_;  // max height over each block's cells (inclusive of borders)
  std::vector<float> cell_max_;   // max of the 4 corners of each bilinear patch
};

}  // namespace msh::terrain
