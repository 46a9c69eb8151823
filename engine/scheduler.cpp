#include "engine/scheduler.hpp"

#include <stdexcept>

namespace msh::engine {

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
  task.whole = period.num_ns / period.den;
  task.frac = period.num_ns % period.den;
  tasks_.push_back(std::move(task));
  heap_push(Entry{start.ns(), phase, tasks_.back().seq, id, true});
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
  heap_push(Entry{t.ns(), phase, next_seq_++, slot, false});
}

void Scheduler::cancel(TaskId id) {
  tasks_.at(id).active = false;
}

bool Scheduler::step() {
  while (!queue_.empty() && !stop_requested_) {
    const Entry e = queue_.front();
    if (e.periodic) {
      Task& task = tasks_[e.index];
      if (!task.active) {
        heap_pop();
        continue;
      }
      now_ = SimTime::from_ns(e.time_ns);
      ++task.tick;
      task.offset += task.whole;
      task.rem += task.frac;
      if (task.rem >= task.period.den) {
        task.rem -= task.period.den;
        ++task.offset;
      }
      // The next tick replaces this one at the top: one sift instead of a pop and a push.
      heap_replace_top(Entry{(task.start + SimTime::from_ns(task.offset)).ns(), task.phase,
                             task.seq, e.index, true});
      task.callback(now_);
    } else {
      heap_pop();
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
  while (!stop_requested_ && !queue_.empty() && queue_.front().time_ns <= t.ns())
    step();
  if (!stop_requested_ && now_ < t) now_ = t;
}

void Scheduler::heap_push(const Entry& e) {
  queue_.push_back(e);
  std::size_t i = queue_.size() - 1;
  while (i > 0) {
    const std::size_t parent = (i - 1) / 2;
    if (!(queue_[parent] > e)) break;
    queue_[i] = queue_[parent];
    i = parent;
  }
  queue_[i] = e;
}

void Scheduler::heap_pop() {
  queue_.front() = queue_.back();
  queue_.pop_back();
  if (!queue_.empty()) sift_down(0);
}

void Scheduler::heap_replace_top(const Entry& e) {
  queue_.front() = e;
  sift_down(0);
}

void Scheduler::sift_down(std::size_t i) {
  const std::size_t n = queue_.size();
  const Entry e = queue_[i];
  for (;;) {
    std::size_t child = 2 * i + 1;
    if (child >= n) break;
    if (child + 1 < n && queue_[child] > queue_[child + 1]) ++child;
    if (!(e > queue_[child])) break;
    queue_[i] = queue_[child];
    i = child;
  }
  queue_[i] = e;
}

}  // namespace msh::engine
