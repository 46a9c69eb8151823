#include "hardware/mavlink/frame.hpp"

#include <algorithm>

#include "hardware/mavlink/x25_crc.hpp"

namespace msh::mavlink {

EncodedFrame encode_frame(std::uint32_t message_id, std::uint8_t crc_extra,
                          std::span<const std::uint8_t> payload, const FrameHeader& header) {
  // MAVLink 2 payload truncation: drop trailing zero bytes, but never the first byte.
  std::size_t len = std::min(payload.size(), kMaxPayloadLength);
  while (len > 1 && payload[len - 1] == 0)
    --len;

  EncodedFrame f;
  auto& b = f.bytes;
  b[0] = kMagicV2;
  b[1] = static_cast<std::uint8_t>(len);
  b[2] = 0;  // incompat_flags: unsigned
  b[3] = 0;  // compat_flags
  b[4] = header.seq;
  b[5] = header.system_id;
  b[6] = header.component_id;
  b[7] = static_cast<std::uint8_t>(message_id & 0xFFU);
  b[8] = static_cast<std::uint8_t>((message_id >> 8U) & 0xFFU);
  b[9] = static_cast<std::uint8_t>((message_id >> 16U) & 0xFFU);
  std::copy_n(payload.begin(), len, b.begin() + kHeaderLengthV2);
  X25Crc crc;
  crc.add(std::span<const std::uint8_t>(b.data() + 1, kHeaderLengthV2 - 1 + len));
  crc.add(crc_extra);
  const std::size_t at = kHeaderLengthV2 + len;
  b[at] = static_cast<std::uint8_t>(crc.value() & 0xFFU);
  b[at + 1] = static_cast<std::uint8_t>(crc.value() >> 8U);
  f.size = at + kChecksumLength;
  return f;
}

EncodedFrame encode_frame_v1(std::uint8_t message_id, std::uint8_t crc_extra,
                             std::span<const std::uint8_t> base_payload,
                             const FrameHeader& header) {
  const std::size_t len = std::min(base_payload.size(), kMaxPayloadLength);
  EncodedFrame f;
  auto& b = f.bytes;
  b[0] = kMagicV1;
  b[1] = static_cast<std::uint8_t>(len);
  b[2] = header.seq;
  b[3] = header.system_id;
  b[4] = header.component_id;
  b[5] = message_id;
  std::copy_n(base_payload.begin(), len, b.begin() + kHeaderLengthV1);
  X25Crc crc;
  crc.add(std::span<const std::uint8_t>(b.data() + 1, kHeaderLengthV1 - 1 + len));
  crc.add(crc_extra);
  const std::size_t at = kHeaderLengthV1 + len;
  b[at] = static_cast<std::uint8_t>(crc.value() & 0xFFU);
  b[at + 1] = static_cast<std::uint8_t>(crc.value() >> 8U);
  f.size = at + kChecksumLength;
  return f;
}

}  // namespace msh::mavlink
