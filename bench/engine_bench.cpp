// Engine kernel costs: scheduled events and RNG draws.
#include <benchmark/benchmark.h>

#include "engine/rng.hpp"
#include "engine/scheduler.hpp"
#include "engine/trace.hpp"

namespace {
using msh::engine::Period;
using msh::engine::Rng;
using msh::engine::Scheduler;
using msh::engine::SimTime;

// Cost per executed event with the simulator's typical mix: a handful of periodic tasks at
// co-prime rates (400 Hz physics, 250 Hz controller, 20 Hz LRF, 20 Hz autonomy, 1 Hz camera).
void BM_SchedulerPeriodicEvent(benchmark::State& state) {
  Scheduler s;
  std::uint64_t sink = 0;
  for (std::int64_t hz : {400, 250, 20, 20, 1}) {
    s.add_periodic("t", Period::hz(hz), 0, [&sink](SimTime t) { sink += t.ns(); });
  }
  for (auto _ : state) {
    s.step();
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SchedulerPeriodicEvent);

void BM_SchedulerOneShotEvent(benchmark::State& state) {
  Scheduler s;
  std::uint64_t sink = 0;
  for (auto _ : state) {
    s.schedule_at(s.now() + SimTime::from_us(10), 0, [&sink](SimTime t) { sink += t.ns(); });
    s.step();
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SchedulerOneShotEvent);

void BM_RngU64(benchmark::State& state) {
  Rng rng(1);
  for (auto _ : state)
    benchmark::DoNotOptimize(rng.next_u64());
}
BENCHMARK(BM_RngU64);

void BM_RngUniform(benchmark::State& state) {
  Rng rng(1);
  for (auto _ : state)
    benchmark::DoNotOptimize(rng.uniform());
}
BENCHMARK(BM_RngUniform);

void BM_RngNormal(benchmark::State& state) {
  Rng rng(1);
  for (auto _ : state)
    benchmark::DoNotOptimize(rng.normal());
}
BENCHMARK(BM_RngNormal);

void BM_TraceSample(benchmark::State& state) {
  msh::engine::Trace trace;
  std::int64_t t = 0;
  for (auto _ : state)
    trace.sample(SimTime::from_ns(++t), "vehicle", "z", 1.5);
  benchmark::DoNotOptimize(trace.digest());
}
BENCHMARK(BM_TraceSample);

}  // namespace
