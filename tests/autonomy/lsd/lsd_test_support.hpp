#pragma once
// Synthetic depth frames for the LSD tests: a height function sampled on a world grid, seen
// from a pinhole camera, with range noise from our own seeded generator (no std distributions).
#include <cmath>
#include <cstdint>
#include <functional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "autonomy/connector.hpp"

namespace msh::autonomy::lsd::test {

/// splitmix64 + Box-Muller: deterministic on every platform.
class TestRng {
 public:
  explicit TestRng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31U);
  }
  double uniform() { return static_cast<double>(next() >> 11U) * (1.0 / 9007199254740992.0); }
  double normal() {
    const double u1 = std::max(uniform(), 1e-300);
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }

 private:
  std::uint64_t state_ = 0;
};

using HeightFn = std::function<double(double, double)>;

/// Camera looking straight down (nadir): x_C = east, y_C = south, z_C = down.
inline Eigen::Quaterniond nadir() {
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d(1, 0, 0);
  r.col(1) = Eigen::Vector3d(0, -1, 0);
  r.col(2) = Eigen::Vector3d(0, 0, -1);
  return Eigen::Quaterniond(r);
}

/// Camera pitched `down` below the horizon, looking along heading `yaw` (ENU, 0 = east).
inline Eigen::Quaterniond tilted(double down, double yaw) {
  const Eigen::Vector3d z(std::cos(down) * std::cos(yaw), std::cos(down) * std::sin(yaw),
                          -std::sin(down));
  const Eigen::Vector3d x(std::sin(yaw), -std::cos(yaw), 0.0);
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  return Eigen::Quaterniond(r);
}

struct FrameSpec {
  Eigen::Vector3d p_WC = Eigen::Vector3d(0, 0, 10);
  Eigen::Quaterniond q_WC = nadir();
  Eigen::Vector2d min_xy = Eigen::Vector2d(-9, -9);  // world grid sampled [m]
  Eigen::Vector2d max_xy = Eigen::Vector2d(9, 9);
  double spacing = 0.1;   // [m]
  double half_fov = 0.9;  // half field of view, both axes [rad]
  float k = 0.0F;         // range_sigma_per_m [1/m]
  bool add_noise = true;  // perturb the range by k r^2 sigma
  std::uint64_t noise_seed = 1;
  TimeNs stamp = 0;
};

/// Samples `height` on the grid, keeps points the camera sees, perturbs them along the ray.
inline DepthFrame make_frame(const HeightFn& height, const FrameSpec& spec) {
  DepthFrame f;
  f.stamp = spec.stamp;
  f.p_WC = spec.p_WC;
  f.q_WC = spec.q_WC;
  f.range_sigma_per_m = spec.k;
  TestRng rng(spec.noise_seed);
  const Eigen::Matrix3d r_cw = spec.q_WC.toRotationMatrix().transpose();
  const double t = std::tan(spec.half_fov);
  const int nx = static_cast<int>(std::floor((spec.max_xy.x() - spec.min_xy.x()) / spec.spacing));
  const int ny = static_cast<int>(std::floor((spec.max_xy.y() - spec.min_xy.y()) / spec.spacing));
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const double x = spec.min_xy.x() + i * spec.spacing;
      const double y = spec.min_xy.y() + j * spec.spacing;
      Eigen::Vector3d p_c = r_cw * (Eigen::Vector3d(x, y, height(x, y)) - spec.p_WC);
      if (p_c.z() <= 0.1 || std::abs(p_c.x()) > t * p_c.z() || std::abs(p_c.y()) > t * p_c.z()) {
        continue;
      }
      if (spec.add_noise && spec.k > 0.0F) {
        const double range = p_c.norm();
        const double sigma = static_cast<double>(spec.k) * range * range;
        p_c *= (range + sigma * rng.normal()) / range;
      }
      f.points_C.push_back(p_c.cast<float>());
    }
  }
  return f;
}

/// A box rock on flat ground.
struct Rock {
  double x = 0.0;
  double y = 0.0;
  double half = 0.2;    // half side [m]
  double height = 0.3;  // [m]
};

/// Flat ground at `ground` with box rocks.
inline HeightFn rock_field(std::vector<Rock> rocks, double ground) {
  return [rocks = std::move(rocks), ground](double x, double y) {
    double h = ground;
    for (const Rock& r : rocks) {
      if (std::abs(x - r.x) <= r.half && std::abs(y - r.y) <= r.half) {
        h = std::max(h, ground + r.height);
      }
    }
    return h;
  };
}

}  // namespace msh::autonomy::lsd::test
