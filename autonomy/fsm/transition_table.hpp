#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>
#include "config/input_error.hpp"

namespace msh::config {
class Node;
}

namespace msh::autonomy::fsm {

/// A place in a configuration file, 1-based (0 = unknown).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  /// "file:line:col" (or just "file" when the position is unknown).
  [[nodiscard]] std::string str() const;
};

/// Index of a state or an event inside a TransitionTable.
using StateId = int;
using EventId = int;
inline constexpr int kNone = -1;

/// One row of the table: in `from`, event `event` leads to `to`.
struct Transition {
  EventId event = kNone;
  StateId to = kNone;
  SourceLocation where;  // of the entry in the YAML
};

/// A state as the table declares it.
struct StateSpec {
  std::string name;
  bool initial = false;
  bool final = false;
  std::string tree_file;  // the state's BT XML, as an absolute path ("" = none declared)
  std::string tree_id;    // BehaviorTree ID to run ("" = the file's main_tree_to_execute)
  std::string type;       // registered State class; "" = the state's name
  std::vector<Transition> transitions;  // in file order
  SourceLocation where;
};

/// The FSM's transition table, loaded from the autonomy configuration YAML:
///
/// ```yaml
/// parameters: params.yaml           # optional, relative to this file
/// events: [MyEvent]                 # optional: events beyond autonomy/event.hpp
/// priorities: [EmergencyBattery, BatteryCritical, ...]   # highest first
/// states:
///   Idle: {initial: true, tree: trees/idle.xml, transitions: {Success: Init, Failure: Terminate}}
///   Terminate: {final: true, tree: trees/terminate.xml}
/// ```
///
/// Loading checks syntax and local consistency only (types, unknown keys, duplicate keys,
/// exactly one initial state, transition targets that exist); graph properties are the
/// Verifier's job, so that a broken table can still be loaded and reported on.
class TransitionTable {
 public:
  /// Loads `path`; bad input throws config::InputError naming file:line:col.
  static TransitionTable load_file(const std::string& path);
  /// Parses YAML text; `file` names it in errors, `base_dir` resolves relative paths.
  static TransitionTable parse(const std::string& text, const std::string& file,
                               const std::string& base_dir);

  /// States in file order.
  [[nodiscard]] const std::vector<StateSpec>& states() const { return states_; }
  /// Event names: the built-in ones, then those the file declares; EventId indexes this.
  [[nodiscard]] const std::vector<std::string>& events() const { return events_; }
  /// Index of the state called `name`, or kNone.
  [[nodiscard]] StateId state_id(std::string_view name) const;
  /// Index of the event called `name`, or kNone if it is not known.
  [[nodiscard]] EventId event_id(std::string_view name) const;
  /// The initial state.
  [[nodiscard]] StateId initial() const { return initial_; }
  /// Target of `event` in `state`, or kNone (no entry: a self-transition).
  [[nodiscard]] StateId next(StateId state, EventId event) const;
  /// Priority rank of an event: 0 is the most urgent; events not listed rank after all listed
  /// ones (they keep arrival order among themselves).
  [[nodiscard]] int priority(EventId event) const;
  /// The priority list as written (highest first).
  [[nodiscard]] const std::vector<EventId>& priority_order() const { return priority_order_; }
  /// Events named in the file that are not known (kept so the Verifier can report them).
  struct UnknownEventUse {
    std::string name;
    std::string state;  // "" for the priorities list
    SourceLocation where;
  };
  /// See UnknownEventUse.
  [[nodiscard]] const std::vector<UnknownEventUse>& unknown_events() const {
    return unknown_events_;
  }
  /// The parameters file the configuration names (absolute; "" if none).
  [[nodiscard]] const std::string& parameters_file() const { return parameters_file_; }
  /// The configuration file itself.
  [[nodiscard]] const std::string& file() const { return file_; }

  /// The event names autonomy/event.hpp defines.
  static const std::vector<std::string>& builtin_events();

 private:
  void read_events(const config::Node& list);
  std::vector<config::Node> read_states(const config::Node& states, const std::string& base_dir);
  void read_transitions(StateSpec* s, const config::Node& map);
  void read_priorities(const config::Node& list);

  std::string file_;
  std::string parameters_file_;
  std::vector<StateSpec> states_;
  std::vector<std::string> events_;
  std::vector<EventId> priority_order_;
  std::vector<int> rank_;                   // by EventId
  std::vector<std::vector<StateId>> next_;  // [state][event] -> target or kNone
  std::vector<UnknownEventUse> unknown_events_;
  StateId initial_ = kNone;
};

}  // namespace msh::autonomy::fsm
