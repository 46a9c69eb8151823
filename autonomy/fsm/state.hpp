#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "autonomy/connector.hpp"
#include "autonomy/fsm/transition_table.hpp"

namespace msh::autonomy::fsm {

/// What a state's behaviour reported on its last tick (a BT root's status, seen by the FSM).
enum class StateStatus : std::uint8_t { kIdle, kRunning, kSuccess, kFailure };

/// Name of a StateStatus ("Idle", "Running", "Success", "Failure").
const char* to_string(StateStatus status);

/// A mission phase. The FSM calls on_enter when the state becomes current, tick at the BT
/// rate while it is current and its behaviour has not finished, and on_exit when it leaves.
/// halt() aborts the running behaviour (running nodes are halted); reset() returns it to its
/// not-started condition so the next tick starts it afresh.
///
/// Not copyable or movable (states are owned by the FSM through unique_ptr).
class State {
 public:
  /// `name` is the state's name in the transition table.
  explicit State(std::string name) : name_(std::move(name)) {}
  State(const State&) = delete;
  State& operator=(const State&) = delete;
  State(State&&) = delete;
  State& operator=(State&&) = delete;
  virtual ~State() = default;

  /// The state's name.
  [[nodiscard]] const std::string& name() const { return name_; }
  /// Called when the state becomes current (after the previous one's on_exit).
  virtual void on_enter(TimeNs now) { (void)now; }
  /// Called when the state stops being current.
  virtual void on_exit(TimeNs now) { (void)now; }
  /// Runs one step of the state's behaviour; kSuccess/kFailure end it.
  virtual StateStatus tick(TimeNs now) = 0;
  /// Aborts the running behaviour (halts running nodes).
  virtual void halt() {}
  /// Halts and returns the behaviour to its initial condition.
  virtual void reset() { halt(); }

 private:
  std::string name_;
};

/// A state whose behaviour is a fixed script of statuses (tests, and states with no BT).
class ScriptedState : public State {
 public:
  /// Returns `script[i]` on the i-th tick after entry, then the last element forever.
  ScriptedState(std::string name, std::vector<StateStatus> script)
      : State(std::move(name)), script_(std::move(script)) {}
  void on_enter(TimeNs now) override;
  StateStatus tick(TimeNs now) override;
  void reset() override { ticks_ = 0; }
  /// Number of on_enter calls so far.
  [[nodiscard]] int entries() const { return entries_; }
  /// Ticks since the last entry.
  [[nodiscard]] int ticks() const { return ticks_; }

 private:
  std::vector<StateStatus> script_;
  int ticks_ = 0;
  int entries_ = 0;
};

/// Creates State objects by type name (a state's `type:` in the table, else its name), with a
/// fallback for unregistered names. Registration happens in one place (the Coordinator).
class StateRegistry {
 public:
  /// Makes the State for one spec of the table.
  using Factory = std::function<std::unique_ptr<State>(const StateSpec& spec)>;

  /// Registers (or replaces: the substitution hook for tests) the factory of `type`.
  void add(const std::string& type, Factory factory);
  /// Factory used for types nobody registered (e.g. "every state runs its BT").
  void set_default(Factory factory) { default_ = std::move(factory); }
  /// True if `type` has its own factory.
  [[nodiscard]] bool has(const std::string& type) const { return factories_.count(type) > 0; }
  /// Builds the state for `spec`; throws std::runtime_error if there is no factory.
  [[nodiscard]] std::unique_ptr<State> make(const StateSpec& spec) const;

 private:
  std::map<std::string, Factory> factories_;
  Factory default_;
};

}  // namespace msh::autonomy::fsm
