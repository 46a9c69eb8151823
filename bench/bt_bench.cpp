// Behavior tree tick cost: a ~25-node landing tree (reactive sequence over conditions, fallbacks,
// a subtree, Timeout on the clock, a stateful action that keeps running), with heap allocations
// per tick counted by a replacement global operator new (budget: 0 allocations, <= 0.5 us).
#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>

#include "autonomy/blackboard.hpp"
#include "autonomy/bt/factory.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;  // NOLINT(cppcoreguidelines-no-malloc)
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}  // NOLINT(cppcoreguidelines-no-malloc)
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);  // NOLINT(cppcoreguidelines-no-malloc)
}

namespace {

using msh::autonomy::GlobalBlackboard;
using msh::autonomy::TimeNs;
namespace bt = msh::autonomy::bt;

/// Flies towards a target: Running forever (the steady state of a Land tree between ticks).
class FlyTo final : public bt::StatefulActionNode {
 public:
  FlyTo(const std::string& name, const bt::NodeConfig& config)
      : bt::StatefulActionNode(name, config) {}
  static bt::PortsList provided_ports() {
    return {bt::input_port<Eigen::Vector3d>("target", "goal [m] ENU"),
            bt::input_port<double>("speed", 1.0, "[m/s]"),
            bt::output_port<double>("distance", "remaining [m]")};
  }

 private:
  bt::NodeStatus on_start() override { return bt::NodeStatus::kRunning; }
  bt::NodeStatus on_running() override {
    get_input("target", &target_);
    get_input("speed", &speed_);
    set_output("distance", target_.norm() / speed_);
    return bt::NodeStatus::kRunning;
  }
  void on_halted() override {}
  Eigen::Vector3d target_ = Eigen::Vector3d::Zero();
  double speed_ = 1.0;
};

constexpr const char* kTree = R"(<root BTCPP_format="4" main_tree_to_execute="Land">
  <BehaviorTree ID="Land">
    <ReactiveSequence>
      <IsTrue value="{@battery_ok}"/>
      <IsTrue value="{@estimator_ok}"/>
      <Inverter><IsTrue value="{@link_lost}"/></Inverter>
      <IsTrue value="{@actuators_ok}"/>
      <Sequence>
        <Fallback>
          <Sequence>
            <IsTrue value="{@site_known}"/>
            <CheckSite score="{@site_score}"/>
          </Sequence>
          <Sequence>
            <IsTrue value="{low_altitude}"/>
            <RetryUntilSuccessful num_attempts="3"><CheckSite score="{@site_score}"/></RetryUntilSuccessful>
          </Sequence>
          <ForceSuccess><AlwaysFailure/></ForceSuccess>
        </Fallback>
        <SubTree ID="Approach" target="{@site}"/>
      </Sequence>
    </ReactiveSequence>
  </BehaviorTree>
  <BehaviorTree ID="Approach">
    <Sequence>
      <Fallback>
        <IsTrue value="{armed}"/>
        <AlwaysSuccess/>
      </Fallback>
      <Timeout msec="60000">
        <FlyTo target="{target}" speed="2.0" distance="{distance}"/>
      </Timeout>
      <AlwaysSuccess/>
    </Sequence>
  </BehaviorTree>
</root>)";

void BM_BtTickLandTree(benchmark::State& state) {
  TimeNs now = 0;
  bt::Factory factory;
  factory.set_clock([&now] { return now; });
  factory.register_node_type<FlyTo>("FlyTo");
  factory.register_simple_condition(
      "IsTrue",
      [](bt::TreeNode& n) {
        bool v = false;
        return n.get_input("value", &v) && v ? bt::NodeStatus::kSuccess : bt::NodeStatus::kFailure;
      },
      {bt::input_port<bool>("value", "flag")});
  factory.register_simple_condition("CheckSite",
                                    [](bt::TreeNode& n) {
                                      double s = 0.0;
                                      return n.get_input("score", &s) && s > 0.5
                                                 ? bt::NodeStatus::kSuccess
                                                 : bt::NodeStatus::kFailure;
                                    },
                                    {bt::input_port<double>("score", "site confidence")});
  GlobalBlackboard global;
  global.set("battery_ok", true);
  global.set("estimator_ok", true);
  global.set("link_lost", false);
  global.set("actuators_ok", true);
  global.set("site_known", true);
  global.set("site_score", 0.9);
  global.set("site", Eigen::Vector3d(10.0, -4.0, 0.0));
  bt::Tree tree = factory.create_tree_from_text(kTree, global.scope());
  long changes = 0;
  if (state.range(0) != 0) {  // Arg(1): with a status observer attached (the trace's case)
    tree.add_status_observer([&changes](const bt::StatusChange&) { ++changes; });
  }
  tree.tick_once();  // FlyTo is now running; every further tick re-evaluates the conditions

  const long before = g_allocations.load();
  for (auto _ : state) {
    now += 50'000'000;  // 20 Hz
    if (now > 50'000'000'000) now = 0;
    benchmark::DoNotOptimize(tree.tick_once());
  }
  const long allocations = g_allocations.load() - before;
  state.counters["nodes"] = static_cast<double>(tree.nodes().size());
  state.counters["allocs_per_tick"] =
      static_cast<double>(allocations) / static_cast<double>(state.iterations());
  state.counters["status_changes_per_tick"] =
      static_cast<double>(changes) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_BtTickLandTree)->ArgName("observer")->Arg(0)->Arg(1);

}  // namespace
