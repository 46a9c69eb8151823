#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace msh::scenarios {

/// Independent check of every FSM transition a trial took.
///
/// It reads the transition table from the autonomy config itself (its own small reader, not the
/// FSM's code), and is fed the events the Coordinator received and the transitions the FSM
/// took. A transition is correct when the table maps (from, event) to `to` and that event was
/// received while in `from`, no earlier than the transition and not already used. An event
/// received in a state whose table entry leaves the state, with no transition out of that state
/// within the allowed latency, is a missed transition (also incorrect).
class TransitionOracle {
 public:
  /// Reads `states.<S>.transitions` and `final` from the autonomy config YAML. An event must
  /// cause its transition within `latency_ns` (the Coordinator dispatches at its tick rate).
  TransitionOracle(const std::string& autonomy_config, std::int64_t latency_ns);

  /// The Coordinator received `event` while the FSM was in `state`.
  void on_event(std::int64_t t_ns, const std::string& state, const std::string& event);
  /// The FSM went from `from` to `to` on `event`; returns whether that was correct.
  bool on_transition(std::int64_t t_ns, const std::string& from, const std::string& to,
                     const std::string& event);
  /// The FSM dropped `event` as stale (a BT outcome of an instance of `state` already left):
  /// it causes no transition. Only BT outcomes can be stale.
  void on_dropped(std::int64_t t_ns, const std::string& state, const std::string& event);
  /// Closes the books at the end of the trial (missed transitions are counted here too).
  void finish();

  [[nodiscard]] int transitions() const { return transitions_; }
  [[nodiscard]] int incorrect() const { return incorrect_; }
  /// Human-readable findings, one per incorrect or missed transition.
  [[nodiscard]] const std::vector<std::string>& findings() const { return findings_; }
  /// The table's target for (state, event), or "" when the table has none.
  [[nodiscard]] std::string expected(const std::string& state, const std::string& event) const;
  [[nodiscard]] bool is_final(const std::string& state) const;

 private:
  struct Pending {
    std::int64_t t_ns = 0;
    std::string state;
    std::string event;
  };
  void settle_before(std::int64_t t_ns);

  std::map<std::string, std::map<std::string, std::string>> table_;
  std::map<std::string, bool> final_;
  std::vector<Pending> pending_;  // received, not yet matched to a transition
  std::vector<std::string> findings_;
  std::int64_t latency_ns_ = 0;
  int transitions_ = 0;
  int incorrect_ = 0;
};

}  // namespace msh::scenarios
