#include "autonomy/fsm/event_queue.hpp"

namespace msh::autonomy::fsm {

EventQueue::EventQueue(const TransitionTable& table, std::size_t capacity) : table_(table) {
  pending_.reserve(capacity);
}

void EventQueue::push(QueuedEvent event) {
  event.seq = next_seq_++;
  pending_.push_back(event);
}

bool EventQueue::pop(QueuedEvent* out) {
  if (pending_.empty()) return false;
  std::size_t best = 0;
  int best_rank = table_.priority(pending_[0].event);
  for (std::size_t i = 1; i < pending_.size(); ++i) {
    const int rank = table_.priority(pending_[i].event);
    if (rank < best_rank || (rank == best_rank && pending_[i].seq < pending_[best].seq)) {
      best = i;
      best_rank = rank;
    }
  }
  *out = pending_[best];
  pending_.erase(pending_.begin() + static_cast<std::ptrdiff_t>(best));
  return true;
}

}  // namespace msh::autonomy::fsm
