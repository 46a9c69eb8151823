#include "scenarios/transition_oracle.hpp"

#include <algorithm>
#include <cstdint>

namespace msh::scenarios {

TransitionOracle::TransitionOracle(const ExpectedFsm& spec, std::int64_t latency_ns)
    : spec_(spec), latency_ns_(latency_ns) {}

void TransitionOracle::finding(std::string what) {
  ++incorrect_;
  findings_.push_back(std::move(what));
}

void TransitionOracle::on_event(std::int64_t t_ns, const std::string& state,
                                const std::string& event) {
  settle_before(t_ns);
  pending_.push_back(Pending{t_ns, state, event});
}

// Events that would have left their state and saw no transition out of it within the allowed
// latency (by time t) are missed transitions; the others were self-transitions.
void TransitionOracle::settle_before(std::int64_t t_ns) {
  auto it = pending_.begin();
  while (it != pending_.end()) {
    if (t_ns != INT64_MAX && it->t_ns + latency_ns_ >= t_ns) {
      ++it;
      continue;
    }
    const std::string want = spec_.target(it->state, it->event);
    if (!want.empty()) {
      finding("missed transition: '" + it->event + "' in " + it->state +
              " at t=" + std::to_string(it->t_ns) + " ns should lead to " + want);
    }
    it = pending_.erase(it);
  }
}

bool TransitionOracle::on_transition(std::int64_t t_ns, const std::string& from,
                                     const std::string& to, const std::string& event) {
  settle_before(t_ns);
  ++transitions_;
  std::string why;
  const std::string want = spec_.target(from, event);
  if (spec_.is_final(from)) {
    why = "transition out of final state " + from;
  } else if (!spec_.knows_state(to)) {
    why = "the specification has no state " + to;
  } else if (want != to) {
    why = want.empty()
              ? "the specification has no transition for '" + event + "' in " + from +
                    " (a self-transition)"
              : "the specification says " + from + " --" + event + "--> " + want + ", took " + to;
  }
  const auto received = [&](const Pending& p) { return p.state == from && p.t_ns <= t_ns; };
  const auto used = std::find_if(pending_.begin(), pending_.end(),
                                 [&](const Pending& p) { return received(p) && p.event == event; });
  if (used == pending_.end() && why.empty()) why = "'" + event + "' was never received in " + from;
  // Priority: the most urgent received event that has a transition in `from` should win.
  if (why.empty()) {
    for (const Pending& p : pending_) {
      if (!received(p) || p.event == event || spec_.target(from, p.event).empty()) continue;
      if (spec_.rank(p.event) < spec_.rank(event)) {
        why = "priority: '" + p.event + "' (received at t=" + std::to_string(p.t_ns) +
              " ns) outranks '" + event + "' and leads to " + spec_.target(from, p.event);
        break;
      }
    }
  }
  if (used != pending_.end()) pending_.erase(used);
  // The FSM applies what is left of the step's events in the state it is now in.
  for (Pending& p : pending_) {
    if (received(p)) p.state = to;
  }
  if (!why.empty()) {
    finding("t=" + std::to_string(t_ns) + " ns " + from + " -> " + to + " on '" + event +
            "': " + why);
  }
  return why.empty();
}

void TransitionOracle::on_self_transition(std::int64_t t_ns, const std::string& state,
                                          const std::string& event) {
  const auto it = std::find_if(pending_.begin(), pending_.end(), [&](const Pending& p) {
    return p.state == state && p.event == event && p.t_ns <= t_ns;
  });
  if (it != pending_.end()) pending_.erase(it);
  const std::string want = spec_.target(state, event);
  if (!want.empty()) {
    finding("t=" + std::to_string(t_ns) + " ns '" + event + "' left the FSM in " + state +
            ": the specification says " + state + " --" + event + "--> " + want);
  }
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
