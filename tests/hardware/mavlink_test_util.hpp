#pragma once
// Helpers shared by the MAVLink tests: a seeded generator (no std distributions) and frame
// builders.
#include <cstdint>
#include <vector>

#include "hardware/mavlink/frame.hpp"
#include "hardware/mavlink/x25_crc.hpp"

namespace msh::mavlink::test {

/// SplitMix64 (Steele, Lea, Flood 2014): deterministic test bytes.
class SplitMix {
 public:
  explicit SplitMix(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30U)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27U)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31U);
  }
  /// Uniform in [0, n) (n small: the modulo bias is irrelevant for tests).
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }
  std::uint8_t byte() { return static_cast<std::uint8_t>(next() & 0xFFU); }

 private:
  std::uint64_t s_ = 0;
};

inline std::vector<std::uint8_t> to_vector(const EncodedFrame& f) {
  return std::vector<std::uint8_t>(f.view().begin(), f.view().end());
}

/// A frame of an arbitrary message id with a correct checksum for `crc_extra` (the parser
/// cannot check it for an id it does not know).
inline std::vector<std::uint8_t> raw_frame(std::uint32_t id, std::vector<std::uint8_t> payload,
                                           std::uint8_t crc_extra, std::uint8_t incompat = 0) {
  std::vector<std::uint8_t> b;
  b.reserve(kMaxFrameLength);
  b.push_back(kMagicV2);
  b.push_back(static_cast<std::uint8_t>(payload.size()));
  b.push_back(incompat);
  b.push_back(0);  // compat_flags
  b.push_back(0);  // seq
  b.push_back(1);  // sysid
  b.push_back(1);  // compid
  b.push_back(static_cast<std::uint8_t>(id & 0xFFU));
  b.push_back(static_cast<std::uint8_t>((id >> 8U) & 0xFFU));
  b.push_back(static_cast<std::uint8_t>((id >> 16U) & 0xFFU));
  for (const std::uint8_t v : payload)
    b.push_back(v);
  X25Crc crc;
  crc.add(std::span<const std::uint8_t>(b.data() + 1, b.size() - 1));
  crc.add(crc_extra);
  b.push_back(static_cast<std::uint8_t>(crc.value() & 0xFFU));
  b.push_back(static_cast<std::uint8_t>(crc.value() >> 8U));
  if ((incompat & kIncompatSigned) != 0) {
    for (int i = 0; i < 13; ++i)
      b.push_back(static_cast<std::uint8_t>(0xA0 + i));  // link id,
  }  // timestamp, signature: not verified by the parser
  return b;
}

}  // namespace msh::mavlink::test
