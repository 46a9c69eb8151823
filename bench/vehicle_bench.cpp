// Vehicle costs: one 400 Hz physics step + flight-controller step, an LRF sample and a 64x48
// depth frame through the heightmap ray caster.
#include <cmath>
#include <cstdio>
#include <memory>

#include <benchmark/benchmark.h>

#include "terrain/heightmap_ray_caster.hpp"
#include "vehicle/ode_terrain.hpp"
#include "vehicle/vehicle_sim.hpp"

namespace {
using msh::engine::SimTime;
using namespace msh::vehicle;

constexpr std::int64_t kStepNs = 2500000;  // 400 Hz

msh::terrain::Heightmap bumpy(int n, double res) {
  std::vector<float> v(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      v[static_cast<std::size_t>(r) * static_cast<std::size_t>(n) + static_cast<std::size_t>(c)] =
          static_cast<float>(0.5 * std::sin(0.05 * c) * std::cos(0.04 * r) +
                             0.05 * std::sin(0.7 * c));
    }
  }
  return {n, n, res, Eigen::Vector2d(-0.5 * n * res, -0.5 * n * res), std::move(v)};
}

const msh::terrain::Heightmap& map1024() {
  static const auto hm = bumpy(1024, 0.25);
  return hm;
}

/// A hexacopter hovering at `agl` metres in OFFBOARD, over the 1024^2 terrain or flat ground.
std::unique_ptr<VehicleSim> hovering(double agl, const OdeTerrain* terrain,
                                     bool allow_rest = true) {
  VehicleSimConfig c;
  c.allow_rest = allow_rest;
  c.params = load_vehicle_params(preset_path(MSH_SOURCE_DIR, "msh_hexacopter"));
  // A pack large enough to hover through millions of benchmark iterations (hours of sim time).
  c.params.battery.cells_parallel = 400;
  c.terrain = terrain;
  auto sim = std::make_unique<VehicleSim>(c);
  Setpoint sp;
  sp.p_W = sim->truth().p_W + Eigen::Vector3d(0, 0, agl);
  bool armed = false;
  for (int i = 0; i < 400 * 20; ++i) {
    sim->step_physics(SimTime::from_ns(kStepNs));
    if (i % 20 == 0) sim->fc().send_setpoint(sp);
    sim->step_controller(sim->now());
    // After a second of setpoints, once the estimator has initialised (its init_time).
    if (!armed && i >= 400 && sim->estimate().valid) {
      armed = true;
      sim->fc().request_mode(FlightMode::kOffboard);
      sim->fc().arm();
    }
  }
  if (agl > 0.0 && sim->truth().p_W.z() < agl) {
    std::fprintf(stderr, "hovering: did not take off (z = %.2f, mode %s, %s, crash '%s')\n",
                 sim->truth().p_W.z(), mode_name(sim->fc().mode()),
                 sim->fc().last_rejection().c_str(), sim->contact().crash_reason.c_str());
  }
  return sim;
}

void step_loop(benchmark::State& state, VehicleSim& sim) {
  Setpoint sp;
  sp.p_W = sim.estimate().p_W;
  std::int64_t i = 0;
  for (auto _ : state) {
    sim.step_physics(SimTime::from_ns(kStepNs));
    if (++i % 20 == 0) sim.fc().send_setpoint(sp);
    sim.step_controller(sim.now());
  }
  benchmark::DoNotOptimize(sim.truth().p_W.z());
  state.SetItemsProcessed(state.iterations());
}

// In flight at 10 m over terrain: no narrow-phase collision (the AABB test skips it).
void BM_PhysicsAndControllerStep_Hover(benchmark::State& state) {
  static const OdeTerrain terrain(map1024());
  auto sim = hovering(10.0, &terrain);
  step_loop(state, *sim);
}
BENCHMARK(BM_PhysicsAndControllerStep_Hover);

// On the ODE heightfield after the preflight auto-disarm: at rest, the rigid body frozen
// (VehicleSim::resting) — what a trial pays before takeoff and after landing.
void BM_PhysicsAndControllerStep_OnGround(benchmark::State& state) {
  static const OdeTerrain terrain(map1024());
  auto sim = hovering(0.0, &terrain);
  step_loop(state, *sim);
}
BENCHMARK(BM_PhysicsAndControllerStep_OnGround);

// The same with resting off: foot contacts, ODE's LCP and the heightfield collider every step
// (touchdown, sliding, spool-up).
void BM_PhysicsAndControllerStep_GroundContact(benchmark::State& state) {
  static const OdeTerrain terrain(map1024());
  auto sim = hovering(0.0, &terrain, /*allow_rest=*/false);
  step_loop(state, *sim);
}
BENCHMARK(BM_PhysicsAndControllerStep_GroundContact);

void BM_LrfSample(benchmark::State& state) {
  static const msh::terrain::HeightmapRayCaster caster(map1024());
  auto sim = hovering(20.0, nullptr);
  for (auto _ : state)
    benchmark::DoNotOptimize(sim->sample_lrf(caster));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LrfSample);

void BM_DepthFrame64x48(benchmark::State& state) {
  static const msh::terrain::HeightmapRayCaster caster(map1024());
  auto sim = hovering(20.0, nullptr);
  DepthCloud cloud;
  for (auto _ : state) {
    sim->capture_depth(caster, &cloud);
    benchmark::DoNotOptimize(cloud.points_C.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["points"] = static_cast<double>(cloud.points_C.size());
}
BENCHMARK(BM_DepthFrame64x48);

}  // namespace
