// LSD update from one ~3k-point depth frame: budget <= 2 ms on the 2-core box (DESIGN.md).
#include <cmath>
#include <cstdint>
#include <vector>

#include <benchmark/benchmark.h>

#include "autonomy/lsd/landing_site_manager.hpp"

namespace {

using msh::autonomy::DepthFrame;
using msh::autonomy::lsd::LandingSiteManager;
using msh::autonomy::lsd::LsdParams;

/// A 45-degree-down camera 10 m above gently rolling ground, a 55 x 55 grid of rays (~3k points).
DepthFrame frame_at(double x, std::int64_t stamp) {
  DepthFrame f;
  f.stamp = stamp;
  f.p_WC = Eigen::Vector3d(x, 0.0, 10.0);
  const double down = M_PI / 4.0;
  const Eigen::Vector3d z(std::cos(down), 0.0, -std::sin(down));
  const Eigen::Vector3d xa(0.0, -1.0, 0.0);
  Eigen::Matrix3d r;
  r.col(0) = xa;
  r.col(1) = z.cross(xa);
  r.col(2) = z;
  f.q_WC = Eigen::Quaterniond(r);
  f.range_sigma_per_m = 0.0001F;
  const int n = 55;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d d_c(std::tan(0.5) * (2.0 * i / (n - 1) - 1.0),
                                std::tan(0.5) * (2.0 * j / (n - 1) - 1.0), 1.0);
      const Eigen::Vector3d d_w = r * d_c;
      if (d_w.z() >= -1e-3) {
        continue;
      }
      // Intersect with the ground z = 0.2 sin(0.3 x) cos(0.2 y) by two fixed-point steps.
      double t = -f.p_WC.z() / d_w.z();
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d p = f.p_WC + t * d_w;
        const double h = 0.2 * std::sin(0.3 * p.x()) * std::cos(0.2 * p.y());
        t = (h - f.p_WC.z()) / d_w.z();
      }
      const Eigen::Vector3d p_c = r.transpose() * (t * d_w);
      f.points_C.push_back(p_c.cast<float>());
    }
  }
  return f;
}

void BM_LsdUpdate(benchmark::State& state) {
  LandingSiteManager lsm{LsdParams{}};
  std::vector<DepthFrame> frames;
  for (int i = 0; i < 64; ++i) {
    frames.push_back(frame_at(0.5 * i, static_cast<std::int64_t>(i) * 100'000'000));
  }
  std::size_t k = 0;
  std::int64_t stamp = 0;
  for (auto _ : state) {
    DepthFrame& f = frames[k % frames.size()];
    f.stamp = stamp;
    stamp += 100'000'000;
    lsm.update(f);
    benchmark::DoNotOptimize(lsm.sites().data());
    ++k;
  }
  state.counters["points"] = static_cast<double>(frames[0].points_C.size());
  state.counters["sites"] = static_cast<double>(lsm.sites().size());
}
BENCHMARK(BM_LsdUpdate)->Unit(benchmark::kMicrosecond);

void BM_LsdFinalCheck(benchmark::State& state) {
  LandingSiteManager lsm{LsdParams{}};
  for (int i = 0; i < 32; ++i) {
    lsm.update(frame_at(0.5 * i, static_cast<std::int64_t>(i) * 100'000'000));
  }
  if (lsm.sites().empty()) {
    state.SkipWithError("no site to check");
    return;
  }
  const int id = lsm.sites().front().id;
  for (auto _ : state) {
    benchmark::DoNotOptimize(lsm.final_check(id, 0));
  }
}
BENCHMARK(BM_LsdFinalCheck)->Unit(benchmark::kMicrosecond);

}  // namespace
