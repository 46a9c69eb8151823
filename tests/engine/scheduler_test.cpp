#include "engine/scheduler.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace msh::engine {
namespace {

TEST(Scheduler, OrdersByTimeThenPhaseThenInsertion) {
  Scheduler s;
  std::vector<std::string> order;
  auto log = [&](std::string tag) { return [&order, tag](SimTime) { order.push_back(tag); }; };
  s.schedule_at(SimTime::from_ms(2), 0, log("t2p0"));
  s.schedule_at(SimTime::from_ms(1), 5, log("t1p5-a"));
  s.schedule_at(SimTime::from_ms(1), 1, log("t1p1"));
  s.schedule_at(SimTime::from_ms(1), 5, log("t1p5-b"));
  s.schedule_at(SimTime::from_ms(1), -1, log("t1p-1"));
  s.run_until(SimTime::from_ms(10));
  EXPECT_EQ(order, (std::vector<std::string>{"t1p-1", "t1p1", "t1p5-a", "t1p5-b", "t2p0"}));
  EXPECT_EQ(s.now(), SimTime::from_ms(10));
}

TEST(Scheduler, PeriodicTasksAtSameTimeRunInPhaseThenRegistrationOrder) {
  Scheduler s;
  std::vector<std::string> order;
  s.add_periodic("b", Period::of(SimTime::from_ms(3)), 0,
                 [&](SimTime t) { order.push_back("b" + std::to_string(t.ns() / 1000000)); });
  s.add_periodic("a", Period::of(SimTime::from_ms(2)), 0,
                 [&](SimTime t) { order.push_back("a" + std::to_string(t.ns() / 1000000)); });
  s.add_periodic("c", Period::of(SimTime::from_ms(6)), -1,
                 [&](SimTime t) { order.push_back("c" + std::to_string(t.ns() / 1000000)); });
  s.run_until(SimTime::from_ms(6));
  EXPECT_EQ(order,
            (std::vector<std::string>{"c0", "b0", "a0", "a2", "b3", "a4", "c6", "b6", "a6"}));
}

TEST(Scheduler, CoprimePeriodsInterleaveExactly) {
  Scheduler s;
  std::vector<std::int64_t> times_a;
  std::vector<std::int64_t> times_b;
  s.add_periodic("a", Period{7, 1}, 0, [&](SimTime t) { times_a.push_back(t.ns()); });
  s.add_periodic("b", Period{11, 1}, 0, [&](SimTime t) { times_b.push_back(t.ns()); });
  std::int64_t last = -1;
  s.set_stop_condition([&] {
    const std::int64_t now = s.now().ns();
    EXPECT_GE(now, last);
    last = now;
    return false;
  });
  s.run_until(SimTime::from_ns(77 * 10));
  ASSERT_EQ(times_a.size(), 111U);
  ASSERT_EQ(times_b.size(), 71U);
  for (std::size_t k = 0; k < times_a.size(); ++k)
    EXPECT_EQ(times_a[k], 7 * static_cast<int>(k));
  for (std::size_t k = 0; k < times_b.size(); ++k)
    EXPECT_EQ(times_b[k], 11 * static_cast<int>(k));
}

TEST(Scheduler, NonDivisibleRateHasNoDriftAfterTenMillionTicks) {
  Scheduler s;
  std::int64_t ticks = 0;
  SimTime last;
  s.add_periodic("3Hz", Period::hz(3), 0, [&](SimTime t) {
    ++ticks;
    last = t;
  });
  constexpr std::int64_t kTicks = 10000000;
  // Tick k is at floor(k * 1e9 / 3) ns exactly: no accumulated rounding error.
  const std::int64_t last_tick = kTicks - 1;
  const auto expected = static_cast<std::int64_t>(static_cast<Int128>(last_tick) * 1000000000 / 3);
  s.run_until(SimTime::from_ns(expected));
  EXPECT_EQ(ticks, kTicks);
  EXPECT_EQ(last.ns(), expected);
  // A naive 333333333 ns period would be 3.33 ms early by now.
  EXPECT_NE(last.ns(), last_tick * 333333333);
}

// Every tick (not only the last) is at start + floor(k num / den): the scheduler steps the
// offset with a carry instead of dividing, which must never be off by one.
TEST(Scheduler, EveryTickOfARationalPeriodIsExact) {
  for (const Period p : {Period{1000000007, 13}, Period{999, 1000}, Period::hz(7)}) {
    Scheduler s;
    const SimTime start = SimTime::from_ns(12345);
    std::vector<std::int64_t> times;
    s.add_periodic(
        "p", p, 0, [&](SimTime t) { times.push_back(t.ns()); }, start);
    s.run_until(SimTime::from_ns(12345 + 100000 * p.num_ns / p.den));
    ASSERT_GE(times.size(), 100000U);
    for (std::size_t k = 0; k < times.size(); ++k) {
      const auto off = static_cast<std::int64_t>(static_cast<Int128>(k) * p.num_ns / p.den);
      ASSERT_EQ(times[k], 12345 + off) << p.num_ns << "/" << p.den << " tick " << k;
    }
  }
}

TEST(Scheduler, OneShotsScheduledFromCallbacksAndStop) {
  Scheduler s;
  std::vector<std::int64_t> fired;
  s.schedule_at(SimTime::from_ms(1), 0, [&](SimTime t) {
    fired.push_back(t.ns());
    s.schedule_at(t, 1, [&](SimTime t2) { fired.push_back(t2.ns() + 1); });
    s.schedule_at(t + SimTime::from_ms(1), 0, [&](SimTime t3) {
      fired.push_back(t3.ns());
      s.request_stop();
    });
    s.schedule_at(t + SimTime::from_ms(5), 0, [&](SimTime t4) { fired.push_back(t4.ns()); });
  });
  s.run_until(SimTime::from_ms(100));
  EXPECT_EQ(fired, (std::vector<std::int64_t>{1000000, 1000001, 2000000}));
  EXPECT_TRUE(s.stopped());
  EXPECT_EQ(s.now(), SimTime::from_ms(2));
  EXPECT_FALSE(s.step());
  EXPECT_THROW(s.schedule_at(SimTime::from_ms(1), 0, [](SimTime) {}), std::invalid_argument);
}

TEST(Scheduler, StopConditionAndCancel) {
  Scheduler s;
  int a = 0;
  int b = 0;
  auto ta = s.add_periodic("a", Period::hz(100), 0, [&](SimTime) { ++a; });
  s.add_periodic("b", Period::hz(10), 0, [&](SimTime) { ++b; });
  s.set_stop_condition([&] { return b == 5; });
  s.run_until(SimTime::from_whole_seconds(10));
  EXPECT_EQ(b, 5);
  EXPECT_EQ(s.now(), SimTime::from_ms(400));
  EXPECT_EQ(a, 41);
  EXPECT_EQ(s.task_name(ta), "a");
  Scheduler s2;
  int c = 0;
  auto tc = s2.add_periodic("c", Period::hz(10), 0, [&](SimTime) { ++c; });
  s2.run_until(SimTime::from_ms(150));
  s2.cancel(tc);
  s2.run_until(SimTime::from_whole_seconds(1));
  EXPECT_EQ(c, 2);
  EXPECT_THROW(s2.add_periodic("bad", Period{0, 1}, 0, [](SimTime) {}), std::invalid_argument);
}

}  // namespace
}  // namespace msh::engine
