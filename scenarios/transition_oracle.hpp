#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "scenarios/expected_fsm.hpp"

namespace msh::scenarios {

/// A second opinion on every FSM transition a trial took.
///
/// It judges against an ExpectedFsm (by default the shipped scenarios/data/expected-fsm.yaml),
/// never against the autonomy configuration the FSM runs. It is fed the events the Coordinator
/// received and the transitions the FSM took. A transition is correct when
///   - the specification maps (from, event) to `to`, and that event was received in `from`;
///   - no event received in `from` by then, with a transition of its own, outranks it in the
///     specification's priority order (events of one step are applied most urgent first).
/// An event received in a state whose specification leaves the state, with no transition out
/// within the allowed latency, is a missed transition (also incorrect). Events left in the
/// queue when a transition leaves the state are applied in the new state, as the FSM does.
class TransitionOracle {
 public:
  /// An event must cause its transition within `latency_ns` (the Coordinator dispatches at its
  /// tick rate).
  TransitionOracle(const ExpectedFsm& spec, std::int64_t latency_ns);

  /// The Coordinator received `event` while the FSM was in `state`.
  void on_event(std::int64_t t_ns, const std::string& state, const std::string& event);
  /// The FSM went from `from` to `to` on `event`; returns whether that was correct.
  bool on_transition(std::int64_t t_ns, const std::string& from, const std::string& to,
                     const std::string& event);
  /// The FSM applied `event` in `state` and stayed (no exit, no entry); wrong when the
  /// specification has a transition for it there.
  void on_self_transition(std::int64_t t_ns, const std::string& state, const std::string& event);
  /// The FSM dropped `event` as stale (a BT outcome of an instance of `state` already left):
  /// it causes no transition. Only BT outcomes can be stale.
  void on_dropped(std::int64_t t_ns, const std::string& state, const std::string& event);
  /// Closes the books at the end of the trial (missed transitions are counted here too).
  void finish();

  [[nodiscard]] int transitions() const { return transitions_; }
  [[nodiscard]] int incorrect() const { return incorrect_; }
  /// Human-readable findings, one per incorrect or missed transition.
  [[nodiscard]] const std::vector<std::string>& findings() const { return findings_; }
  [[nodiscard]] const ExpectedFsm& spec() const { return spec_; }

 private:
  struct Pending {
    std::int64_t t_ns = 0;
    std::string state;
    std::string event;
  };
  void settle_before(std::int64_t t_ns);
  void finding(std::string what);

  const ExpectedFsm& spec_;
  std::vector<Pending> pending_;  // received, not yet matched to a transition
  std::vector<std::string> findings_;
  std::int64_t latency_ns_ = 0;
  int transitions_ = 0;
  int incorrect_ = 0;
};

}  // namespace msh::scenarios
