// Autonomy benchmarks (DESIGN.md budgets): shipped Land tree tick <= 0.5 us with zero heap
// allocations per tick; event -> completed transition <= 1 us; Coordinator + Healthguard step
// <= 5 us (LSD excluded). Allocations are counted by replacing the global operator new.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "autonomy/bt/factory.hpp"
#include "autonomy/coordinator.hpp"
#include "autonomy/lsd/landing_site.hpp"
#include "autonomy/nodes/register_mission_nodes.hpp"
#include "autonomy/testing/fake_connector.hpp"

namespace {
long g_allocations = 0;  // single-threaded benchmark: a plain counter is enough
}  // namespace

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace {

using namespace msh::autonomy;
constexpr TimeNs kMs = 1'000'000;
constexpr TimeNs kS = 1000 * kMs;
const std::string kData = std::string(MSH_SOURCE_DIR) + "/autonomy/data/";

MissionPlan bench_plan() {
  MissionPlan plan;
  Waypoint takeoff;
  takeoff.kind = WaypointKind::kTakeoff;
  takeoff.p_W = {0.0, 0.0, 5.0};
  Waypoint far;
  far.p_W = {1000.0, 0.0, 5.0};
  far.speed_mps = 4.0;
  plan.waypoints = {takeoff, far};
  return plan;
}

// The shipped Land tree, flying towards the closest published site (Running every tick).
void BM_LandTreeTick(benchmark::State& state) {
  testing::FakeConnector vehicle;
  vehicle.mutable_telemetry().estimate.p_W = {0.0, 0.0, 10.0};
  vehicle.mutable_telemetry().armed = true;
  vehicle.mutable_telemetry().landed = LandedState::kInAir;
  vehicle.mutable_telemetry().mode = FlightMode::kOffboard;
  GlobalBlackboard blackboard;
  lsd::LandingSite site;
  site.id = 1;
  site.position = {500.0, 0.0, 0.0};
  site.confidence = 0.9;
  blackboard.set("landing_sites", std::vector<lsd::LandingSite>{site});
  nodes::MissionContext ctx;
  ctx.connector = &vehicle;
  ctx.blackboard = &blackboard;
  bt::Factory factory;
  nodes::register_mission_nodes(factory, &ctx);
  factory.set_clock([&vehicle] { return vehicle.now(); });
  bt::Tree tree = factory.create_tree_from_file(kData + "trees/land.xml", blackboard.scope());
  for (int i = 0; i < 3; ++i)
    tree.tick_once();  // into the running FlyToPosition
  if (tree.root_status() != bt::NodeStatus::kRunning) state.SkipWithError("tree not running");
  const long before = g_allocations;
  for (auto _ : state)
    benchmark::DoNotOptimize(tree.tick_once());
  state.counters["nodes"] = static_cast<double>(tree.nodes().size());
  state.counters["allocs_per_tick"] =
      static_cast<double>(g_allocations - before) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_LandTreeTick);

// A Coordinator flying the plan's long leg (Mission state, FlyToWaypoint running), LSD off.
struct MissionRig {
  testing::FakeConnector vehicle;
  ParameterServer params = Coordinator::default_parameters(kData + "autonomy.yaml");
  std::unique_ptr<Coordinator> coordinator;
  TimeNs now = 0;
  MissionRig() {
    params.set("autonomy.lsd.enabled", false);
    coordinator =
        std::make_unique<Coordinator>(kData + "autonomy.yaml", vehicle, params, bench_plan());
    for (; now < 120 * kS; now += 10 * kMs) {
      vehicle.advance_to(now);
      coordinator->step(now);
      if (coordinator->current_state() == "Mission" && vehicle.telemetry().estimate.p_W.x() > 5.0)
        break;
    }
  }
};

// Event -> completed transition, in process: Fsm::dispatch of LandingSiteCheckFailed in
// Land (an explicit re-entry: halt + on_exit of the running tree, reset + on_enter).
void BM_EventToTransition(benchmark::State& state) {
  MissionRig rig;
  fsm::Fsm& fsm = rig.coordinator->fsm();
  const fsm::EventId low = rig.coordinator->table().event_id("BatteryLow");
  const fsm::EventId recheck = rig.coordinator->table().event_id("LandingSiteCheckFailed");
  fsm.dispatch(low, rig.now);  // Mission -> Land
  fsm.tick(rig.now);
  if (fsm.current_name() != "Land") state.SkipWithError("not in Land");
  const long before = g_allocations;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fsm.dispatch(recheck, rig.now));
  }
  state.counters["allocs_per_transition"] =
      static_cast<double>(g_allocations - before) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_EventToTransition);

// The same through the Coordinator's queue: post_event + step (Healthguard, dispatch by
// priority, BT tick of the new state).
void BM_PostEventToTransition(benchmark::State& state) {
  MissionRig rig;
  Event low;
  low.name = events::kBatteryLow;
  rig.coordinator->post_event(low);
  rig.coordinator->step(rig.now += 50 * kMs);
  Event recheck;
  recheck.name = events::kLandingSiteCheckFailed;
  recheck.source = EventSource::kLandingSiteManager;
  for (auto _ : state) {
    rig.coordinator->post_event(recheck);
    rig.coordinator->step(rig.now += 50 * kMs);
  }
  if (rig.coordinator->current_state() != "Land") state.SkipWithError("not in Land");
}
BENCHMARK(BM_PostEventToTransition);

// Event -> command (issue 9's latency figure, in process): in Mission, BatteryCritical is posted
// and the next step dispatches it (Mission -> EmergencyLand), ticks the new tree and sends its
// first setpoint to the Connector. Each iteration starts from a fresh Mission (not timed).
// Over MAVLink the connector adds one SET_POSITION_TARGET_LOCAL_NED encode (~0.2 us, see
// mavlink_bench) and a UDP sendto; in msh-voxl2 an event raised from telemetry also waits for
// the next 20 Hz step (up to 50 ms) and the monitor's debounce.
void BM_EventToCommand(benchmark::State& state) {
  long commanded = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto rig = std::make_unique<MissionRig>();
    const long before = rig->vehicle.setpoints();
    Event critical;
    critical.name = events::kBatteryCritical;
    critical.source = EventSource::kHealthguard;
    const TimeNs at = rig->now + 50 * kMs;
    state.ResumeTiming();
    rig->coordinator->post_event(critical);
    rig->coordinator->step(at);
    state.PauseTiming();
    if (rig->coordinator->current_state() == "EmergencyLand" && rig->vehicle.setpoints() > before) {
      ++commanded;
    }
    rig.reset();
    state.ResumeTiming();
  }
  if (commanded != static_cast<long>(state.iterations()))
    state.SkipWithError("no EmergencyLand command in the step");
}
BENCHMARK(BM_EventToCommand)->Iterations(50)->Unit(benchmark::kMicrosecond);

// Coordinator + Healthguard step with a BT tick every step (50 ms apart), LSD off.
void BM_CoordinatorStep(benchmark::State& state) {
  MissionRig rig;
  if (rig.coordinator->current_state() != "Mission") state.SkipWithError("not in Mission");
  const long before = g_allocations;
  for (auto _ : state)
    rig.coordinator->step(rig.now += 50 * kMs);
  state.counters["allocs_per_step"] =
      static_cast<double>(g_allocations - before) / static_cast<double>(state.iterations());
  if (rig.coordinator->current_state() != "Mission") state.SkipWithError("left Mission");
}
BENCHMARK(BM_CoordinatorStep);

}  // namespace
