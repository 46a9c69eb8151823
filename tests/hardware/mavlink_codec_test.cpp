// Golden frames (bytes computed independently with a Python bit-wise CRC-16/MCRF4XX and
// struct.pack), truncation of trailing zeros on send, zero-extension on receive, round trips.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "hardware/mavlink/frame.hpp"
#include "hardware/mavlink/messages.hpp"
#include "hardware/mavlink/parser.hpp"
#include "hardware/mavlink/x25_crc.hpp"

namespace msh::mavlink {
namespace {

std::vector<std::uint8_t> bytes_of(const EncodedFrame& f) {
  return std::vector<std::uint8_t>(f.view().begin(), f.view().end());
}

std::vector<Frame> parse_all(const std::vector<std::uint8_t>& bytes, Parser* parser = nullptr) {
  Parser local;
  Parser& p = parser != nullptr ? *parser : local;
  std::vector<Frame> out;
  p.feed(bytes, [&](const Frame& f) { out.push_back(f); });
  return out;
}

TEST(X25Crc, CheckValue) {
  X25Crc crc;
  for (const char c : std::string("123456789"))
    crc.add(static_cast<std::uint8_t>(c));
  EXPECT_EQ(crc.value(), 0x6F91);
}

// PX4 heartbeat: quadrotor, PX4, armed | stabilize | guided | auto | custom, OFFBOARD, ACTIVE.
const std::vector<std::uint8_t> kHeartbeatGolden = {0xFD, 0x09, 0x00, 0x00, 0x07, 0x01, 0x01,
                                                    0x00, 0x00, 0x00, 0x00, 0x00, 0x06, 0x00,
                                                    0x02, 0x0C, 0x9D, 0x04, 0x03, 0x04, 0x77};

TEST(MavlinkFrame, HeartbeatGoldenFrame) {
  Heartbeat hb;
  hb.custom_mode = 0x00060000;  // PX4 OFFBOARD: main mode 6 << 16
  hb.type = 2;
  hb.autopilot = 12;
  hb.base_mode = 0x9D;
  hb.system_status = 4;
  hb.mavlink_version = 3;
  EXPECT_EQ(bytes_of(encode(hb, FrameHeader{7, 1, 1})), kHeartbeatGolden);

  const auto frames = parse_all(kHeartbeatGolden);
  ASSERT_EQ(frames.size(), 1U);
  EXPECT_EQ(frames[0].header.seq, 7);
  EXPECT_EQ(frames[0].header.system_id, 1);
  EXPECT_EQ(frames[0].header.component_id, 1);
  const auto back = frames[0].as<Heartbeat>();
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->custom_mode, 0x00060000U);
  EXPECT_EQ(back->base_mode, 0x9D);
  EXPECT_EQ(back->system_status, 4);
  EXPECT_FALSE(frames[0].as<Attitude>().has_value());
}

// COMMAND_LONG arm (param1 = 1, command 400) from 191/191 to 1/1: confirmation 0 is the last
// wire byte, so the payload is cut from 33 to 32 bytes.
const std::vector<std::uint8_t> kArmGolden = {
    0xFD, 0x20, 0x00, 0x00, 0x00, 0xBF, 0xBF, 0x4C, 0x00, 0x00, 0x00, 0x00, 0x80, 0x3F, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x90, 0x01, 0x01, 0x01, 0x5A, 0x1C};

TEST(MavlinkFrame, TruncatedCommandLongGoldenFrame) {
  CommandLong cmd;
  cmd.param1 = 1.0F;
  cmd.command = 400;
  cmd.target_system = 1;
  cmd.target_component = 1;
  EXPECT_EQ(bytes_of(encode(cmd, FrameHeader{0, 191, 191})), kArmGolden);
  const auto frames = parse_all(kArmGolden);
  ASSERT_EQ(frames.size(), 1U);
  EXPECT_EQ(frames[0].wire_length, 32);
  const auto back = frames[0].as<CommandLong>();
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->command, 400);
  EXPECT_EQ(back->param1, 1.0F);
  EXPECT_EQ(back->confirmation, 0);  // zero-extended
}

const std::vector<std::uint8_t> kHeartbeatV1Golden = {0xFE, 0x09, 0x05, 0x01, 0x01, 0x00,
                                                      0x00, 0x00, 0x06, 0x00, 0x02, 0x0C,
                                                      0x9D, 0x04, 0x03, 0x8E, 0x8B};

TEST(MavlinkFrame, MavlinkOneGoldenFrame) {
  Heartbeat hb;
  hb.custom_mode = 0x00060000;
  hb.type = 2;
  hb.autopilot = 12;
  hb.base_mode = 0x9D;
  hb.system_status = 4;
  EXPECT_EQ(bytes_of(encode_v1(hb, FrameHeader{5, 1, 1})), kHeartbeatV1Golden);
  Parser p;
  const auto frames = parse_all(kHeartbeatV1Golden, &p);
  ASSERT_EQ(frames.size(), 1U);
  EXPECT_EQ(frames[0].version, 1);
  EXPECT_EQ(frames[0].as<Heartbeat>()->custom_mode, 0x00060000U);
  EXPECT_EQ(p.stats().frames_v1, 1U);

  Parser no_v1(ParserOptions{.accept_v1 = false, .accept_signed = true});
  EXPECT_TRUE(parse_all(kHeartbeatV1Golden, &no_v1).empty());
  EXPECT_EQ(no_v1.stats().garbage_bytes, kHeartbeatV1Golden.size());
}

TEST(MavlinkFrame, AllZeroPayloadKeepsItsFirstByte) {
  const ExtendedSysState s{};  // both fields 0
  const EncodedFrame f = encode(s, FrameHeader{});
  EXPECT_EQ(f.bytes[1], 1);  // len 1, not 0
  EXPECT_EQ(f.size, kHeaderLengthV2 + 1 + kChecksumLength);
  const auto frames = parse_all(bytes_of(f));
  ASSERT_EQ(frames.size(), 1U);
  EXPECT_EQ(frames[0].as<ExtendedSysState>()->landed_state, 0);
}

TEST(MavlinkFrame, ExtensionsAreTruncatedWhenZeroAndZeroExtendedOnReceive) {
  StatusText t;
  t.severity = 6;
  t.set_text("hello");
  const EncodedFrame f = encode(t, FrameHeader{});
  EXPECT_EQ(f.bytes[1], 6);  // severity + "hello"; the 45 NULs and both extensions are cut
  const auto back = parse_all(bytes_of(f)).at(0).as<StatusText>();
  EXPECT_EQ(back->text_string(), "hello");
  EXPECT_EQ(back->id, 0);
  EXPECT_EQ(back->chunk_seq, 0);

  // A non-zero extension keeps the payload up to it.
  t.chunk_seq = 9;
  const EncodedFrame g = encode(t, FrameHeader{});
  EXPECT_EQ(g.bytes[1], StatusText::kMaxLength);
  EXPECT_EQ(parse_all(bytes_of(g)).at(0).as<StatusText>()->chunk_seq, 9);
}

TEST(MavlinkFrame, ABaseLengthPayloadFromAnOlderSenderDecodesWithZeroExtensions) {
  // A sender without the extension fields sends exactly the base length.
  CommandAck ack;
  ack.command = 400;
  ack.result = 0;
  std::array<std::uint8_t, CommandAck::kMaxLength> p{};
  encode_payload<CommandAck>(ack, p);
  const auto f =
      encode_frame(CommandAck::kId, CommandAck::kCrcExtra,
                   std::span<const std::uint8_t>(p.data(), CommandAck::kBaseLength), FrameHeader{});
  const auto back = parse_all(bytes_of(f)).at(0).as<CommandAck>();
  EXPECT_EQ(back->command, 400);
  EXPECT_EQ(back->progress, 0);
  EXPECT_EQ(back->target_component, 0);
}

TEST(MavlinkFrame, AFrameLongerThanOurDefinitionIsAcceptedAndTheExtraIgnored) {
  // A newer dialect may have more extension fields: CRC_EXTRA does not cover extensions.
  ExtendedSysState s;
  s.landed_state = 2;
  std::array<std::uint8_t, 5> p = {0, 2, 7, 7, 7};
  const auto f = encode_frame(ExtendedSysState::kId, ExtendedSysState::kCrcExtra, p, FrameHeader{});
  const auto frames = parse_all(bytes_of(f));
  ASSERT_EQ(frames.size(), 1U);
  EXPECT_EQ(frames[0].as<ExtendedSysState>()->landed_state, 2);
}

template <class M>
M round_trip(const M& m) {
  const auto frames = parse_all(bytes_of(encode(m, FrameHeader{1, 2, 3})));
  EXPECT_EQ(frames.size(), 1U);
  return frames.at(0).template as<M>().value();
}

TEST(MavlinkFrame, RoundTripOfEveryMessage) {
  Odometry o;
  o.time_usec = 123456789012ULL;
  o.x = 1.5F, o.y = -2.5F, o.z = -10.0F, o.q = {0.7071F, 0.0F, 0.0F, 0.7071F};
  o.pose_covariance[0] = 0.04F, o.pose_covariance[6] = 0.09F;
  o.velocity_covariance[0] = NAN;
  o.frame_id = 1, o.child_frame_id = 12, o.quality = 80;
  const Odometry ob = round_trip(o);
  EXPECT_EQ(ob.time_usec, o.time_usec);
  EXPECT_EQ(ob.y, -2.5F);
  EXPECT_EQ(ob.q[3], 0.7071F);
  EXPECT_EQ(ob.pose_covariance[6], 0.09F);
  EXPECT_TRUE(std::isnan(ob.velocity_covariance[0]));
  EXPECT_EQ(ob.quality, 80);

  BatteryStatusMsg b;
  b.voltages[0] = 4100, b.voltages[1] = 4050, b.current_battery = 1500, b.battery_remaining = 64;
  const BatteryStatusMsg bb = round_trip(b);
  EXPECT_EQ(bb.voltages[1], 4050);
  EXPECT_EQ(bb.voltages[2], BatteryStatusMsg::kCellUnused);
  EXPECT_EQ(bb.current_battery, 1500);
  EXPECT_EQ(bb.battery_remaining, 64);
  EXPECT_EQ(bb.temperature, 0x7FFF);

  SetPositionTargetLocalNed sp;
  sp.x = 10, sp.y = 20, sp.z = -5, sp.yaw = 1.25F, sp.type_mask = 0x9F8, sp.coordinate_frame = 1;
  const auto spb = round_trip(sp);
  EXPECT_EQ(spb.z, -5.0F);
  EXPECT_EQ(spb.type_mask, 0x9F8);

  PositionTargetLocalNed pt;
  pt.vz = -1.0F, pt.type_mask = 7;
  EXPECT_EQ(round_trip(pt).vz, -1.0F);

  Attitude a;
  a.roll = 0.1F, a.yawspeed = -0.3F;
  EXPECT_EQ(round_trip(a).yawspeed, -0.3F);

  LocalPositionNed lp;
  lp.vz = 0.5F;
  EXPECT_EQ(round_trip(lp).vz, 0.5F);

  SysStatus ss;
  ss.voltage_battery = 15800, ss.onboard_control_sensors_health_extended = 1;
  EXPECT_EQ(round_trip(ss).onboard_control_sensors_health_extended, 1U);

  DistanceSensor d;
  d.current_distance = 345, d.orientation = 25, d.signal_quality = 100;
  EXPECT_EQ(round_trip(d).signal_quality, 100);

  CommandAck ack;
  ack.command = 176, ack.result = 5, ack.progress = 40;
  EXPECT_EQ(round_trip(ack).progress, 40);
}

}  // namespace
}  // namespace msh::mavlink
