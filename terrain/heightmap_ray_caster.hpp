#pragma once
#include <span>
#include <vector>

#include "terrain/heightmap.hpp"
#include "terrain/ray_caster.hpp"

namespace msh::terrain {

/// Exact ray casting against the bilinear heightmap surface: a two-level DDA over the grid
/// (8 x 8-cell blocks with their max height, then cells), and within a cell the closed-form
/// first root of the quadratic (ray z minus bilinear height), bisection as a fallback. Rays
/// outside the grid's xy extent see no terrain; a ray that enters the grid from outside below
/// the surface hits where it enters (the grid's side is a wall). Holds a copy of the heightmap;
/// immutable and
/// safe to share between threads.
///
/// Speed: the traversal steps with reciprocals of the direction (no divisions), and in a block
/// the ray may reach it starts in the cell where it comes down to the block's max height (it
/// is above every cell of the block before). The hit itself is solved with the same arithmetic
/// as the plain two-level DDA (kept in tests/terrain as the reference it is checked against).
class HeightmapRayCaster final : public RayCaster {
 public:
  explicit HeightmapRayCaster(const Heightmap& heightmap);

  /// See RayCaster::cast. A ray starting below the surface hits at distance 0.
  [[nodiscard]] RayHit cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                            double max_range) const override;
  /// Same hits as cast() ray by ray; the origin's checks are done once.
  void cast_batch(const Eigen::Vector3d& origin, std::span<const Eigen::Vector3d> directions,
                  double max_range, std::span<RayHit> hits) const override;

  [[nodiscard]] const Heightmap& heightmap() const { return heightmap_; }

 private:
  static constexpr int kBlock = 8;

  /// What cast() needs to know about the origin, whatever the direction.
  struct Origin {
    Eigen::Vector3d p;
    double max_range = 0.0;
    bool valid = false;    // finite origin, max_range >= 0
    bool below = false;    // inside the grid's xy extent and at or below the surface
    bool inside = false;   // every point within max_range lies inside the grid's xy extent
    double slab_lo = 0.0;  // (z_min - eps) - origin z [m]
    double slab_hi = 0.0;  // (z_max + eps) - origin z [m]
  };
  [[nodiscard]] Origin prepare(const Eigen::Vector3d& origin, double max_range) const;
  [[nodiscard]] RayHit cast_from(const Origin& origin, const Eigen::Vector3d& direction) const;
  /// Where the block traversal of a ray starts: the block after t0, and the ray parameters at
  /// which it leaves that block's column (btx) and row (bty).
  struct BlockStart {
    int bi = 0;
    int bj = 0;
    double btx = 0.0;
    double bty = 0.0;
  };
  [[nodiscard]] BlockStart block_start(const Origin& origin, const Eigen::Vector3d& d, double ix,
                                       double iy, double t0, double t1) const;
  /// The traversal of cast_from for the unit direction d (ix, iy, iz: 1 / its components, or
  /// infinity for a zero one) over the parameter interval [t0, t1] the clips left, from `start`.
  [[nodiscard]] RayHit traverse(const Origin& origin, const Eigen::Vector3d& d, double ix,
                                double iy, double iz, double t0, double t1,
                                const BlockStart& start) const;

  Heightmap heightmap_;
  double z_min_ = 0.0;
  double z_max_ = 0.0;
  double eps_ = 0.0;        // slack of the max-height tests [m]
  double inv_res_ = 1.0;    // 1 / cell size
  bool pow2_res_ = false;   // the cell size is a power of two
  double inv_block_ = 1.0;  // 1 / block size
  int block_cols_ = 0;
  int block_rows_ = 0;
  std::vector<float> block_max_;  // max height over each block's cells (inclusive of borders)
  std::vector<float> cell_max_;   // max of the 4 corners of each bilinear patch
};

}  // namespace msh::terrain
