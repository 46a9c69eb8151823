#pragma once
#include <cstdint>
#include <vector>

#include "autonomy/event.hpp"
#include "autonomy/fsm/transition_table.hpp"

namespace msh::autonomy::fsm {

/// An event waiting for the FSM, by id (no strings: queueing does not allocate).
struct QueuedEvent {
  EventId event = kNone;
  EventSource source = EventSource::kInjected;
  TimeNs stamp = 0;                         // when raised [ns]
  double measurement = 0.0;                 // the value that caused it
  std::uint64_t epoch = ~std::uint64_t{0};  // state entry a BT outcome belongs to (Fsm::epoch)
  std::uint64_t seq = 0;                    // arrival order, set by push()
};

/// Pending events, taken most urgent first: lowest TransitionTable::priority rank, then
/// arrival order (so equal-rank events keep FIFO order and the result is deterministic).
class EventQueue {
 public:
  /// `table` gives the ranks; `capacity` is reserved up front (pushing more still works).
  explicit EventQueue(const TransitionTable& table, std::size_t capacity = 64);
  /// Adds an event (its seq is overwritten with the arrival number).
  void push(QueuedEvent event);
  /// Removes the most urgent event into `out`; false if empty.
  bool pop(QueuedEvent* out);
  /// Number of pending events.
  [[nodiscard]] std::size_t size() const { return pending_.size(); }
  /// True if nothing is pending.
  [[nodiscard]] bool empty() const { return pending_.empty(); }
  /// Drops everything.
  void clear() { pending_.clear(); }

 private:
  const TransitionTable& table_;
  std::vector<QueuedEvent> pending_;
  std::uint64_t next_seq_ = 0;
};

}  // namespace msh::autonomy::fsm
