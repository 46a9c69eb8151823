#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>

#include "terrain/heightmap.hpp"
#include "terrain/ray_caster.hpp"

namespace msh::terrain {

/// How an OcTree is built from a heightmap.
struct OctreeParams {
  double resolution = 0.25;    // voxel edge [m]
  int extra_depth_voxels = 1;  // voxels filled below each column's lowest surface point
};

/// OctoMap OcTree of a heightmap, and ray casting on it (OcTree::castRay with
/// ignoreUnknownCells = true: a map built from a DEM has no free space).
///
/// Every voxel column over the map is filled from the highest to the lowest point of the
/// bilinear surface over the voxel's footprint (exact extremes), plus extra_depth_voxels
/// below: the occupied set covers the surface, so a ray that meets the surface meets an
/// occupied voxel no later than the surface point (no slipping through steep slopes).
/// Built through OctoMap's lazy bulk path (setNodeValue(key, clamping max, lazy_eval = true), then
/// updateInnerOccupancy(), then prune()). Immutable after construction: cast() is const and
/// thread-safe, so one instance is shared by concurrent trials.
class OctreeTerrain final : public RayCaster {
 public:
  /// Builds the tree. Throws std::invalid_argument for a resolution <= 0 or too fine for the
  /// map (OctoMap keys span 65536 voxels per axis).
  static std::unique_ptr<OctreeTerrain> build(const Heightmap& heightmap,
                                              const OctreeParams& params);
  /// Loads `cache_dir/terrain_<key>.bt` if present (and valid), otherwise builds and writes it
  /// there atomically. *from_cache tells which happened. The cache dir is created if needed.
  static std::unique_ptr<OctreeTerrain> load_or_build(const Heightmap& heightmap,
                                                      const OctreeParams& params,
                                                      const std::filesystem::path& cache_dir,
                                                      bool* from_cache = nullptr);
  /// Reads an OctoMap binary file (.bt). Throws std::runtime_error naming the file on failure.
  static std::unique_ptr<OctreeTerrain> load_bt(const std::filesystem::path& path);
  /// Hash of the heightmap (size, resolution, origin, every height) and the build parameters.
  static std::uint64_t cache_key(const Heightmap& heightmap, const OctreeParams& params);

  ~OctreeTerrain() override;

  /// Writes an OctoMap binary file (.bt, opens in octovis), atomically (temp + rename).
  void write_bt(const std::filesystem::path& path) const;

  /// See RayCaster::cast. The hit point is where the ray enters the first occupied voxel.
  [[nodiscard]] RayHit cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                            double max_range) const override;

  /// Top (upper face z) of the highest occupied voxel in the column at (x, y), if any.
  [[nodiscard]] std::optional<double> top_height(double x, double y) const;
  /// True if the voxel containing p is occupied.
  [[nodiscard]] bool occupied(const Eigen::Vector3d& p) const;
  [[nodiscard]] double resolution() const;
  [[nodiscard]] std::size_t leaf_count() const;
  [[nodiscard]] std::size_t memory_bytes() const;

 private:
  struct Impl;
  explicit OctreeTerrain(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace msh::terrain
