#pragma once
#include <cstddef>
#include <cstdint>
#include <span>

namespace msh::mavlink {

/// CRC-16/MCRF4XX ("X.25" in MAVLink's sources): polynomial 0x1021 reflected (0x8408),
/// initial value 0xFFFF, no final XOR. This is the checksum of every MAVLink frame
/// (mavlink/c_library_v2 checksum.h, crc_accumulate). Check value of "123456789" is 0x6F91.
class X25Crc {
 public:
  /// Starts a new checksum (0xFFFF).
  constexpr X25Crc() = default;

  /// Adds one byte (MAVLink's crc_accumulate, the byte-wise form of the reflected CRC).
  constexpr void add(std::uint8_t byte) {
    auto tmp = static_cast<std::uint8_t>(byte ^ static_cast<std::uint8_t>(crc_ & 0xFFU));
    tmp = static_cast<std::uint8_t>(tmp ^ static_cast<std::uint8_t>(tmp << 4U));
    crc_ = static_cast<std::uint16_t>((crc_ >> 8U) ^ (static_cast<unsigned>(tmp) << 8U) ^
                                      (static_cast<unsigned>(tmp) << 3U) ^
                                      (static_cast<unsigned>(tmp) >> 4U));
  }

  /// Adds a run of bytes.
  constexpr void add(std::span<const std::uint8_t> bytes) {
    for (const std::uint8_t b : bytes)
      add(b);
  }

  /// The checksum of everything added so far.
  [[nodiscard]] constexpr std::uint16_t value() const { return crc_; }

 private:
  std::uint16_t crc_ = 0xFFFF;
};

}  // namespace msh::mavlink
