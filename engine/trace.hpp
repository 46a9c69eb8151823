#pragma once
#include <cstdint>
#include <cstring>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "engine/sim_time.hpp"

namespace msh::engine {

/// Incremental 64-bit FNV-1a hash (Fowler, Noll, Vo). Byte-order independent: integers are fed
/// little-endian, doubles by their IEEE-754 bit pattern.
class Fnv1a64 {
 public:
  static constexpr std::uint64_t kOffset = 0xcbf29ce484222325ULL;
  static constexpr std::uint64_t kPrime = 0x100000001b3ULL;

  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h_ = (h_ ^ p[i]) * kPrime;
    }
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      h_ = (h_ ^ ((v >> (8 * i)) & 0xffU)) * kPrime;
    }
  }
  void i64(std::int64_t v) { u64(static_cast<std::uint64_t>(v)); }
  void f64(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    u64(bits);
  }
  /// Length-prefixed, so ("ab","c") and ("a","bc") differ.
  void str(std::string_view s) {
    u64(s.size());
    bytes(s.data(), s.size());
  }
  [[nodiscard]] std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = kOffset;
};

/// Formats a digest as 16 lowercase hex digits.
std::string digest_hex(std::uint64_t digest);

/// Record of a trial: typed events and sampled values, with a running digest over all of them.
///
/// The digest is always kept; the records themselves only when keep_records is set (for CSV
/// export and replay diffs), so Monte Carlo trials pay only for hashing.
class Trace {
 public:
  enum class Kind : std::uint8_t { kEvent = 1, kSample = 2 };
  /// One recorded item.
  struct Record {
    SimTime t;
    Kind kind = Kind::kEvent;
    std::string source;
    std::string name;
    std::string detail;
    double value = 0.0;
  };

  explicit Trace(bool keep_records = false) : keep_records_(keep_records) {}

  /// A discrete event, e.g. ("fsm", "transition", "Mission->Land on BatteryLow").
  void event(SimTime t, std::string_view source, std::string_view name,
             std::string_view detail = {});
  /// A sampled value on a named channel, e.g. ("vehicle", "z", 10.2).
  void sample(SimTime t, std::string_view source, std::string_view channel, double value);

  [[nodiscard]] std::uint64_t digest() const { return hash_.value(); }
  [[nodiscard]] std::size_t count() const { return count_; }
  [[nodiscard]] bool keeps_records() const { return keep_records_; }
  [[nodiscard]] const std::vector<Record>& records() const { return records_; }
  /// Writes the kept records as CSV: time_s,kind,source,name,value,detail.
  void write_csv(std::ostream& out) const;

 private:
  Fnv1a64 hash_;
  std::vector<Record> records_;
  std::size_t count_ = 0;
  bool keep_records_ = false;
};

}  // namespace msh::engine
