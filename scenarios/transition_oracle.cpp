#include "scenarios/transition_oracle.hpp"

#include <algorithm>
#include <cstdint>

#include "scenarios/yaml_checker.hpp"

namespace msh::scenarios {

TransitionOracle::TransitionOracle(const std::string& autonomy_config, std::int64_t latency_ns)
    : latency_ns_(latency_ns) {
  const YAML::Node root = YamlChecker::load_file(autonomy_config);
  const YamlChecker yc(autonomy_config);
  const YAML::Node states = root["states"];
  if (!states || !states.IsMap()) yc.fail(root, "oracle: no 'states' map");
  for (const auto& s : states) {
    const std::string name = s.first.Scalar();
    final_[name] = s.second["final"] && s.second["final"].as<bool>();
    auto& row = table_[name];
    if (const YAML::Node tr = s.second["transitions"]) {
      for (const auto& kv : tr)
        row[kv.first.Scalar()] = kv.second.Scalar();
    }
  }
}

std::string TransitionOracle::expected(const std::string& state, const std::string& event) const {
  const auto s = table_.find(state);
  if (s == table_.end()) return "";
  const auto e = s->second.find(event);
  return e == s->second.end() ? "" : e->second;
}

bool TransitionOracle::is_final(const std::string& state) const {
  const auto it = final_.find(state);
  return it != final_.end() && it->second;
}

void TransitionOracle::on_event(std::int64_t t_ns, const std::string& state,
                                const std::string& event) {
  settle_before(t_ns);
  pending_.push_back(Pending{t_ns, state, event});
}

// Events that would have left their state and saw no transition out of it within the allowed
// latency (by time t) are missed transitions.
void TransitionOracle::settle_before(std::int64_t t_ns) {
  auto it = pending_.begin();
  while (it != pending_.end()) {
    if (t_ns != INT64_MAX && it->t_ns + latency_ns_ >= t_ns) {
      ++it;
      continue;
    }
    if (!expected(it->state, it->event).empty()) {
      ++incorrect_;
      findings_.push_back("missed transition: '" + it->event + "' in " + it->state +
                          " at t=" + std::to_string(it->t_ns) + " ns should lead to " +
                          expected(it->state, it->event));
    }
    it = pending_.erase(it);
  }
}

bool TransitionOracle::on_transition(std::int64_t t_ns, const std::string& from,
                                     const std::string& to, const std::string& event) {
  settle_before(t_ns);
  ++transitions_;
  bool ok = true;
  std::string why;
  const std::string want = expected(from, event);
  if (is_final(from)) {
    ok = false;
    why = "transition out of final state " + from;
  } else if (want != to) {
    ok = false;
    why = want.empty() ? "table has no transition for '" + event + "' in " + from
                       : "table says " + from + " --" + event + "--> " + want + ", took " + to;
  }
  const auto used = std::find_if(pending_.begin(), pending_.end(), [&](const Pending& p) {
    return p.state == from && p.event == event && p.t_ns <= t_ns;
  });
  if (used == pending_.end()) {
    if (ok) why = "'" + event + "' was never received in " + from;
    ok = false;
  }
  // A transition to another state resolves every event received in `from` up to now: the one
  // it used, and those that lost to it by priority. A re-entry (to == from) only uses its own
  // event: the others still apply to the re-entered state.
  if (to != from) {
    pending_.erase(
        std::remove_if(pending_.begin(), pending_.end(),
                       [&](const Pending& p) { return p.state == from && p.t_ns <= t_ns; }),
        pending_.end());
  } else if (used != pending_.end()) {
    pending_.erase(used);
  }
  if (!ok) {
    ++incorrect_;
    findings_.push_back("t=" + std::to_string(t_ns) + " ns " + from + " -> " + to + " on '" +
                        event + "': " + why);
  }
  return ok;
}

void TransitionOracle::on_dropped(std::int64_t t_ns, const std::string& state,
                                  const std::string& event) {
  const auto it = std::find_if(pending_.begin(), pending_.end(), [&](const Pending& p) {
    return p.state == state && p.event == event && p.t_ns <= t_ns;
  });
  if (it != pending_.end()) pending_.erase(it);
}

void TransitionOracle::finish() {
  settle_before(INT64_MAX);
}

}  // namespace msh::scenarios
