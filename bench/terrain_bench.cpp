// Terrain budgets (DESIGN.md): OctoMap build from a 1024^2 DEM at 0.25 m <= 0.5 s; castRay
// <= 3 us at flight geometry (10-30 m altitude, 45 deg down); a 64 x 48 depth image <= 1 ms.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "engine/rng.hpp"
#include "terrain/hazard_map.hpp"
#include "terrain/heightmap_ray_caster.hpp"
#include "terrain/octree_terrain.hpp"
#include "terrain/terrain_generator.hpp"

namespace {

using msh::terrain::GeneratorParams;
using msh::terrain::HeightmapRayCaster;
using msh::terrain::OctreeParams;
using msh::terrain::OctreeTerrain;
using msh::terrain::RayHit;
using msh::terrain::Terrain;
using msh::terrain::TerrainGenerator;

// 1024 x 1024 cells at 0.25 m (255.75 m square), default Mars parameters.
const Terrain& mars_1024() {
  static const Terrain t = [] {
    GeneratorParams p;
    p.size_x = 1023 * 0.25;
    p.size_y = 1023 * 0.25;
    p.resolution = 0.25;
    return TerrainGenerator(p).generate(2026);
  }();
  return t;
}

const OctreeTerrain& octree_1024() {
  static const std::unique_ptr<OctreeTerrain> t =
      OctreeTerrain::build(mars_1024().heightmap, OctreeParams{0.25, 1});
  return *t;
}

const HeightmapRayCaster& march_1024() {
  static const HeightmapRayCaster c(mars_1024().heightmap);
  return c;
}

struct Ray {
  Eigen::Vector3d o;
  Eigen::Vector3d d;
};

std::vector<Ray> flight_rays() {
  msh::engine::Rng rng(1);
  std::vector<Ray> rays;
  for (int i = 0; i < 4096; ++i) {
    const double az = rng.uniform(0.0, 6.283185307179586);
    const double ox = rng.uniform(-90, 90);  // one draw per statement (DESIGN.md)
    const double oy = rng.uniform(-90, 90);
    const double oz = rng.uniform(10, 30);
    const Eigen::Vector3d o(ox, oy, oz);
    rays.push_back({o, Eigen::Vector3d(std::cos(az), std::sin(az), -1.0).normalized()});
  }
  return rays;
}

void BM_OctreeBuild1024(benchmark::State& state) {
  const Terrain& t = mars_1024();
  for (auto _ : state) {
    auto tree = OctreeTerrain::build(t.heightmap, OctreeParams{0.25, 1});
    benchmark::DoNotOptimize(tree.get());
    state.PauseTiming();  // freeing 1.3 M nodes is not part of the build
    tree.reset();
    state.ResumeTiming();
  }
  state.counters["leaves"] = static_cast<double>(octree_1024().leaf_count());
  state.counters["MB"] = static_cast<double>(octree_1024().memory_bytes()) / 1e6;
}
BENCHMARK(BM_OctreeBuild1024)->Unit(benchmark::kMillisecond)->Iterations(3);

template <typename Caster>
void cast_rays(benchmark::State& state, const Caster& caster) {
  const std::vector<Ray> rays = flight_rays();
  std::size_t i = 0;
  std::size_t hits = 0;
  for (auto _ : state) {
    const Ray& r = rays[i++ & 4095U];
    const RayHit h = caster.cast(r.o, r.d, 100.0);
    hits += h.hit ? 1 : 0;
    benchmark::DoNotOptimize(h);
  }
  state.counters["hit_rate"] = static_cast<double>(hits) / static_cast<double>(state.iterations());
}

void BM_CastRayOctree(benchmark::State& state) {
  cast_rays(state, octree_1024());
}
void BM_CastRayHeightmap(benchmark::State& state) {
  cast_rays(state, march_1024());
}
BENCHMARK(BM_CastRayOctree)
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_CastRayHeightmap)
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// A 64 x 48 depth image, 60 deg horizontal field of view, camera at 20 m looking 45 deg down.
template <typename Caster>
void depth_image(benchmark::State& state, const Caster& caster) {
  std::vector<Eigen::Vector3d> dirs;
  const double f = 32.0 / std::tan(30.0 * 3.141592653589793 / 180.0);
  const Eigen::Vector3d fwd = Eigen::Vector3d(0, 1, -1).normalized();
  const Eigen::Vector3d right(1, 0, 0);
  const Eigen::Vector3d up = right.cross(fwd) * -1.0;
  for (int v = 0; v < 48; ++v) {
    for (int u = 0; u < 64; ++u) {
      dirs.push_back((fwd * f + right * (u - 31.5) - up * (v - 23.5)).normalized());
    }
  }
  std::vector<RayHit> hits(dirs.size());
  const Eigen::Vector3d origin(0.0, -20.0, 20.0 + mars_1024().heightmap.height_at(0.0, -20.0));
  for (auto _ : state) {
    caster.cast_batch(origin, dirs, 100.0, hits);
    benchmark::DoNotOptimize(hits.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(dirs.size()));  // rays
}
void BM_DepthImage64x48Octree(benchmark::State& state) {
  depth_image(state, octree_1024());
}
void BM_DepthImage64x48Heightmap(benchmark::State& state) {
  depth_image(state, march_1024());
}
BENCHMARK(BM_DepthImage64x48Octree)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DepthImage64x48Heightmap)->Unit(benchmark::kMillisecond);

void BM_HazardMap1024(benchmark::State& state) {
  const Terrain& t = mars_1024();
  for (auto _ : state) {
    const msh::terrain::HazardMap map(t, msh::terrain::HazardLimits{});
    benchmark::DoNotOptimize(map.safe_fraction());
  }
}
BENCHMARK(BM_HazardMap1024)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_Generate1024(benchmark::State& state) {
  GeneratorParams p;
  p.size_x = 1023 * 0.25;
  p.size_y = 1023 * 0.25;
  const TerrainGenerator gen(p);
  for (auto _ : state) {
    const Terrain t = gen.generate(7);
    benchmark::DoNotOptimize(t.heightmap.data().data());
  }
}
BENCHMARK(BM_Generate1024)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
