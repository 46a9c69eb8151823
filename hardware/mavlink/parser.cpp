#include "hardware/mavlink/parser.hpp"

#include <algorithm>

#include "hardware/mavlink/x25_crc.hpp"

namespace msh::mavlink {
namespace {

std::uint16_t checksum_of(std::span<const std::uint8_t> covered, std::uint8_t crc_extra) {
  X25Crc crc;
  crc.add(covered);
  crc.add(crc_extra);
  return crc.value();
}

std::uint16_t read_u16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (static_cast<unsigned>(p[1]) << 8U));
}

}  // namespace

Parser::Parser(ParserOptions options) : options_(options) {
  buffer_.reserve(2 * kMaxFrameLength);
}

void Parser::feed(std::span<const std::uint8_t> bytes, const FrameSink& sink) {
  stats_.bytes += bytes.size();
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
  std::size_t i = 0;
  while (i < buffer_.size()) {
    const std::uint8_t b = buffer_[i];
    if (b != kMagicV2 && !(options_.accept_v1 && b == kMagicV1)) {
      ++stats_.garbage_bytes;
      ++i;
      continue;
    }
    std::size_t consumed = 0;
    if (try_frame(i, &consumed, sink) == Step::kNeedMore) break;
    i += consumed;
  }
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(i));
}

Parser::Step Parser::try_frame(std::size_t start, std::size_t* consumed, const FrameSink& sink) {
  return buffer_[start] == kMagicV2 ? try_v2(start, consumed, sink) : try_v1(start, consumed, sink);
}

Parser::Step Parser::try_v2(std::size_t start, std::size_t* consumed, const FrameSink& sink) {
  const std::uint8_t* p = buffer_.data() + start;
  const std::size_t avail = buffer_.size() - start;
  // Reject an implausible header as soon as its bytes are there: the magic byte becomes
  // garbage and the search resumes right after it.
  auto reject = [&](std::uint64_t* counter) {
    ++*counter;
    ++stats_.garbage_bytes;
    *consumed = 1;
    return Step::kConsumed;
  };
  if (avail < 2) return Step::kNeedMore;
  const std::size_t len = p[1];
  if (len == 0) return reject(&stats_.bad_length);  // the first payload byte is never cut
  if (avail < 3) return Step::kNeedMore;
  const std::uint8_t incompat = p[2];
  if ((incompat & static_cast<std::uint8_t>(~kIncompatSigned)) != 0) {
    return reject(&stats_.bad_header);
  }
  const bool is_signed = (incompat & kIncompatSigned) != 0;
  const std::size_t total =
      kHeaderLengthV2 + len + kChecksumLength + (is_signed ? kSignatureLength : 0);
  if (avail < kHeaderLengthV2) return Step::kNeedMore;
  const std::uint32_t id =
      p[7] | (static_cast<std::uint32_t>(p[8]) << 8U) | (static_cast<std::uint32_t>(p[9]) << 16U);
  if (avail < total) return Step::kNeedMore;
  const MessageInfo* info = find_message(id);
  if (info == nullptr) {
    ++stats_.unknown_message;
    *consumed = total;
    return Step::kConsumed;
  }
  const std::uint16_t expected =
      checksum_of(std::span<const std::uint8_t>(p + 1, kHeaderLengthV2 - 1 + len), info->crc_extra);
  if (read_u16(p + kHeaderLengthV2 + len) != expected) return reject(&stats_.bad_crc);
  *consumed = total;
  if (is_signed && !options_.accept_signed) {
    ++stats_.signed_rejected;
    return Step::kConsumed;
  }
  frame_.version = 2;
  frame_.incompat_flags = incompat;
  frame_.compat_flags = p[3];
  frame_.header = FrameHeader{p[4], p[5], p[6]};
  frame_.message_id = id;
  frame_.wire_length = static_cast<std::uint8_t>(len);
  std::copy_n(p + kHeaderLengthV2, len, frame_.payload.begin());
  std::fill(frame_.payload.begin() + static_cast<std::ptrdiff_t>(len), frame_.payload.end(), 0);
  ++stats_.frames;
  if (is_signed) ++stats_.signed_frames;
  if (sink) sink(frame_);
  return Step::kConsumed;
}

Parser::Step Parser::try_v1(std::size_t start, std::size_t* consumed, const FrameSink& sink) {
  const std::uint8_t* p = buffer_.data() + start;
  const std::size_t avail = buffer_.size() - start;
  auto reject = [&](std::uint64_t* counter) {
    ++*counter;
    ++stats_.garbage_bytes;
    *consumed = 1;
    return Step::kConsumed;
  };
  if (avail < kHeaderLengthV1) return Step::kNeedMore;
  const std::size_t len = p[1];
  const std::uint8_t id = p[5];
  const MessageInfo* info = find_message(id);
  // A MAVLink 1 frame of an unknown id cannot be told from garbage: resync.
  if (info == nullptr) return reject(&stats_.unknown_message);
  if (len != info->base_length) return reject(&stats_.bad_length);
  const std::size_t total = kHeaderLengthV1 + len + kChecksumLength;
  if (avail < total) return Step::kNeedMore;
  const std::uint16_t expected =
      checksum_of(std::span<const std::uint8_t>(p + 1, kHeaderLengthV1 - 1 + len), info->crc_extra);
  if (read_u16(p + kHeaderLengthV1 + len) != expected) return reject(&stats_.bad_crc);
  *consumed = total;
  frame_.version = 1;
  frame_.incompat_flags = 0;
  frame_.compat_flags = 0;
  frame_.header = FrameHeader{p[2], p[3], p[4]};
  frame_.message_id = id;
  frame_.wire_length = static_cast<std::uint8_t>(len);
  std::copy_n(p + kHeaderLengthV1, len, frame_.payload.begin());
  std::fill(frame_.payload.begin() + static_cast<std::ptrdiff_t>(len), frame_.payload.end(), 0);
  ++stats_.frames;
  ++stats_.frames_v1;
  if (sink) sink(frame_);
  return Step::kConsumed;
}

}  // namespace msh::mavlink
