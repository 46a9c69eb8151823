#pragma once
// A campaign's figures, computed once from its files (CampaignData) and rendered by the report:
// every count and rate the report shows comes from here, never recomputed inside a section.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "reports/campaign_data.hpp"

namespace msh::reports {

/// Detection figures of one fault kind ("battery.degraded").
struct FaultKindMetrics {
  std::int64_t injected = 0;
  std::int64_t detected = 0;
  std::vector<double> latencies_s;  // of the detected ones that have a latency, trial order
};

struct CampaignMetrics {
  std::int64_t trials = 0;
  std::map<std::string, std::int64_t> outcomes;  // trials.csv's count per outcome name
  double sim_time_s = 0.0;                       // all trials' simulated time

  std::int64_t transitions = 0;  // trials.csv totals
  std::int64_t incorrect_transitions = 0;

  std::int64_t injections_intended = 0;   // trials with a `delivered` value
  std::int64_t injections_delivered = 0;  // ... delivered in their intended state

  std::int64_t faults = 0;  // trials with a physical fault
  std::int64_t detected = 0;
  std::int64_t false_alarms = 0;
  std::int64_t false_alarm_trials = 0;  // trials with at least one
  std::vector<double> detection_latencies_s;
  std::map<std::string, FaultKindMetrics> by_fault_kind;
  std::vector<const TrialRow*> missed_faults;  // into the CampaignData, trial order

  /// Trials of this outcome (0 if none).
  [[nodiscard]] std::int64_t count(const std::string& outcome) const;
  /// Crashes and unsafe landings.
  [[nodiscard]] std::int64_t crashes() const { return count("crash"); }
  [[nodiscard]] std::int64_t unsafe_landings() const { return count("unsafe_landing"); }
  /// Trials that errored or hung.
  [[nodiscard]] std::int64_t failed() const { return count("error") + count("hung"); }
};

/// The metrics of `data`; the result points into `data` (missed_faults), which must outlive it.
CampaignMetrics compute_metrics(const CampaignData& data);

}  // namespace msh::reports
