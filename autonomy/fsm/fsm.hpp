#pragma once
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "autonomy/connector.hpp"
#include "autonomy/fsm/state.hpp"
#include "autonomy/fsm/transition_table.hpp"

namespace msh::autonomy::fsm {

/// What the FSM did with one event.
enum class EventOutcome : std::uint8_t {
  kTransition,      // the table has an entry: left `from`, entered `to` (to may equal from:
                    // an explicit re-entry, which restarts the state's BT)
  kSelfTransition,  // no entry in this state: stay, keep running (logged)
  kStale,           // a BT outcome of a state that is no longer current: dropped
  kIgnored,         // the FSM is not started, or the event is unknown
};

/// Name of an EventOutcome.
const char* to_string(EventOutcome outcome);

/// One handled event, for the trace (names point into the TransitionTable: valid as long as it).
struct TransitionRecord {
  TimeNs time = 0;  // [ns], Connector clock
  StateId from = kNone;
  StateId to = kNone;
  EventId event = kNone;
  std::string_view from_name;
  std::string_view to_name;
  std::string_view event_name;
  EventOutcome outcome = EventOutcome::kIgnored;
};

/// Receives every handled event (transitions and self-transitions) and state status changes.
/// Default implementations do nothing. Not copyable.
class FsmObserver {
 public:
  FsmObserver() = default;
  FsmObserver(const FsmObserver&) = delete;
  FsmObserver& operator=(const FsmObserver&) = delete;
  FsmObserver(FsmObserver&&) = delete;
  FsmObserver& operator=(FsmObserver&&) = delete;
  virtual ~FsmObserver() = default;
  /// Called for every event the FSM handled (see EventOutcome).
  virtual void on_event(const TransitionRecord& record) { (void)record; }
};

/// Result of one Fsm::tick.
struct TickResult {
  StateStatus status = StateStatus::kIdle;  // of the current state after this tick
  bool completed = false;                   // the state's behaviour ended on this tick
};

/// The mission state machine: one State per row of the TransitionTable, the current one's
/// behaviour ticked by tick(), events applied by dispatch().
///
/// Entering a state calls its reset() and on_enter(); leaving calls halt() and on_exit(). A
/// state whose behaviour has ended (Success/Failure) is not ticked again until it is
/// re-entered or reset. The FSM is finished when the current state is final and its behaviour
/// has ended. Not copyable.
class Fsm {
 public:
  /// Builds one State per table row through `registry`. The table must outlive the FSM.
  Fsm(const TransitionTable& table, const StateRegistry& registry);
  /// Uses the given states, which must match the table's rows by index and name.
  Fsm(const TransitionTable& table, std::vector<std::unique_ptr<State>> states);
  Fsm(const Fsm&) = delete;
  Fsm& operator=(const Fsm&) = delete;
  Fsm(Fsm&&) = delete;
  Fsm& operator=(Fsm&&) = delete;
  ~Fsm() = default;

  /// Enters the initial state (recorded as a transition from kNone with no event).
  void start(TimeNs now);
  /// Enters `state` directly (tests, and resuming a recorded trial); recorded like start().
  void start_in(StateId state, TimeNs now);
  /// Applies `event` in the current state. `epoch` (see epoch()) marks a BT outcome event
  /// with the state entry that produced it; pass kAnyEpoch for external events.
  EventOutcome dispatch(EventId event, TimeNs now, std::uint64_t epoch = kAnyEpoch);
  /// Ticks the current state's behaviour unless paused, aborted or already ended.
  TickResult tick(TimeNs now);

  /// Stops ticking the current behaviour; it keeps its state (running nodes are not halted).
  void pause() { paused_ = true; }
  /// Resumes ticking after pause() or abort().
  void resume() { paused_ = false; }
  /// Halts the current behaviour; it is not ticked again until reset() or a transition.
  void abort();
  /// Halts and resets the current behaviour so that the next tick starts it afresh.
  void reset();

  /// Current state (kNone before start()).
  [[nodiscard]] StateId current() const { return current_; }
  /// Current state's name ("" before start()).
  [[nodiscard]] std::string_view current_name() const;
  /// Status of the current state's behaviour as of its last tick.
  [[nodiscard]] StateStatus status() const { return status_; }
  /// Counts state entries; identifies "this visit" of the current state.
  [[nodiscard]] std::uint64_t epoch() const { return epoch_; }
  /// True once the current state is final and its behaviour has ended.
  [[nodiscard]] bool finished() const;
  /// True while paused.
  [[nodiscard]] bool paused() const { return paused_; }
  /// True after abort() until reset() or a transition.
  [[nodiscard]] bool aborted() const { return aborted_; }
  /// The table.
  [[nodiscard]] const TransitionTable& table() const { return table_; }
  /// The State object of row `id`.
  [[nodiscard]] State& state(StateId id) { return *states_.at(static_cast<size_t>(id)); }
  /// Receives every handled event; nullptr to stop. Not owned.
  void set_observer(FsmObserver* observer) { observer_ = observer; }

  /// Epoch value that matches any state entry (external events).
  static constexpr std::uint64_t kAnyEpoch = ~std::uint64_t{0};

 private:
  void enter(StateId to, EventId event, TimeNs now, EventOutcome outcome);
  void record(const TransitionRecord& r) const;

  const TransitionTable& table_;
  std::vector<std::unique_ptr<State>> states_;
  FsmObserver* observer_ = nullptr;
  StateId current_ = kNone;
  StateStatus status_ = StateStatus::kIdle;
  std::uint64_t epoch_ = 0;
  bool paused_ = false;
  bool aborted_ = false;
  bool ended_ = false;  // current behaviour returned Success/Failure
};

}  // namespace msh::autonomy::fsm
