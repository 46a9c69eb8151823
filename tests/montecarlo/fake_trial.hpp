#pragma once
// A synthetic trial for testing the campaign machinery without the simulator: its record is a
// pure function of the plan, with a variable amount of work so that completion order differs
// between thread counts.
#include <cstdio>

#include "engine/rng.hpp"
#include "montecarlo/campaign_spec.hpp"
#include "scenarios/trial_record.hpp"

namespace msh::montecarlo::testing {

inline scenarios::TrialRecord fake_trial(const TrialPlan& plan) {
  engine::Rng rng(plan.seed);
  // Uneven work: 0..200k RNG draws.
  const auto work = rng.uniform_index(200000);
  double acc = 0.0;
  for (std::uint64_t i = 0; i < work; ++i)
    acc += rng.uniform();
  scenarios::TrialRecord r;
  r.index = plan.index;
  r.seed = plan.seed;
  r.outcome =
      rng.bernoulli(0.8) ? scenarios::Outcome::kCompleted : scenarios::Outcome::kEmergencyLanded;
  r.final_state = "Terminate";
  r.dispersed = plan.dispersed;
  if (!plan.overrides.events.empty()) {
    r.injected_event = plan.overrides.events[0].event;
    r.injected_state = plan.overrides.events[0].state;
    r.injected_time_s = 10.0 + plan.overrides.events[0].delay_s;
  }
  r.transitions = 4;
  r.distance_flown_m = acc;
  r.sim_time_s = 100.0 + static_cast<double>(plan.index);
  char digest[17];
  std::snprintf(digest, sizeof digest, "%016llx",
                static_cast<unsigned long long>(plan.seed ^ work));
  r.digest = digest;
  r.events.push_back({1.0, "fsm", "transition", "Idle", "Idle->Init, \"quoted\""});
  r.events.push_back({2.5, "healthguard", "BatteryLow", "Mission", "soc=0.2"});
  r.transition_rows.push_back({1.0, "Idle", "Init", "Success", true});
  for (int k = 0; k < 5; ++k) {
    scenarios::SeriesRow s;
    s.time_s = k;
    s.x = acc * k;
    s.state = "Mission";
    r.series.push_back(s);
  }
  return r;
}

}  // namespace msh::montecarlo::testing
