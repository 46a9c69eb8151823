// Fsm: transitions of the shipped table (every event in every state), self-transitions,
// re-entry, stale BT outcomes, priorities, pause/abort/reset.
#include "autonomy/fsm/fsm.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>
#include <vector>

#include "autonomy/fsm/event_queue.hpp"

namespace msh::autonomy::fsm {
namespace {

const std::string kShipped = std::string(MSH_SOURCE_DIR) + "/autonomy/data/autonomy.yaml";

class Recorder : public FsmObserver {
 public:
  void on_event(const TransitionRecord& r) override {
    log.push_back(std::string(r.from_name) + ">" + std::string(r.event_name) + ">" +
                  std::string(r.to_name) + ":" + to_string(r.outcome));
  }
  std::vector<std::string> log;
};

// One ScriptedState per row; each runs `script` (default: Running forever).
std::vector<std::unique_ptr<State>> scripted(const TransitionTable& t,
                                             std::vector<StateStatus> script = {}) {
  std::vector<std::unique_ptr<State>> states;
  for (const auto& s : t.states())
    states.push_back(std::make_unique<ScriptedState>(s.name, script));
  return states;
}

ScriptedState& scripted_state(Fsm& fsm, const std::string& name) {
  return dynamic_cast<ScriptedState&>(fsm.state(fsm.table().state_id(name)));
}

// The table's transitions read straight from the YAML (independently of TransitionTable).
TEST(ShippedTable, EveryEventInEveryStateGivesTheTablesTransition) {
  const TransitionTable table = TransitionTable::load_file(kShipped);
  const YAML::Node yaml = YAML::LoadFile(kShipped)["states"];
  ASSERT_EQ(table.states().size(), 8U);
  int checked = 0;
  for (const auto& spec : table.states()) {
    for (const std::string& event : table.events()) {
      Fsm fsm(table, scripted(table));
      fsm.start_in(table.state_id(spec.name), 0);
      ASSERT_EQ(fsm.current_name(), spec.name);
      const YAML::Node tr = yaml[spec.name]["transitions"];
      const std::string expected = tr && tr[event] ? tr[event].as<std::string>() : spec.name;
      const std::uint64_t before = fsm.epoch();
      const EventOutcome outcome = fsm.dispatch(table.event_id(event), 10);
      EXPECT_EQ(fsm.current_name(), expected) << spec.name << " + " << event;
      if (tr && tr[event]) {
        EXPECT_EQ(outcome, EventOutcome::kTransition) << spec.name << " + " << event;
        EXPECT_EQ(fsm.epoch(), before + 1);
      } else {
        EXPECT_EQ(outcome, EventOutcome::kSelfTransition) << spec.name << " + " << event;
        EXPECT_EQ(fsm.epoch(), before);
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 8 * static_cast<int>(table.events().size()));
  EXPECT_EQ(table.events().size(), 13U);  // 12 built-in + TakeoffAborted
}

TEST(ShippedTable, HealthEventsFromTheMission) {
  const TransitionTable t = TransitionTable::load_file(kShipped);
  auto after = [&](const std::string& from, const std::string& event) {
    Fsm fsm(t, scripted(t));
    fsm.start_in(t.state_id(from), 0);
    fsm.dispatch(t.event_id(event), 1);
    return std::string(fsm.current_name());
  };
  // The paper: BatteryLow -> landing with site search; BatteryCritical / StateEstimatorFailure
  // -> emergency landing.
  EXPECT_EQ(after("Mission", "BatteryLow"), "Land");
  EXPECT_EQ(after("Mission", "BatteryCritical"), "EmergencyLand");
  EXPECT_EQ(after("Mission", "StateEstimatorFailure"), "EmergencyLand");
  EXPECT_EQ(after("Mission", "EmergencyBattery"), "EmergencyLand");
  EXPECT_EQ(after("Takeoff", "Failure"), "EmergencyLand");
  EXPECT_EQ(after("Land", "Failure"), "EmergencyLand");
  EXPECT_EQ(after("EmergencyLand", "Success"), "Terminate");
  EXPECT_EQ(after("Terminate", "BatteryCritical"), "Terminate");
}

TEST(Fsm, SelfTransitionKeepsTheStateRunning) {
  const TransitionTable t = TransitionTable::load_file(kShipped);
  Fsm fsm(t, scripted(t));
  Recorder rec;
  fsm.set_observer(&rec);
  fsm.start_in(t.state_id("Land"), 0);
  ScriptedState& land = scripted_state(fsm, "Land");
  fsm.tick(1);
  fsm.tick(2);
  EXPECT_EQ(fsm.dispatch(t.event_id("BatteryLow"), 3), EventOutcome::kSelfTransition);
  fsm.tick(4);
  EXPECT_EQ(land.entries(), 1);
  EXPECT_EQ(land.ticks(), 3);  // not restarted
  ASSERT_EQ(rec.log.size(), 2U);
  EXPECT_EQ(rec.log[1], "Land>BatteryLow>Land:self");
}

TEST(Fsm, ExplicitTransitionToItselfReentersAndRestarts) {
  const TransitionTable t = TransitionTable::load_file(kShipped);
  Fsm fsm(t, scripted(t));
  fsm.start_in(t.state_id("Land"), 0);
  ScriptedState& land = scripted_state(fsm, "Land");
  fsm.tick(1);
  EXPECT_EQ(fsm.dispatch(t.event_id("LandingSiteCheckFailed"), 2), EventOutcome::kTransition);
  EXPECT_EQ(land.entries(), 2);
  EXPECT_EQ(land.ticks(), 0);
}

TEST(Fsm, BehaviourOutcomeEndsTickingAndStaleOutcomesAreDropped) {
  const TransitionTable t = TransitionTable::load_file(kShipped);
  Fsm fsm(t, scripted(t, {StateStatus::kRunning, StateStatus::kSuccess}));
  Recorder rec;
  fsm.set_observer(&rec);
  fsm.start(0);
  EXPECT_EQ(fsm.current_name(), "Idle");
  EXPECT_FALSE(fsm.tick(1).completed);
  const std::uint64_t idle_epoch = fsm.epoch();
  const TickResult r = fsm.tick(2);
  EXPECT_TRUE(r.completed);
  EXPECT_EQ(r.status, StateStatus::kSuccess);
  EXPECT_FALSE(fsm.tick(3).completed);  // not ticked again
  EXPECT_EQ(scripted_state(fsm, "Idle").ticks(), 2);
  EXPECT_EQ(fsm.dispatch(t.event_id("Success"), 4, idle_epoch), EventOutcome::kTransition);
  EXPECT_EQ(fsm.current_name(), "Init");
  // The same outcome delivered again belongs to Idle's visit, not Init's.
  EXPECT_EQ(fsm.dispatch(t.event_id("Success"), 5, idle_epoch), EventOutcome::kStale);
  EXPECT_EQ(fsm.current_name(), "Init");
}

TEST(Fsm, RunsTheShippedTableToTerminateWhenEveryTreeSucceeds) {
  const TransitionTable t = TransitionTable::load_file(kShipped);
  Fsm fsm(t, scripted(t, {StateStatus::kRunning, StateStatus::kSuccess}));
  Recorder rec;
  fsm.set_observer(&rec);
  fsm.start(0);
  for (TimeNs now = 1; now < 100 && !fsm.finished(); ++now) {
    const TickResult r = fsm.tick(now);
    if (r.completed && !fsm.finished())
      fsm.dispatch(t.event_id(r.status == StateStatus::kSuccess ? "Success" : "Failure"), now,
                   fsm.epoch());
  }
  EXPECT_TRUE(fsm.finished());
  const std::vector<std::string> expected = {">>Idle:transition",
                                             "Idle>Success>Init:transition",
                                             "Init>Success>PreChecks:transition",
                                             "PreChecks>Success>Takeoff:transition",
                                             "Takeoff>Success>Mission:transition",
                                             "Mission>Success>Land:transition",
                                             "Land>Success>Terminate:transition"};
  EXPECT_EQ(rec.log, expected);
}

TEST(Fsm, PauseAbortReset) {
  const TransitionTable t = TransitionTable::load_file(kShipped);
  Fsm fsm(t, scripted(t));
  fsm.start_in(t.state_id("Mission"), 0);
  ScriptedState& m = scripted_state(fsm, "Mission");
  fsm.tick(1);
  fsm.pause();
  fsm.tick(2);
  EXPECT_EQ(m.ticks(), 1);
  fsm.resume();
  fsm.tick(3);
  EXPECT_EQ(m.ticks(), 2);
  fsm.abort();
  EXPECT_TRUE(fsm.aborted());
  fsm.tick(4);
  EXPECT_EQ(m.ticks(), 2);
  fsm.reset();
  EXPECT_EQ(m.ticks(), 0);
  fsm.tick(5);
  EXPECT_EQ(m.ticks(), 1);
  EXPECT_EQ(m.entries(), 1);
}

TEST(EventQueue, MostUrgentFirstThenArrivalOrder) {
  const TransitionTable t = TransitionTable::load_file(kShipped);
  EventQueue q(t);
  for (const char* name : {"Success", "BatteryLow", "LinkLost", "BatteryCritical", "BatteryLow",
                           "EmergencyBattery", "StateEstimatorFailure", "ActuatorFailure"}) {
    QueuedEvent e;
    e.event = t.event_id(name);
    q.push(e);
  }
  std::vector<std::string> order;
  QueuedEvent e;
  std::vector<std::uint64_t> seqs;
  while (q.pop(&e)) {
    order.push_back(t.events()[static_cast<size_t>(e.event)]);
    seqs.push_back(e.seq);
  }
  const std::vector<std::string> expected = {
      "EmergencyBattery", "BatteryCritical", "StateEstimatorFailure",
      "ActuatorFailure",  "LinkLost",        "BatteryLow",
      "BatteryLow",       "Success"};
  EXPECT_EQ(order, expected);
  EXPECT_LT(seqs[5], seqs[6]);  // the two BatteryLow keep their order
}

TEST(Fsm, PrioritiesDecideWhenEventsArriveTogether) {
  // Mission gets BatteryLow and BatteryCritical in the same step: BatteryCritical wins
  // (EmergencyLand), then BatteryLow is a self-transition there.
  const TransitionTable t = TransitionTable::load_file(kShipped);
  Fsm fsm(t, scripted(t));
  Recorder rec;
  fsm.set_observer(&rec);
  fsm.start_in(t.state_id("Mission"), 0);
  EventQueue q(t);
  QueuedEvent low;
  low.event = t.event_id("BatteryLow");
  QueuedEvent crit;
  crit.event = t.event_id("BatteryCritical");
  q.push(low);
  q.push(crit);
  QueuedEvent e;
  while (q.pop(&e))
    fsm.dispatch(e.event, 1, e.epoch);
  EXPECT_EQ(fsm.current_name(), "EmergencyLand");
  ASSERT_EQ(rec.log.size(), 3U);
  EXPECT_EQ(rec.log[1], "Mission>BatteryCritical>EmergencyLand:transition");
  EXPECT_EQ(rec.log[2], "EmergencyLand>BatteryLow>EmergencyLand:self");
}

}  // namespace
}  // namespace msh::autonomy::fsm
