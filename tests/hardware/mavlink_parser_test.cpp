// Parser robustness: garbage, truncated, corrupted, interleaved, unknown, signed frames.
#include <gtest/gtest.h>

#include <vector>

#include "hardware/mavlink/frame.hpp"
#include "hardware/mavlink/messages.hpp"
#include "hardware/mavlink/parser.hpp"
#include "mavlink_test_util.hpp"

namespace msh::mavlink {
namespace {

using test::raw_frame;
using test::SplitMix;
using test::to_vector;

std::vector<std::uint8_t> heartbeat_frame(std::uint8_t seq, std::uint8_t sysid = 1) {
  Heartbeat hb;
  hb.custom_mode = 0x00060000U + seq;
  hb.type = 2;
  hb.autopilot = 12;
  return to_vector(encode(hb, FrameHeader{seq, sysid, 1}));
}

std::vector<std::uint8_t> attitude_frame(std::uint8_t seq, float yaw) {
  Attitude a;
  a.time_boot_ms = 1000U + seq;
  a.yaw = yaw;
  a.roll = 0.01F;
  return to_vector(encode(a, FrameHeader{seq, 1, 1}));
}

void append(std::vector<std::uint8_t>* out, const std::vector<std::uint8_t>& b) {
  out->insert(out->end(), b.begin(), b.end());
}

struct Collected {
  std::vector<std::uint32_t> ids;
  std::vector<std::uint8_t> seqs;
};

Collected feed(Parser* p, const std::vector<std::uint8_t>& bytes) {
  Collected c;
  p->feed(bytes, [&](const Frame& f) {
    c.ids.push_back(f.message_id);
    c.seqs.push_back(f.header.seq);
  });
  return c;
}

// Bytes without either magic value.
std::vector<std::uint8_t> clean_garbage(SplitMix* rng, std::size_t n) {
  std::vector<std::uint8_t> g;
  while (g.size() < n) {
    const std::uint8_t b = rng->byte();
    if (b != kMagicV1 && b != kMagicV2) g.push_back(b);
  }
  return g;
}

TEST(MavlinkParser, GarbageAroundFramesIsCountedAndFramesSurvive) {
  SplitMix rng(1);
  std::vector<std::uint8_t> s = clean_garbage(&rng, 37);
  append(&s, heartbeat_frame(1));
  append(&s, clean_garbage(&rng, 5));
  append(&s, attitude_frame(2, 0.5F));
  append(&s, clean_garbage(&rng, 11));
  Parser p;
  const Collected c = feed(&p, s);
  EXPECT_EQ(c.seqs, (std::vector<std::uint8_t>{1, 2}));
  EXPECT_EQ(p.stats().garbage_bytes, 37U + 5U + 11U);
  EXPECT_EQ(p.stats().frames, 2U);
  EXPECT_EQ(p.stats().bad_crc, 0U);
}

TEST(MavlinkParser, ACorruptedPayloadByteIsABadCrcAndTheNextFrameIsKept) {
  std::vector<std::uint8_t> bad = attitude_frame(1, 0.25F);
  bad[kHeaderLengthV2 + 5] ^= 0x10U;
  std::vector<std::uint8_t> s = bad;
  append(&s, heartbeat_frame(2));
  Parser p;
  const Collected c = feed(&p, s);
  EXPECT_EQ(c.seqs, (std::vector<std::uint8_t>{2}));
  EXPECT_EQ(p.stats().bad_crc, 1U);
  EXPECT_EQ(p.stats().garbage_bytes, bad.size());  // the corrupted frame's bytes, resynced
}

TEST(MavlinkParser, ACorruptedChecksumOrMessageIdIsRejected) {
  const std::size_t size = attitude_frame(1, 0.25F).size();
  for (const std::size_t at : {std::size_t{7}, std::size_t{4}, size - 1, size - 2}) {
    std::vector<std::uint8_t> bad = attitude_frame(1, 0.25F);
    bad[at] ^= 0x01U;
    Parser p;
    EXPECT_TRUE(feed(&p, bad).ids.empty()) << "byte " << at;
    EXPECT_EQ(p.stats().frames, 0U);
  }
}

TEST(MavlinkParser, ATruncatedFrameDoesNotHideTheFrameAfterIt) {
  const std::vector<std::uint8_t> cut = attitude_frame(1, 1.0F);
  std::vector<std::uint8_t> s(cut.begin(), cut.begin() + 17);  // header + part of the payload
  append(&s, heartbeat_frame(2));
  append(&s, heartbeat_frame(3));
  append(&s, heartbeat_frame(4));
  Parser p;
  const Collected c = feed(&p, s);
  // The cut frame claims 28 payload bytes and swallows the next frame's start; its checksum
  // fails, the parser resyncs and finds every complete frame after it.
  EXPECT_EQ(c.seqs, (std::vector<std::uint8_t>{2, 3, 4}));
  EXPECT_EQ(p.stats().bad_crc, 1U);
  EXPECT_EQ(p.pending_bytes(), 0U);
}

TEST(MavlinkParser, AnIncompleteFrameWaitsForItsRest) {
  const std::vector<std::uint8_t> f = heartbeat_frame(9);
  Parser p;
  EXPECT_TRUE(feed(&p, std::vector<std::uint8_t>(f.begin(), f.begin() + 12)).ids.empty());
  EXPECT_EQ(p.pending_bytes(), 12U);
  const Collected c = feed(&p, std::vector<std::uint8_t>(f.begin() + 12, f.end()));
  EXPECT_EQ(c.seqs, (std::vector<std::uint8_t>{9}));
  EXPECT_EQ(p.pending_bytes(), 0U);
}

TEST(MavlinkParser, InterleavedSourcesInRandomChunksGiveTheSameFramesInOrder) {
  SplitMix rng(7);
  std::vector<std::uint8_t> s;
  std::vector<std::uint8_t> expected_seqs;
  for (std::uint8_t i = 0; i < 60; ++i) {
    append(&s, i % 2 == 0 ? heartbeat_frame(i, 1) : heartbeat_frame(i, 2));
    if (i % 3 == 0) append(&s, attitude_frame(i, static_cast<float>(i)));
    expected_seqs.push_back(i);
    if (i % 3 == 0) expected_seqs.push_back(i);
  }
  Parser p;
  Collected c;
  for (std::size_t at = 0; at < s.size();) {
    const std::size_t n = std::min(s.size() - at, 1 + rng.below(17));
    const Collected part =
        feed(&p, std::vector<std::uint8_t>(s.begin() + static_cast<long>(at),
                                           s.begin() + static_cast<long>(at + n)));
    c.seqs.insert(c.seqs.end(), part.seqs.begin(), part.seqs.end());
    at += n;
  }
  EXPECT_EQ(c.seqs, expected_seqs);
  EXPECT_EQ(p.stats().garbage_bytes, 0U);
}

TEST(MavlinkParser, RandomGarbageWithMagicBytesLosesNoFrame) {
  SplitMix rng(42);
  std::vector<std::uint8_t> s;
  int sent = 0;
  for (std::uint8_t i = 0; i < 200; ++i) {
    std::vector<std::uint8_t> g(rng.below(40));
    for (auto& b : g) {
      const bool magic = rng.below(4) == 0;  // magic-rich garbage, one draw per statement
      b = magic ? kMagicV2 : rng.byte();
    }
    append(&s, g);
    append(&s, heartbeat_frame(i));
    ++sent;
  }
  Parser p;
  const Collected c = feed(&p, s);
  // A garbage magic byte followed by a plausible header can, rarely, hold back or swallow a
  // frame (a would-be frame of an unknown id is skipped whole); with this seed none is lost.
  EXPECT_EQ(static_cast<int>(c.seqs.size()), sent);
  EXPECT_GT(p.stats().garbage_bytes, 0U);
  EXPECT_EQ(p.stats().bytes, s.size());
}

TEST(MavlinkParser, UnknownMessageIdIsSkippedWhole) {
  std::vector<std::uint8_t> s = raw_frame(12345, {1, 2, 3, kMagicV2, 5}, 77);
  const std::size_t unknown_size = s.size();
  append(&s, heartbeat_frame(3));
  Parser p;
  EXPECT_EQ(feed(&p, s).seqs, (std::vector<std::uint8_t>{3}));
  EXPECT_EQ(p.stats().unknown_message, 1U);
  EXPECT_EQ(p.stats().skipped_bytes, unknown_size);
  EXPECT_EQ(p.stats().garbage_bytes, 0U);
}

TEST(MavlinkParser, AnUnknownIdNotFollowedByAFrameIsGarbageAndCannotSwallowAFrame) {
  // Garbage that looks like the header of an unknown message claiming 40 bytes, with a real
  // frame inside those 40 bytes.
  std::vector<std::uint8_t> s = {kMagicV2, 40, 0, 0, 0, 1, 1, 0x39, 0x30, 0x00, 0x11};
  append(&s, heartbeat_frame(8));
  for (int i = 0; i < 30; ++i)
    s.push_back(0x22);
  Parser p;
  EXPECT_EQ(feed(&p, s).seqs, (std::vector<std::uint8_t>{8}));
  EXPECT_EQ(p.stats().unknown_message, 0U);
  EXPECT_EQ(p.stats().skipped_bytes, 0U);
}

TEST(MavlinkParser, BadLengthAndBadHeaderAreRejected) {
  std::vector<std::uint8_t> s = {kMagicV2, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0xAA, 0xBB};  // len 0
  append(&s, raw_frame(Heartbeat::kId, {1, 2, 3, 4, 5, 6, 7, 8, 9}, Heartbeat::kCrcExtra,
                       0x80));  // unknown incompat bit
  append(&s, heartbeat_frame(5));
  Parser p;
  EXPECT_EQ(feed(&p, s).seqs, (std::vector<std::uint8_t>{5}));
  EXPECT_EQ(p.stats().bad_length, 1U);
  EXPECT_EQ(p.stats().bad_header, 1U);

  // MAVLink 1 heartbeat with a wrong length.
  std::vector<std::uint8_t> v1 = to_vector(encode_v1(Heartbeat{}, FrameHeader{}));
  v1[1] = 8;
  Parser q;
  EXPECT_TRUE(feed(&q, v1).ids.empty());
  EXPECT_EQ(q.stats().bad_length, 1U);
}

TEST(MavlinkParser, SignedFramesSkipTheirSignatureOrAreRejected) {
  std::vector<std::uint8_t> s = raw_frame(Heartbeat::kId, {0, 0, 6, 0, 2, 12, 0x9D, 4, 3},
                                          Heartbeat::kCrcExtra, kIncompatSigned);
  const std::size_t signed_size = s.size();
  EXPECT_EQ(signed_size, kHeaderLengthV2 + 9 + kChecksumLength + kSignatureLength);
  append(&s, heartbeat_frame(6));

  Parser accept;
  std::vector<bool> is_signed;
  accept.feed(s, [&](const Frame& f) { is_signed.push_back(f.is_signed()); });
  EXPECT_EQ(is_signed, (std::vector<bool>{true, false}));
  EXPECT_EQ(accept.stats().signed_frames, 1U);
  EXPECT_EQ(accept.stats().garbage_bytes, 0U);  // the 13 signature bytes were skipped

  Parser reject(ParserOptions{.accept_v1 = true, .accept_signed = false});
  EXPECT_EQ(feed(&reject, s).seqs, (std::vector<std::uint8_t>{6}));
  EXPECT_EQ(reject.stats().signed_rejected, 1U);
  EXPECT_EQ(reject.stats().skipped_bytes, signed_size);
}

TEST(MavlinkParser, EveryByteIsAccountedFor) {
  SplitMix rng(3);
  std::vector<std::uint8_t> s;
  std::size_t good = 0;
  for (std::uint8_t i = 0; i < 50; ++i) {
    std::vector<std::uint8_t> f = i % 2 ? heartbeat_frame(i) : attitude_frame(i, 0.1F);
    if (rng.below(4) == 0)
      f[rng.below(f.size())] ^= 0x5AU;  // corrupt some
    else
      good += f.size();
    append(&s, f);
    std::vector<std::uint8_t> g(rng.below(10));
    for (auto& b : g)
      b = rng.byte();
    append(&s, g);
  }
  Parser p;
  std::size_t delivered = 0;
  p.feed(s, [&](const Frame& f) { delivered += kHeaderLengthV2 + f.wire_length + 2; });
  const ParserStats& st = p.stats();
  EXPECT_EQ(delivered + st.skipped_bytes + st.garbage_bytes + p.pending_bytes(), s.size());
  EXPECT_GE(delivered, good);  // a corruption may hit a garbage-looking byte and be harmless
}

}  // namespace
}  // namespace msh::mavlink
