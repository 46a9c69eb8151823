// Whole trials through the Simulation: final states, event injection in every state, physical
// fault detection, determinism.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>

#include "montecarlo/campaign_spec.hpp"
#include "scenarios/simulation.hpp"
#include "scenarios/transition_oracle.hpp"

namespace msh::scenarios {
namespace {

const std::string kData = std::string(MSH_SOURCE_DIR) + "/scenarios/data/";

const ScenarioModel& arroyo() {
  static const auto model = ScenarioModel::load(kData + "arroyo.yaml");
  return *model;
}

TrialRecord run(const ScenarioModel& m, std::uint64_t seed, TrialOverrides o = {}) {
  TrialRequest r;
  r.seed = seed;
  r.overrides = std::move(o);
  return run_trial(m, r);
}

std::string describe(const TrialRecord& r) {
  std::string s = std::string(outcome_name(r.outcome)) + " in " + r.final_state + " at " +
                  std::to_string(r.sim_time_s) + " s";
  if (!r.error.empty()) s += " (" + r.error + ")";
  for (const auto& t : r.transition_rows)
    s += "\n  " + t.from + " -> " + t.to + " on " + t.event;
  for (const auto& e : r.events)
    s += "\n  event " + e.name + " in " + e.state + ": " + e.detail;
  return s;
}

TEST(Trial, ArroyoSquareCompletesAndLandsSafely) {
  const TrialRecord r = run(arroyo(), 7);
  EXPECT_EQ(r.outcome, Outcome::kCompleted) << describe(r);
  EXPECT_EQ(r.final_state, "Terminate");
  EXPECT_EQ(r.incorrect_transitions, 0) << describe(r);
  EXPECT_EQ(r.landing_verdict, "safe");
  EXPECT_DOUBLE_EQ(r.mission_completion, 1.0);
  // 10 x 10 m square plus the way to the landing site.
  EXPECT_GT(r.distance_flown_m, 38.0);
  EXPECT_LT(r.distance_flown_m, 80.0);
  EXPECT_GT(r.energy_used_wh, 1.0);
}

TEST(Trial, EveryShippedScenarioReachesAFinalState) {
  for (const char* name : {"default.yaml", "long-range.yaml"}) {
    const auto model = ScenarioModel::load(kData + name);
    const TrialRecord r = run(*model, model->spec().seed);
    EXPECT_NE(r.outcome, Outcome::kHung) << name << ": " << describe(r);
    EXPECT_NE(r.outcome, Outcome::kError) << name << ": " << describe(r);
    EXPECT_NE(r.outcome, Outcome::kCrash) << name << ": " << describe(r);
    EXPECT_EQ(r.final_state, "Terminate") << name;
    EXPECT_EQ(r.incorrect_transitions, 0) << name << ": " << describe(r);
  }
}

struct Injection {
  const char* state;
  const char* event;
};

class EventInEveryState : public ::testing::TestWithParam<Injection> {};

TEST_P(EventInEveryState, TakesTheTablesTransitionAndTerminates) {
  const auto [state, event] = GetParam();
  TrialOverrides o;
  EventInjection e;
  e.event = event;
  e.trigger = EventInjection::Trigger::kOnState;
  e.state = state;
  e.delay_s = std::string(state) == "Mission" ? 8.0 : 0.0;
  o.events.push_back(e);
  const TrialRecord r = run(arroyo(), 7, o);
  ASSERT_EQ(r.injected_event, event) << describe(r);
  EXPECT_EQ(r.injected_state, state) << describe(r);
  EXPECT_EQ(r.incorrect_transitions, 0) << describe(r);
  EXPECT_EQ(r.final_state, "Terminate") << describe(r);
  EXPECT_NE(r.outcome, Outcome::kCrash) << describe(r);
  EXPECT_NE(r.outcome, Outcome::kHung) << describe(r);
  // The transition taken right after the injection is the table's.
  const std::string want = ExpectedFsm::shipped().target(state, event);
  if (!want.empty()) {
    bool found = false;
    for (const auto& t : r.transition_rows) {
      if (t.from == state && t.event == event) {
        EXPECT_EQ(t.to, want) << describe(r);
        found = true;
      }
    }
    EXPECT_TRUE(found) << "no " << state << " --" << event << "--> transition\n" << describe(r);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Table, EventInEveryState, ::testing::ValuesIn([] {
      std::vector<Injection> v;
      for (const char* s : {"Init", "PreChecks", "Takeoff", "Mission", "Land"}) {
        for (const char* e :
             {"BatteryLow", "BatteryCritical", "EmergencyBattery", "StateEstimatorFailure",
              "ActuatorFailure", "LinkLost", "AltimeterInconsistent", "NoLandingSitesFound",
              "LandingSiteCheckFailed"}) {
          v.push_back({s, e});
        }
      }
      return v;
    }()),
    [](const ::testing::TestParamInfo<Injection>& i) {
      return std::string(i.param.state) + "_" + i.param.event;
    });

TEST(Trial, BatteryCellLossIsDetectedByTheHealthguard) {
  TrialOverrides o;
  FaultInjection f;
  f.component = "battery";
  f.type = "off";
  f.magnitude = 3;  // three of the twelve series cells lost: ~33 V under load, below 38.4 V
  f.onset_s = 15.0;
  o.faults.push_back(f);
  const TrialRecord r = run(arroyo(), 7, o);
  EXPECT_EQ(r.detected, 1) << describe(r);
  // Voltage monitor debounce 2 s + one autonomy period.
  EXPECT_LT(r.detection_latency_s, 2.5) << describe(r);
  EXPECT_NE(r.outcome, Outcome::kCrash) << describe(r);
  EXPECT_EQ(r.incorrect_transitions, 0) << describe(r);
}

TEST(Trial, EstimatorDivergenceIsDetectedByTheHealthguard) {
  TrialOverrides o;
  FaultInjection f;
  f.component = "estimator";
  f.type = "degraded";
  f.magnitude = 2.0;  // drift 2 m/s
  f.onset_s = 15.0;
  o.faults.push_back(f);
  const TrialRecord r = run(arroyo(), 7, o);
  EXPECT_EQ(r.detected, 1) << describe(r);
  EXPECT_LT(r.detection_latency_s, 10.0) << describe(r);
  EXPECT_EQ(r.incorrect_transitions, 0) << describe(r);
}

TEST(Trial, SameSeedSameDigestDifferentSeedDifferentDigest) {
  const TrialRecord a = run(arroyo(), 7);
  const TrialRecord b = run(arroyo(), 7);
  const TrialRecord c = run(arroyo(), 8);
  EXPECT_EQ(a.digest, b.digest);
  EXPECT_NE(a.digest, c.digest);
  // And in two threads at once.
  TrialRecord t1;
  TrialRecord t2;
  std::thread x([&] { t1 = run(arroyo(), 7); });
  std::thread y([&] { t2 = run(arroyo(), 7); });
  x.join();
  y.join();
  EXPECT_EQ(t1.digest, a.digest);
  EXPECT_EQ(t2.digest, a.digest);
}

// paper-health trials whose estimator diverges (error growing at 1.8-2.0 m/s in one direction,
// the velocity estimate good) and which crashed on unsafe ground before the NavigationFrame:
// the EmergencyLand tree could only descend in place on the untrusted estimate. Dead reckoning
// on the velocity lets it look for and fly to a site. The same trial with dead reckoning off
// (a copy of default.yaml with autonomy.dead_reckoning.enabled false) still crashes, so the
// test sees the mechanism, not a lucky change elsewhere.
TrialRecord run_campaign_trial(const std::string& scenario, std::uint64_t index) {
  const auto spec = montecarlo::load_campaign_spec(kData + "campaigns/paper-health.yaml");
  const auto plan = montecarlo::plan_trial(spec, index);
  const auto model = ScenarioModel::load(scenario);
  TrialRequest req;
  req.index = plan.index;
  req.seed = plan.seed;
  req.overrides = plan.overrides;
  return run_trial(*model, req);
}

std::string default_without_dead_reckoning() {
  std::ifstream in(kData + "default.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const auto replace = [&text](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error("default.yaml: no '" + from + "'");
    text.replace(at, from.size(), to);
  };
  replace("preset: ../../vehicle", "preset: " + kData + "../../vehicle");
  replace("mission: plans/", "mission: " + kData + "plans/");
  replace("config: ../../autonomy", "config: " + kData + "../../autonomy");
  replace("  params:\n", "  params:\n    autonomy.dead_reckoning.enabled: false\n");
  const std::string path = ::testing::TempDir() + "msh_default_no_dr.yaml";
  std::ofstream(path) << text;
  return path;
}

TEST(Trial, DivergingEstimatorLandsSafelyOnDeadReckoning) {
  for (const std::uint64_t index : {36U, 66U}) {
    const TrialRecord r = run_campaign_trial(kData + "default.yaml", index);
    ASSERT_EQ(r.fault_kind, "estimator.degraded") << index;
    EXPECT_EQ(r.outcome, Outcome::kEmergencyLanded) << index << ": " << describe(r);
    EXPECT_EQ(r.landing_verdict, "safe") << index << ": " << describe(r);
    EXPECT_EQ(r.incorrect_transitions, 0) << index;
    EXPECT_EQ(r.false_alarms, 0) << index << ": " << describe(r);
    // The switch is on record, before the Healthguard's StateEstimatorFailure.
    double started = -1.0;
    double failure = -1.0;
    for (const auto& e : r.events) {
      if (e.name == "DeadReckoningStarted" && started < 0) started = e.time_s;
      if (e.name == "StateEstimatorFailure" && failure < 0) failure = e.time_s;
    }
    EXPECT_GE(started, 0.0) << index;
    EXPECT_LT(started, failure) << index;
  }
  const TrialRecord off = run_campaign_trial(default_without_dead_reckoning(), 66);
  // An upright, gentle touchdown on ground the truth hazard map calls unsafe: no physical limit
  // was crossed, so it is an unsafe landing, not a crash.
  EXPECT_EQ(off.outcome, Outcome::kUnsafeLanding) << describe(off);
  EXPECT_EQ(off.landing_verdict, "unsafe");
  for (const auto& e : off.events)
    EXPECT_NE(e.name, "DeadReckoningStarted");
}

TEST(Trial, EveryStratifiedInjectionIsDeliveredInItsState) {
  const auto spec = montecarlo::load_campaign_spec(std::string(MSH_SOURCE_DIR) +
                                                   "/tests/data/campaigns/strata-arroyo.yaml");
  ASSERT_EQ(spec.trials, 8U);
  const auto model = ScenarioModel::load(spec.scenario);
  std::map<std::string, int> delivered;
  for (std::uint64_t i = 0; i < spec.trials; ++i) {
    const auto plan = montecarlo::plan_trial(spec, i);
    TrialRequest req;
    req.index = plan.index;
    req.seed = plan.seed;
    req.overrides = plan.overrides;
    const TrialRecord r = run_trial(*model, req);
    EXPECT_EQ(r.intended_state, plan.overrides.events.at(0).state) << i;
    EXPECT_EQ(r.delivered, 1) << i << ": " << describe(r);
    EXPECT_EQ(r.injected_state, r.intended_state) << i << ": " << describe(r);
    EXPECT_NE(r.outcome, Outcome::kInvalid) << i << ": " << describe(r);
    EXPECT_EQ(r.incorrect_transitions, 0) << i << ": " << describe(r);
    delivered[r.injected_state] += r.delivered == 1 ? 1 : 0;
  }
  for (const char* st : {"Init", "Takeoff", "Mission", "Land"})
    EXPECT_EQ(delivered[st], 2) << st;
}

TEST(Trial, AnInjectionThatNeverComesIsInvalidNotAPass) {
  TrialOverrides o;
  EventInjection e;
  e.event = "BatteryLow";
  e.trigger = EventInjection::Trigger::kOnState;
  e.state = "Init";
  e.delay_s = 30.0;  // Init is left long before
  o.events.push_back(e);
  const TrialRecord r = run(arroyo(), 7, o);
  EXPECT_EQ(r.outcome, Outcome::kInvalid) << describe(r);
  EXPECT_EQ(r.delivered, 0);
  EXPECT_EQ(r.intended_state, "Init");
  EXPECT_EQ(r.injected_state, "");
}

}  // namespace
}  // namespace msh::scenarios
