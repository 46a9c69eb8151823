#include "autonomy/fsm/fsm.hpp"

#include <stdexcept>

namespace msh::autonomy::fsm {

const char* to_string(EventOutcome outcome) {
  switch (outcome) {
    case EventOutcome::kTransition:
      return "transition";
    case EventOutcome::kSelfTransition:
      return "self";
    case EventOutcome::kStale:
      return "stale";
    case EventOutcome::kIgnored:
      return "ignored";
  }
  return "?";
}

Fsm::Fsm(const TransitionTable& table, const StateRegistry& registry) : table_(table) {
  for (const StateSpec& spec : table.states())
    states_.push_back(registry.make(spec));
}

Fsm::Fsm(const TransitionTable& table, std::vector<std::unique_ptr<State>> states)
    : table_(table), states_(std::move(states)) {
  if (states_.size() != table.states().size())
    throw std::invalid_argument("Fsm: one State per table row expected");
  for (size_t i = 0; i < states_.size(); ++i)
    if (!states_[i] || states_[i]->name() != table.states()[i].name)
      throw std::invalid_argument("Fsm: state " + std::to_string(i) + " should be '" +
                                  table.states()[i].name + "'");
}

std::string_view Fsm::current_name() const {
  if (current_ == kNone) return {};
  return table_.states()[static_cast<size_t>(current_)].name;
}

bool Fsm::finished() const {
  return current_ != kNone && table_.states()[static_cast<size_t>(current_)].final && ended_;
}

void Fsm::record(const TransitionRecord& r) const {
  if (observer_ != nullptr) observer_->on_event(r);
}

void Fsm::start(TimeNs now) {
  enter(table_.initial(), kNone, now, EventOutcome::kTransition);
}

void Fsm::start_in(StateId state, TimeNs now) {
  if (state < 0 || static_cast<size_t>(state) >= states_.size())
    throw std::out_of_range("Fsm::start_in: no state " + std::to_string(state));
  enter(state, kNone, now, EventOutcome::kTransition);
}

void Fsm::enter(StateId to, EventId event, TimeNs now, EventOutcome outcome) {
  const StateId from = current_;
  if (from != kNone) {
    State& old = *states_[static_cast<size_t>(from)];
    old.halt();
    old.on_exit(now);
  }
  current_ = to;
  ++epoch_;
  status_ = StateStatus::kIdle;
  ended_ = false;
  aborted_ = false;
  State& next = *states_[static_cast<size_t>(to)];
  next.reset();
  next.on_enter(now);
  TransitionRecord r;
  r.time = now;
  r.from = from;
  r.to = to;
  r.event = event;
  if (from != kNone) r.from_name = table_.states()[static_cast<size_t>(from)].name;
  r.to_name = table_.states()[static_cast<size_t>(to)].name;
  if (event != kNone) r.event_name = table_.events()[static_cast<size_t>(event)];
  r.outcome = outcome;
  record(r);
}

EventOutcome Fsm::dispatch(EventId event, TimeNs now, std::uint64_t epoch) {
  TransitionRecord r;
  r.time = now;
  r.from = current_;
  r.to = current_;
  r.event = event;
  if (current_ != kNone) {
    r.from_name = table_.states()[static_cast<size_t>(current_)].name;
    r.to_name = r.from_name;
  }
  if (event >= 0 && static_cast<size_t>(event) < table_.events().size())
    r.event_name = table_.events()[static_cast<size_t>(event)];
  if (current_ == kNone || r.event_name.empty()) {
    r.outcome = EventOutcome::kIgnored;
    record(r);
    return r.outcome;
  }
  if (epoch != kAnyEpoch && epoch != epoch_) {
    r.outcome = EventOutcome::kStale;
    record(r);
    return r.outcome;
  }
  const StateId to = table_.next(current_, event);
  if (to == kNone) {
    r.outcome = EventOutcome::kSelfTransition;
    record(r);
    return r.outcome;
  }
  enter(to, event, now, EventOutcome::kTransition);
  return EventOutcome::kTransition;
}

TickResult Fsm::tick(TimeNs now) {
  TickResult result;
  result.status = status_;
  if (current_ == kNone || paused_ || aborted_ || ended_) return result;
  status_ = states_[static_cast<size_t>(current_)]->tick(now);
  result.status = status_;
  if (status_ == StateStatus::kSuccess || status_ == StateStatus::kFailure) {
    ended_ = true;
    result.completed = true;
  }
  return result;
}

void Fsm::abort() {
  if (current_ == kNone) return;
  states_[static_cast<size_t>(current_)]->halt();
  aborted_ = true;
}

void Fsm::reset() {
  if (current_ == kNone) return;
  states_[static_cast<size_t>(current_)]->reset();
  status_ = StateStatus::kIdle;
  ended_ = false;
  aborted_ = false;
}

}  // namespace msh::autonomy::fsm
