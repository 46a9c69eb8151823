// The VOXL2 binary's start-up trim: it shrinks the resident set and loses nothing.
#include "hardware/resident_memory.hpp"

#include <gtest/gtest.h>

#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "hardware/mavlink/x25_crc.hpp"

namespace msh::hardware {
namespace {

int g_state = 1;  // writable data: never advised

TEST(ResidentMemory, ReadsThisProcessFromProc) {
  const ResidentMemory m = read_resident_memory();
  EXPECT_GT(m.rss_kb, 0);
  EXPECT_GE(m.peak_kb, m.rss_kb);
  EXPECT_GT(m.anon_kb, 0);
  EXPECT_GT(m.file_kb, 0);
  EXPECT_LE(m.anon_kb + m.file_kb, m.rss_kb);  // + RssShmem
}

TEST(ResidentMemory, StartupTrimShrinksTheResidentSetAndKeepsEveryByte) {
  g_state = 42;
  std::vector<int> heap(100000);
  std::iota(heap.begin(), heap.end(), 7);
  const ResidentMemory before = read_resident_memory();
  const StartupTrim t = trim_startup_pages();
  const ResidentMemory after = read_resident_memory();
  EXPECT_GT(t.mappings, 0);
  EXPECT_GT(t.advised_bytes, 0U);
  EXPECT_LT(after.file_kb, before.file_kb);

  // Writable state is untouched; code, .rodata and unwinding tables read back from the files.
  EXPECT_EQ(g_state, 42);
  EXPECT_EQ(heap[99999], 99999 + 7);
  EXPECT_EQ(std::accumulate(heap.begin(), heap.end(), 0LL), 100000LL * 99999 / 2 + 700000LL);
  EXPECT_THROW(throw std::runtime_error(std::string("after ") + "trim"), std::runtime_error);
  // Code and constant data of our own and of the C/C++ libraries still work: the X.25 check
  // value, number formatting and parsing (locale tables).
  const std::string digits = std::to_string(123456789);
  mavlink::X25Crc crc;
  for (const char c : digits)
    crc.add(static_cast<std::uint8_t>(c));
  EXPECT_EQ(crc.value(), 0x6F91);
  EXPECT_DOUBLE_EQ(std::stod("2.5e-3"), 2.5e-3);
}

}  // namespace
}  // namespace msh::hardware
