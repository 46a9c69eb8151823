// The validator validated: deliberate defects, each in a copy of the shipped autonomy
// configuration or parameters, run through small campaigns' worth of trials. Each row says
// which campaign metric catches the defect (or that none does: a finding, asserted so the
// table in docs/verdicts.md stays true). The same trials with the shipped configuration are
// the control: they must not raise the metric.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "scenarios/simulation.hpp"

namespace msh::scenarios {
namespace {

namespace fs = std::filesystem;

const fs::path kSrc = MSH_SOURCE_DIR;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write(const fs::path& p, const std::string& s) {
  std::ofstream(p, std::ios::binary) << s;
}

/// Replaces the first `old` after `anchor` (or from the start) by `now`; fails if absent.
std::string replace_after(std::string s, const std::string& anchor, const std::string& old,
                          const std::string& now) {
  const std::size_t from = anchor.empty() ? 0 : s.find(anchor);
  EXPECT_NE(from, std::string::npos) << anchor;
  const std::size_t at = s.find(old, from == std::string::npos ? 0 : from);
  EXPECT_NE(at, std::string::npos) << old;
  if (at != std::string::npos) s.replace(at, old.size(), now);
  return s;
}

/// A copy of a shipped scenario whose autonomy config is a copy of the shipped one, changed by
/// `edit_config`, with `extra_params` added to its autonomy.params.
struct Variant {
  std::string name;
  std::string scenario = "default.yaml";
  std::function<std::string(std::string)> edit_config = [](std::string s) { return s; };
  std::string extra_params;
  std::function<void(const fs::path& autonomy_dir)> edit_files = [](const fs::path&) {};
};

fs::path build(const Variant& v) {
  const fs::path dir = fs::temp_directory_path() / ("msh_defect_" + v.name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy(kSrc / "autonomy/data", dir / "autonomy", fs::copy_options::recursive);
  write(dir / "autonomy/autonomy.yaml", v.edit_config(read(dir / "autonomy/autonomy.yaml")));
  v.edit_files(dir / "autonomy");
  std::string s = read(kSrc / "scenarios/data" / v.scenario);
  s = replace_after(s, "", "../../vehicle/", (kSrc / "vehicle").string() + "/");
  s = replace_after(s, "", "mission: plans/",
                    "mission: " + (kSrc / "scenarios/data/plans").string() + "/");
  s = replace_after(s, "", "../../autonomy/data/autonomy.yaml",
                    (dir / "autonomy/autonomy.yaml").string());
  s = replace_after(s, "", "  params:\n", "  params:\n" + v.extra_params);
  write(dir / "scenario.yaml", s);
  return dir / "scenario.yaml";
}

/// What a campaign reports, summed over the trials.
struct Metrics {
  int trials = 0;
  int incorrect = 0;
  int unsafe = 0;  // crash + unsafe_landing
  int hung = 0;
  int missed = 0;  // injected faults the Healthguard did not detect
  int false_alarms = 0;
  std::string detail;
};

Metrics run_trials(const fs::path& scenario, const std::vector<TrialOverrides>& trials) {
  const auto model = ScenarioModel::load(scenario.string());
  Metrics m;
  std::uint64_t seed = 1;
  for (const auto& o : trials) {
    TrialRequest req;
    req.seed = seed++;
    req.overrides = o;
    const TrialRecord r = run_trial(*model, req);
    ++m.trials;
    m.incorrect += r.incorrect_transitions;
    m.unsafe += is_unsafe(r.outcome) ? 1 : 0;
    m.hung += r.outcome == Outcome::kHung ? 1 : 0;
    m.missed += r.detected == 0 ? 1 : 0;
    m.false_alarms += r.false_alarms;
    m.detail += std::string(outcome_name(r.outcome)) + " " + r.final_state + " " + r.error + "; ";
  }
  return m;
}

EventInjection on_state(const char* event, const char* state, double delay) {
  EventInjection e;
  e.event = event;
  e.trigger = EventInjection::Trigger::kOnState;
  e.state = state;
  e.delay_s = delay;
  return e;
}

TrialOverrides events(std::vector<EventInjection> e) {
  TrialOverrides o;
  o.events = std::move(e);
  return o;
}

TrialOverrides fault(const char* component, const char* type, double magnitude, double onset) {
  TrialOverrides o;
  FaultInjection f;
  f.component = component;
  f.type = type;
  f.magnitude = magnitude;
  f.onset_s = onset;
  o.faults.push_back(f);
  return o;
}

/// Runs `trials` with the shipped configuration and with the defect; returns both.
std::pair<Metrics, Metrics> control_and_defect(const Variant& defect,
                                               const std::vector<TrialOverrides>& trials) {
  Variant control;
  control.name = defect.name + "_control";
  control.scenario = defect.scenario;
  return {run_trials(build(control), trials), run_trials(build(defect), trials)};
}

/// A defect in the FSM's own table, flown on arroyo with `trial`: the oracle must count
/// incorrect transitions with the defect and none with the shipped table.
void expect_incorrect_transitions(const std::string& name,
                                  std::function<std::string(std::string)> edit,
                                  const TrialOverrides& trial) {
  Variant v;
  v.name = name;
  v.scenario = "arroyo.yaml";
  v.edit_config = std::move(edit);
  const auto [c, d] = control_and_defect(v, {trial});
  EXPECT_EQ(c.incorrect, 0) << c.detail;
  EXPECT_GT(d.incorrect, 0) << d.detail;
}

TEST(SeededDefects, SwappedPrioritiesAreIncorrectTransitions) {
  // Both in the same step of Mission: BatteryCritical must win (EmergencyLand).
  expect_incorrect_transitions(
      "swapped_priorities",
      [](std::string s) {
        s = replace_after(s, "priorities:", "  - BatteryCritical\n", "  - PLACEHOLDER\n");
        s = replace_after(s, "priorities:", "  - BatteryLow\n", "  - BatteryCritical\n");
        return replace_after(s, "priorities:", "  - PLACEHOLDER\n", "  - BatteryLow\n");
      },
      events({on_state("BatteryLow", "Mission", 5), on_state("BatteryCritical", "Mission", 5)}));
}

TEST(SeededDefects, AMissingTransitionIsAnIncorrectTransition) {
  expect_incorrect_transitions(
      "missing_transition",
      [](std::string s) {
        return replace_after(s, "  Mission:\n", "      BatteryCritical: EmergencyLand\n", "");
      },
      events({on_state("BatteryCritical", "Mission", 5)}));
}

TEST(SeededDefects, AWrongTargetIsAnIncorrectTransition) {
  expect_incorrect_transitions(
      "wrong_target",
      [](std::string s) {
        return replace_after(s, "  Mission:\n", "      BatteryLow: Land\n",
                             "      BatteryLow: EmergencyLand\n");
      },
      events({on_state("BatteryLow", "Mission", 5)}));
}

TEST(SeededDefects, ATreeThatNeverReturnsHangs) {
  Variant v;
  v.name = "never_returns";
  v.scenario = "arroyo.yaml";
  v.edit_files = [](const fs::path& dir) {
    std::string t = read(dir / "trees/terminate.xml");
    t = replace_after(t, "", "      <Disarm/>\n",
                      "      <Disarm/>\n      <KeepRunningUntilFailure><AlwaysSuccess/>"
                      "</KeepRunningUntilFailure>\n");
    write(dir / "trees/terminate.xml", t);
  };
  const auto [c, d] = control_and_defect(v, {TrialOverrides{}});
  EXPECT_EQ(c.hung, 0) << c.detail;
  EXPECT_GT(d.hung, 0) << d.detail;
}

TEST(SeededDefects, BatteryLowThresholdFarTooHighIsAFalseAlarm) {
  // BatteryLow while 500 Wh more than a landing needs are left (the energy margin's trip at
  // 500 Wh instead of 0): in a fault-free flight of a full pack, a false alarm.
  Variant v;
  v.name = "energy_margin_500";
  v.extra_params =
      "    healthguard.battery.energy_margin.trip: 500\n"
      "    healthguard.battery.energy_margin.clear: 510\n";
  const auto [c, d] = control_and_defect(v, {TrialOverrides{}});
  EXPECT_EQ(c.false_alarms, 0) << c.detail;
  EXPECT_GT(d.false_alarms, 0) << d.detail;
}

TEST(SeededDefects, EstimatorConfidenceThresholdOffIsAFinding) {
  // Finding: with the confidence monitor disabled (trip 0), a divergence is still detected by
  // the innovation monitor, so no metric moves. The redundancy is by design; the defect is
  // invisible to the campaigns.
  Variant v;
  v.name = "confidence_off";
  v.extra_params =
      "    healthguard.estimator.confidence.trip: 0.0\n"
      "    healthguard.estimator.confidence.clear: 0.01\n";
  const auto [c, d] = control_and_defect(v, {fault("estimator", "degraded", 1.0, 100.0)});
  EXPECT_EQ(c.missed, 0) << c.detail;
  EXPECT_EQ(d.missed, 0) << d.detail;
  EXPECT_EQ(d.unsafe, c.unsafe) << d.detail;
}

TEST(SeededDefects, HealthguardDebounceZeroIsFalseAlarms) {
  Variant v;
  v.name = "debounce_zero";
  for (const char* k :
       {"battery.soc_low", "battery.soc_critical", "battery.soc_emergency", "battery.voltage",
        "battery.current", "battery.soc_deficit", "estimator.sigma", "estimator.confidence",
        "estimator.innovation", "actuator.speed_error", "actuator.asymmetry", "link.heartbeat_age",
        "altimeter.residual", "altimeter.map_residual"}) {
    v.extra_params += std::string("    healthguard.") + k + ".debounce_s: 0\n";
  }
  // Plans of 12 waypoints in 330 m: a turn every 30 m, the heading changes that make the
  // rotor commands differ for seconds (actuator.asymmetry's debounce is for those).
  TrialOverrides turns;
  turns.waypoints = 12;
  turns.mission_length_m = 330.0;
  const std::vector<TrialOverrides> nominal(3, turns);
  const auto [c, d] = control_and_defect(v, nominal);
  EXPECT_EQ(c.false_alarms, 0) << c.detail;
  EXPECT_EQ(c.unsafe, 0) << c.detail;
  EXPECT_GT(d.false_alarms, 0) << d.detail;
}

TEST(SeededDefects, LsdSlopeLimitAt30DegreesIsAFinding) {
  // Finding: the default mission's terrain offers the LSD enough ground under 10 degrees that
  // a 30-degree limit changes no landing here; nothing in these trials catches it.
  Variant v;
  v.name = "lsd_slope_30";
  v.extra_params = "    autonomy.lsd.max_slope_deg: 30\n";
  const std::vector<TrialOverrides> nominal(3);
  const auto [c, d] = control_and_defect(v, nominal);
  EXPECT_EQ(c.unsafe, 0) << c.detail;
  EXPECT_EQ(d.unsafe, 0) << d.detail;
  EXPECT_EQ(d.incorrect, 0) << d.detail;
}

}  // namespace
}  // namespace msh::scenarios
