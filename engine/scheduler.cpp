#include "engine/scheduler.hpp"

#include <stdexcept>

namespace msh::engine {

SimTime Scheduler::tick_time(const Task& task, std::int64_t k) {
  const Int128 offset = static_cast<Int128>(k) * task.period.num_ns / task.period.den;
  return task.start + SimTime::from_ns(static_cast<std::int64_t>(offset));
}

Scheduler::TaskId Scheduler::add_periodic(std::string name, Period period, int phase,
                                          Callback callback, SimTime start) {
  if (period.num_ns <= 0 || period.den <= 0) {
    throw std::invalid_argument("Scheduler::add_periodic: period of '" + name +
                                "' must be positive");
  }
  if (start < now_) throw std::invalid_argument("Scheduler::add_periodic: start in the past");
  const auto id = static_cast<TaskId>(tasks_.size());
  Task task;
  task.name = std::move(name);
  task.period = period;
  task.phase = phase;
  task.callback = std::move(callback);
  task.start = start;
  task.seq = next_seq_++;
  tasks_.push_back(std::move(task));
  queue_.push(Entry{start.ns(), phase, tasks_.back().seq, id, true});
  return id;
}

void Scheduler::schedule_at(SimTime t, int phase, Callback callback) {
  if (t < now_) throw std::invalid_argument("Scheduler::schedule_at: time in the past");
  std::uint32_t slot = 0;
  if (!free_slots_.empty()) {
    slot = free_slots_.back();
    free_slots_.pop_back();
    one_shots_[slot] = std::move(callback);
  } else {
    slot = static_cast<std::uint32_t>(one_shots_.size());
    one_shots_.push_back(std::move(callback));
  }
  queue_.push(Entry{t.ns(), phase, next_seq_++, slot, false});
}

void Scheduler::cancel(TaskId id) { tasks_.at(id).active = false; }

bool Scheduler::step() {
  while (!queue_.empty() && !stop_requested_) {
    const Entry e = queue_.top();
    queue_.pop();
    if (e.periodic) {
      Task& task = tasks_[e.index];
      if (!task.active) continue;
      now_ = SimTime::from_ns(e.time_ns);
      ++task.tick;
      queue_.push(Entry{tick_time(task, task.tick).ns(), task.phase, task.seq, e.index, true});
      task.callback(now_);
    } else {
      now_ = SimTime::from_ns(e.time_ns);
      Callback cb = std::move(one_shots_[e.index]);
      one_shots_[e.index] = nullptr;
      free_slots_.push_back(e.index);
      cb(now_);
    }
    ++executed_;
    if (stop_condition_ && stop_condition_()) stop_requested_ = true;
    return true;
  }
  return false;
}

void Scheduler::run_until(SimTime t) {
  while (!stop_requested_ && !queue_.empty() && queue_.top().time_ns <= t.ns()) step();
  if (!stop_requested_ && now_ < t) now_ = t;
}

}  // namespace msh::engine
