#include "reports/campaign_metrics.hpp"

namespace msh::reports {

std::int64_t CampaignMetrics::count(const std::string& outcome) const {
  const auto it = outcomes.find(outcome);
  return it == outcomes.end() ? 0 : it->second;
}

CampaignMetrics compute_metrics(const CampaignData& data) {
  CampaignMetrics m;
  m.trials = static_cast<std::int64_t>(data.trials.size());
  for (const TrialRow& t : data.trials) {
    ++m.outcomes[t.outcome];
    m.sim_time_s += t.sim_time_s.value_or(0.0);
    m.transitions += t.transitions.value_or(0);
    m.incorrect_transitions += t.incorrect_transitions.value_or(0);
    if (t.delivered) {
      ++m.injections_intended;
      m.injections_delivered += *t.delivered == 1 ? 1 : 0;
    }
    const std::int64_t fa = t.false_alarms.value_or(0);
    m.false_alarms += fa;
    if (fa > 0) ++m.false_alarm_trials;
    // A fault that never became active (refused mission, onset after the end) has no verdict.
    if (t.fault_kind.empty() || !t.detected) continue;
    ++m.faults;
    FaultKindMetrics& k = m.by_fault_kind[t.fault_kind];
    ++k.injected;
    if (t.detected.value_or(0) == 1) {
      ++m.detected;
      ++k.detected;
      if (t.detection_latency_s) {
        m.detection_latencies_s.push_back(*t.detection_latency_s);
        k.latencies_s.push_back(*t.detection_latency_s);
      }
    } else {
      m.missed_faults.push_back(&t);
    }
  }
  return m;
}

}  // namespace msh::reports
