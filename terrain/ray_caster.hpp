#pragma once
#include <span>

#include <Eigen/Core>

namespace msh::terrain {

/// Result of one ray against the terrain.
struct RayHit {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // first surface point hit, world [m]
  double distance = 0.0;                            // from the ray origin [m]
  bool hit = false;
};

/// Ray casting against the terrain, shared read-only by concurrent trials: every method is
/// const and thread-safe. Implemented over OctoMap and over the heightmap (a ray-march), which
/// agree within one voxel (tests/terrain).
class RayCaster {
 public:
  RayCaster() = default;
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;
  RayCaster(RayCaster&&) = delete;
  RayCaster& operator=(RayCaster&&) = delete;
  virtual ~RayCaster() = default;

  /// First hit along origin + t * direction (direction need not be unit), t in [0, max_range].
  [[nodiscard]] virtual RayHit cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                    double max_range) const = 0;
  /// Many rays from one origin (a depth image): hits[i] for directions[i].
  virtual void cast_batch(const Eigen::Vector3d& origin,
                          std::span<const Eigen::Vector3d> directions, double max_range,
                          std::span<RayHit> hits) const {
    for (std::size_t i = 0; i < directions.size(); ++i) {
      hits[i] = cast(origin, directions[i], max_range);
    }
  }
};

}  // namespace msh::terrain
