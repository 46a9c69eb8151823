#include "engine/trace.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace msh::engine {
namespace {

TEST(Fnv1a64, PublishedTestVectors) {
  // From the FNV reference test suite (http://www.isthe.com/chongo/tech/comp/fnv/).
  Fnv1a64 empty;
  EXPECT_EQ(empty.value(), 0xcbf29ce484222325ULL);
  Fnv1a64 a;
  a.bytes("a", 1);
  EXPECT_EQ(a.value(), 0xaf63dc4c8601ec8cULL);
  Fnv1a64 foobar;
  foobar.bytes("foobar", 6);
  EXPECT_EQ(foobar.value(), 0x85944171f73967e8ULL);
}

Trace make_trace(bool keep) {
  Trace t(keep);
  t.event(SimTime::from_ms(1), "fsm", "transition", "Idle->Init");
  t.sample(SimTime::from_ms(2), "vehicle", "z", 10.25);
  t.event(SimTime::from_ms(3), "hg", "BatteryLow", "soc=0.2");
  return t;
}

TEST(Trace, DigestIsStableAndIndependentOfRecordKeeping) {
  const Trace a = make_trace(false);
  const Trace b = make_trace(true);
  EXPECT_EQ(a.digest(), b.digest());
  EXPECT_EQ(a.count(), 3U);
  EXPECT_TRUE(a.records().empty());
  EXPECT_EQ(b.records().size(), 3U);
  // Golden value from an independent Python implementation of the documented byte layout
  // (kind, time, length-prefixed strings, IEEE bits, all little-endian). If it changes, every
  // stored campaign digest changes too.
  EXPECT_EQ(digest_hex(a.digest()), "f2d7df897defb273");
  EXPECT_EQ(digest_hex(0x1234ULL), "0000000000001234");
}

TEST(Trace, DigestSeesEveryField) {
  const std::uint64_t base = make_trace(false).digest();
  Trace t1;
  t1.event(SimTime::from_ms(1), "fsm", "transition", "Idle->Init");
  t1.sample(SimTime::from_ms(2), "vehicle", "z", 10.250000001);
  t1.event(SimTime::from_ms(3), "hg", "BatteryLow", "soc=0.2");
  EXPECT_NE(t1.digest(), base);
  Trace t2;
  t2.event(SimTime::from_ms(1), "fsm", "transition", "Idle->Init");
  t2.sample(SimTime::from_ns(2000001), "vehicle", "z", 10.25);
  t2.event(SimTime::from_ms(3), "hg", "BatteryLow", "soc=0.2");
  EXPECT_NE(t2.digest(), base);
  Trace t3;  // same concatenated text, different split
  t3.event(SimTime::from_ms(1), "fs", "mtransition", "Idle->Init");
  t3.sample(SimTime::from_ms(2), "vehicle", "z", 10.25);
  t3.event(SimTime::from_ms(3), "hg", "BatteryLow", "soc=0.2");
  EXPECT_NE(t3.digest(), base);
}

TEST(Trace, WritesCsvWithQuoting) {
  Trace t(true);
  t.event(SimTime::from_ms(1500), "fsm", "transition", "a,\"b\"");
  t.sample(SimTime::from_ms(2), "vehicle", "z", 0.5);
  std::ostringstream out;
  t.write_csv(out);
  EXPECT_EQ(out.str(),
            "time_s,kind,source,name,value,detail\n"
            "1.500000000,event,fsm,transition,,\"a,\"\"b\"\"\"\n"
            "0.002000000,sample,vehicle,z,0.5,\n");
}

}  // namespace
}  // namespace msh::engine
