#include <cmath>
#include <thread>

#include <gtest/gtest.h>

#include "sim_helpers.hpp"
#include "terrain/heightmap_ray_caster.hpp"
#include "vehicle/ode_terrain.hpp"

namespace msh::vehicle {
namespace {

using testing::config;
using testing::Flyer;
using testing::preset;

terrain::Heightmap bumpy() {
  const int n = 120;
  std::vector<float> v(static_cast<std::size_t>(n * n));
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      v[static_cast<std::size_t>(r * n + c)] =
          static_cast<float>(0.4 * std::sin(0.3 * c) * std::cos(0.23 * r) + 0.02 * c);
    }
  }
  return terrain::Heightmap(n, n, 0.5, Eigen::Vector2d(-30.0, -30.0), std::move(v));
}

/// A 60 s trial: takeoff, a square with gusts and map fixes, LRF at 20 Hz and depth at 1 Hz,
/// land on bumpy terrain. Returns the trace digest over sampled state, sensors and events.
std::uint64_t flight_digest(const OdeTerrain& ode, const terrain::RayCaster& caster,
                            std::uint64_t trial) {
  auto c = config(preset("ingenuity",
                         "wind: {mean: [1.0, 0.5, 0.0], gust_sigma: 1.0}\n"
                         "estimator: {fix_interval: 10.0}\n"),
                  trial);
  c.terrain = &ode;
  engine::Trace trace;
  Flyer f(c);
  f.sim->set_trace(&trace);
  EXPECT_TRUE(f.takeoff_offboard(f.sim->truth().p_W + Eigen::Vector3d(0, 0, 8.0)));
  const Eigen::Vector3d corners[] = {{8, 0, 8}, {8, 8, 8}, {0, 8, 8}, {0, 0, 8}};
  int step = 0;
  DepthCloud cloud;
  auto sensors = [&] {
    ++step;
    if (step % 20 == 0) {
      const auto r = f.sim->sample_lrf(caster);
      trace.sample(f.sim->now(), "lrf", "d", r.valid ? r.distance : -1.0);
    }
    if (step % 40 == 0) f.sim->record_sample(trace);
    if (step % 400 == 0 && f.sim->capture_depth(caster, &cloud)) {
      double sum = 0.0;
      for (const auto& p : cloud.points_C)
        sum += p.z();
      trace.sample(f.sim->now(), "camera", "sum_z", sum);
    }
  };
  for (const auto& corner : corners) {
    f.sp.p_W = corner;
    f.run(10.0, sensors);
  }
  f.streaming = false;  // offboard loss -> hold -> land
  EXPECT_TRUE(f.sim->fc().request_mode(FlightMode::kAutoLand));
  f.run(16.0, sensors);
  EXPECT_FALSE(f.sim->contact().crashed);
  EXPECT_GE(f.sim->contact().touchdowns, 1);
  return trace.digest();
}

TEST(Determinism, SixtySecondFlightSameDigestTwiceAndInTwoThreads) {
  const auto hm = bumpy();
  const OdeTerrain ode(hm);
  const terrain::HeightmapRayCaster caster(hm);
  const std::uint64_t a = flight_digest(ode, caster, 7);
  const std::uint64_t b = flight_digest(ode, caster, 7);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, flight_digest(ode, caster, 8));  // another trial seed flies differently
  std::uint64_t t1 = 0, t2 = 0;
  std::thread th1([&] { t1 = flight_digest(ode, caster, 7); });
  std::thread th2([&] { t2 = flight_digest(ode, caster, 7); });
  th1.join();
  th2.join();
  EXPECT_EQ(t1, a);
  EXPECT_EQ(t2, a);
}

}  // namespace
}  // namespace msh::vehicle
