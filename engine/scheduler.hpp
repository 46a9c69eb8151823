#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/sim_time.hpp"

namespace msh::engine {

/// Drift-free period of a periodic task as an exact rational number of nanoseconds:
/// tick k of a task fires at start + floor(k * num_ns / den).
struct Period {
  std::int64_t num_ns = 0;  // numerator [ns]
  std::int64_t den = 1;     // denominator (> 0)

  /// A whole number of nanoseconds.
  static Period of(SimTime p) { return Period{p.ns(), 1}; }
  /// Exactly 1/hz seconds for an integral rate in hertz (e.g. 3 Hz is 1e9/3 ns, no drift).
  static Period hz(std::int64_t rate_hz) { return Period{1000000000, rate_hz}; }
};

/// Discrete-event scheduler over integer simulation time.
///
/// Events are executed in a total order: by time, then phase (lower first), then insertion
/// sequence. A periodic task keeps the sequence number of its registration, so tasks due at the
/// same time and phase always run in registration order. Callbacks may schedule new events
/// and request a stop; they must not be re-entered.
class Scheduler {
 public:
  using Callback = std::function<void(SimTime now)>;
  using TaskId = std::uint32_t;

  Scheduler() = default;
  Scheduler(const Scheduler&) = delete;
  Scheduler& operator=(const Scheduler&) = delete;
  Scheduler(Scheduler&&) = default;
  Scheduler& operator=(Scheduler&&) = default;
  ~Scheduler() = default;

  /// Adds a task that fires at start, start + period, ... (drift-free, see Period).
  TaskId add_periodic(std::string name, Period period, int phase, Callback callback,
                      SimTime start = SimTime());
  /// Schedules a one-shot callback at time t (>= now()).
  void schedule_at(SimTime t, int phase, Callback callback);
  /// Stops a periodic task; its pending tick is dropped.
  void cancel(TaskId id);

  /// Executes the next event. Returns false when nothing is pending or a stop was requested.
  bool step();
  /// Executes every event due at or before t, then sets now() to t (unless stopped earlier).
  void run_until(SimTime t);
  /// Asks the running loop to stop after the current event.
  void request_stop() { stop_requested_ = true; }
  /// A predicate checked after each event; when it returns true the loop stops.
  void set_stop_condition(std::function<bool()> condition) {
    stop_condition_ = std::move(condition);
  }
  [[nodiscard]] bool stopped() const { return stop_requested_; }
  [[nodiscard]] SimTime now() const { return now_; }
  [[nodiscard]] std::uint64_t executed_events() const { return executed_; }
  [[nodiscard]] std::size_t pending() const { return queue_.size(); }
  /// Name of a periodic task.
  [[nodiscard]] const std::string& task_name(TaskId id) const { return tasks_.at(id).name; }

 private:
  struct Task {
    std::string name;
    Period period;
    int phase = 0;
    Callback callback;
    SimTime start;
    std::int64_t tick = 0;
    std::uint64_t seq = 0;
    bool active = true;
    // Tick k is at start + floor(k num / den) = start + offset; stepped exactly without a
    // division: offset += whole, rem += frac, carrying one when rem reaches den.
    std::int64_t offset = 0;
    std::int64_t rem = 0;
    std::int64_t whole = 0;
    std::int64_t frac = 0;
  };
  struct Entry {
    std::int64_t time_ns = 0;
    int phase = 0;
    std::uint64_t seq = 0;
    std::uint32_t index = 0;  // task index, or one-shot slot
    bool periodic = false;
    bool operator>(const Entry& o) const {
      if (time_ns != o.time_ns) return time_ns > o.time_ns;
      if (phase != o.phase) return phase > o.phase;
      return seq > o.seq;
    }
  };
  // A binary min-heap of entries (std::priority_queue has no replace-the-top).
  void heap_push(const Entry& e);
  void heap_pop();
  void heap_replace_top(const Entry& e);
  void sift_down(std::size_t i);

  std::vector<Task> tasks_;
  std::vector<Callback> one_shots_;
  std::vector<std::uint32_t> free_slots_;
  std::vector<Entry> queue_;  // heap: queue_[0] is the next event
  std::function<bool()> stop_condition_;
  SimTime now_;
  std::uint64_t next_seq_ = 0;
  std::uint64_t executed_ = 0;
  bool stop_requested_ = false;
};

}  // namespace msh::engine
