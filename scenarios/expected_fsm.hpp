#pragma once
#include <map>
#include <string>
#include <vector>

namespace msh::scenarios {

/// The transition oracle's own specification of the mission FSM (scenarios/data/expected-fsm.yaml):
/// states, the final states, the priority order of events applied in the same step, and rules
/// `on` events `in` states `to` a state. Written independently of the autonomy configuration
/// the FSM runs, and read by its own reader, so that a wrong or missing row or a priority
/// inversion there shows up against it. An event no rule names is a self-transition.
class ExpectedFsm {
 public:
  /// Reads a specification file; bad input throws config::InputError (file:line:col).
  static ExpectedFsm load_file(const std::string& path);
  /// The shipped specification (scenarios/data/expected-fsm.yaml, embedded at build time).
  static const ExpectedFsm& shipped();
  /// Parses specification text; `name` is the file named in errors.
  static ExpectedFsm parse(const std::string& text, const std::string& name);

  /// The expected target of `event` in `state`: a state name (the state itself for a re-entry),
  /// or "" for a self-transition.
  [[nodiscard]] std::string target(const std::string& state, const std::string& event) const;
  [[nodiscard]] bool is_final(const std::string& state) const;
  [[nodiscard]] bool knows_state(const std::string& state) const;
  /// Rank of an event in the priority order, 0 most urgent; unlisted events rank after all
  /// listed ones (and equal among themselves: arrival order decides).
  [[nodiscard]] int rank(const std::string& event) const;
  [[nodiscard]] const std::vector<std::string>& states() const { return states_; }
  [[nodiscard]] const std::string& initial() const { return initial_; }

 private:
  std::vector<std::string> states_;
  std::vector<std::string> final_;
  std::string initial_;
  std::map<std::string, int> rank_;
  std::map<std::pair<std::string, std::string>, std::string> target_;  // (state, event) -> to
};

}  // namespace msh::scenarios
