#include "engine/sim_time.hpp"

#include <gtest/gtest.h>

namespace msh::engine {
namespace {

TEST(SimTime, ConstructorsAreExactIntegers) {
  EXPECT_EQ(SimTime::from_ms(3).ns(), 3000000);
  EXPECT_EQ(SimTime::from_us(7).ns(), 7000);
  EXPECT_EQ(SimTime::from_whole_seconds(2).ns(), 2000000000);
  EXPECT_EQ(SimTime().ns(), 0);
}

TEST(SimTime, FromSecondsRoundsToNearestNanosecond) {
  EXPECT_EQ(SimTime::from_seconds(0.1).ns(), 100000000);
  EXPECT_EQ(SimTime::from_seconds(1.0000000004).ns(), 1000000000);
  EXPECT_EQ(SimTime::from_seconds(1.0000000006).ns(), 1000000001);
  EXPECT_EQ(SimTime::from_seconds(-0.5).ns(), -500000000);
  EXPECT_THROW(SimTime::from_seconds(1e300), std::out_of_range);
  EXPECT_THROW(SimTime::from_seconds(std::nan("")), std::out_of_range);
}

TEST(SimTime, PeriodFromHz) {
  EXPECT_EQ(SimTime::period_from_hz(400.0).ns(), 2500000);
  EXPECT_EQ(SimTime::period_from_hz(3.0).ns(), 333333333);
  EXPECT_THROW(SimTime::period_from_hz(0.0), std::invalid_argument);
  EXPECT_THROW(SimTime::period_from_hz(-1.0), std::invalid_argument);
}

TEST(SimTime, ArithmeticAndOrder) {
  const SimTime a = SimTime::from_ms(5);
  const SimTime b = SimTime::from_ms(2);
  EXPECT_EQ((a - b).ns(), 3000000);
  EXPECT_EQ((a + b).ns(), 7000000);
  EXPECT_EQ((b * 4).ns(), 8000000);
  EXPECT_LT(b, a);
  SimTime c = a;
  c += b;
  c -= SimTime::from_ms(1);
  EXPECT_EQ(c, SimTime::from_ms(6));
  EXPECT_DOUBLE_EQ(SimTime::from_ms(1500).seconds(), 1.5);
}

}  // namespace
}  // namespace msh::engine
