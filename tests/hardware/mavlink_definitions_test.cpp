// Independent check of the codec's message definitions: the fields of each message as they
// appear in MAVLink's common.xml (definition order, extensions marked) are sorted into wire
// order here, and CRC_EXTRA is recomputed the way MAVLink's generator (pymavlink mavparse,
// message_checksum) does: an X.25 CRC over "NAME " and, for each non-extension field in wire
// order, "type name " plus the array length byte for arrays; CRC_EXTRA = low ^ high byte.
// The CRC here is a bit-wise implementation of CRC-16/MCRF4XX, not the codec's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "hardware/mavlink/frame.hpp"
#include "hardware/mavlink/messages.hpp"

namespace msh::mavlink {
namespace {

struct FieldDef {
  std::string type;  // as in the XML
  std::string name;
  int array_length = 0;
  bool extension = false;
};

struct MessageDef {
  std::string name;
  std::uint32_t id = 0;
  std::uint8_t crc_extra_published = 0;  // the value MAVLink's generated headers carry
  std::vector<FieldDef> fields;          // XML order
};

// Bit-wise CRC-16/MCRF4XX: reflected polynomial 0x8408, init 0xFFFF, no final XOR.
std::uint16_t crc_bitwise(const std::vector<std::uint8_t>& bytes) {
  std::uint16_t crc = 0xFFFF;
  for (const std::uint8_t b : bytes) {
    crc ^= b;
    for (int i = 0; i < 8; ++i) {
      crc = (crc & 1U) != 0 ? static_cast<std::uint16_t>((crc >> 1U) ^ 0x8408U)
                            : static_cast<std::uint16_t>(crc >> 1U);
    }
  }
  return crc;
}

std::string c_type(const std::string& xml_type) {
  return xml_type == "uint8_t_mavlink_version" ? "uint8_t" : xml_type;
}

std::size_t type_size(const std::string& xml_type) {
  static const std::map<std::string, std::size_t> kSizes = {
      {"char", 1},     {"uint8_t", 1},  {"int8_t", 1},   {"uint8_t_mavlink_version", 1},
      {"uint16_t", 2}, {"int16_t", 2},  {"uint32_t", 4}, {"int32_t", 4},
      {"float", 4},    {"uint64_t", 8}, {"int64_t", 8},  {"double", 8}};
  return kSizes.at(xml_type);
}

// Wire order: non-extension fields stable-sorted by element size, largest first; then the
// extensions in XML order.
std::vector<FieldDef> wire_order(const MessageDef& m) {
  std::vector<FieldDef> base;
  std::vector<FieldDef> ext;
  for (const auto& f : m.fields)
    (f.extension ? ext : base).push_back(f);
  std::stable_sort(base.begin(), base.end(), [](const FieldDef& a, const FieldDef& b) {
    return type_size(a.type) > type_size(b.type);
  });
  base.insert(base.end(), ext.begin(), ext.end());
  return base;
}

std::uint8_t crc_extra_of(const MessageDef& m) {
  std::vector<std::uint8_t> bytes;
  auto add = [&](const std::string& s) { bytes.insert(bytes.end(), s.begin(), s.end()); };
  add(m.name + " ");
  for (const auto& f : wire_order(m)) {
    if (f.extension) break;
    add(c_type(f.type) + " ");
    add(f.name + " ");
    if (f.array_length > 0) bytes.push_back(static_cast<std::uint8_t>(f.array_length));
  }
  const std::uint16_t crc = crc_bitwise(bytes);
  return static_cast<std::uint8_t>((crc & 0xFFU) ^ (crc >> 8U));
}

std::size_t field_bytes(const FieldDef& f) {
  return type_size(f.type) * static_cast<std::size_t>(std::max(1, f.array_length));
}

std::size_t length_of(const MessageDef& m, bool with_extensions) {
  std::size_t n = 0;
  for (const auto& f : m.fields) {
    if (!f.extension || with_extensions) n += field_bytes(f);
  }
  return n;
}

std::size_t offset_of(const MessageDef& m, const std::string& name) {
  std::size_t off = 0;
  for (const auto& f : wire_order(m)) {
    if (f.name == name) return off;
    off += field_bytes(f);
  }
  ADD_FAILURE() << "no field " << name << " in " << m.name;
  return 0;
}

FieldDef F(std::string type, std::string name, int n = 0) {
  return {type, name, n, false};
}
FieldDef X(std::string type, std::string name, int n = 0) {
  return {type, name, n, true};
}

std::vector<FieldDef> floats(std::initializer_list<const char*> names) {
  std::vector<FieldDef> v;
  for (const char* n : names)
    v.push_back(F("float", n));
  return v;
}

template <class... Parts>
std::vector<FieldDef> cat(Parts... parts) {
  std::vector<FieldDef> out;
  (out.insert(out.end(), parts.begin(), parts.end()), ...);
  return out;
}

// common.xml, definition order. crc_extra_published: MAVLink's generated MAVLINK_MESSAGE_CRCS.
const std::vector<MessageDef>& definitions() {
  static const std::vector<MessageDef> kDefs = {
      {"HEARTBEAT",
       0,
       50,
       {F("uint8_t", "type"), F("uint8_t", "autopilot"), F("uint8_t", "base_mode"),
        F("uint32_t", "custom_mode"), F("uint8_t", "system_status"),
        F("uint8_t_mavlink_version", "mavlink_version")}},
      {"SYS_STATUS",
       1,
       124,
       {F("uint32_t", "onboard_control_sensors_present"),
        F("uint32_t", "onboard_control_sensors_enabled"),
        F("uint32_t", "onboard_control_sensors_health"), F("uint16_t", "load"),
        F("uint16_t", "voltage_battery"), F("int16_t", "current_battery"),
        F("int8_t", "battery_remaining"), F("uint16_t", "drop_rate_comm"),
        F("uint16_t", "errors_comm"), F("uint16_t", "errors_count1"),
        F("uint16_t", "errors_count2"), F("uint16_t", "errors_count3"),
        F("uint16_t", "errors_count4"), X("uint32_t", "onboard_control_sensors_present_extended"),
        X("uint32_t", "onboard_control_sensors_enabled_extended"),
        X("uint32_t", "onboard_control_sensors_health_extended")}},
      {"ATTITUDE", 30, 39,
       cat(std::vector<FieldDef>{F("uint32_t", "time_boot_ms")},
           floats({"roll", "pitch", "yaw", "rollspeed", "pitchspeed", "yawspeed"}))},
      {"LOCAL_POSITION_NED", 32, 185,
       cat(std::vector<FieldDef>{F("uint32_t", "time_boot_ms")},
           floats({"x", "y", "z", "vx", "vy", "vz"}))},
      {"COMMAND_LONG", 76, 152,
       cat(std::vector<FieldDef>{F("uint8_t", "target_system"), F("uint8_t", "target_component"),
                                 F("uint16_t", "command"), F("uint8_t", "confirmation")},
           floats({"param1", "param2", "param3", "param4", "param5", "param6", "param7"}))},
      {"COMMAND_ACK",
       77,
       143,
       {F("uint16_t", "command"), F("uint8_t", "result"), X("uint8_t", "progress"),
        X("int32_t", "result_param2"), X("uint8_t", "target_system"),
        X("uint8_t", "target_component")}},
      {"SET_POSITION_TARGET_LOCAL_NED", 84, 143,
       cat(std::vector<FieldDef>{F("uint32_t", "time_boot_ms"), F("uint8_t", "target_system"),
                                 F("uint8_t", "target_component"), F("uint8_t", "coordinate_frame"),
                                 F("uint16_t", "type_mask")},
           floats({"x", "y", "z", "vx", "vy", "vz", "afx", "afy", "afz", "yaw", "yaw_rate"}))},
      {"POSITION_TARGET_LOCAL_NED", 85, 140,
       cat(std::vector<FieldDef>{F("uint32_t", "time_boot_ms"), F("uint8_t", "coordinate_frame"),
                                 F("uint16_t", "type_mask")},
           floats({"x", "y", "z", "vx", "vy", "vz", "afx", "afy", "afz", "yaw", "yaw_rate"}))},
      {"DISTANCE_SENSOR",
       132,
       85,
       {F("uint32_t", "time_boot_ms"), F("uint16_t", "min_distance"), F("uint16_t", "max_distance"),
        F("uint16_t", "current_distance"), F("uint8_t", "type"), F("uint8_t", "id"),
        F("uint8_t", "orientation"), F("uint8_t", "covariance"), X("float", "horizontal_fov"),
        X("float", "vertical_fov"), X("float", "quaternion", 4), X("uint8_t", "signal_quality")}},
      {"BATTERY_STATUS",
       147,
       154,
       {F("uint8_t", "id"), F("uint8_t", "battery_function"), F("uint8_t", "type"),
        F("int16_t", "temperature"), F("uint16_t", "voltages", 10), F("int16_t", "current_battery"),
        F("int32_t", "current_consumed"), F("int32_t", "energy_consumed"),
        F("int8_t", "battery_remaining"), X("int32_t", "time_remaining"),
        X("uint8_t", "charge_state"), X("uint16_t", "voltages_ext", 4), X("uint8_t", "mode"),
        X("uint32_t", "fault_bitmask")}},
      {"ESC_STATUS",
       291,
       10,
       {F("uint8_t", "index"), F("uint64_t", "time_usec"), F("int32_t", "rpm", 4),
        F("float", "voltage", 4), F("float", "current", 4)}},
      {"EXTENDED_SYS_STATE", 245, 130, {F("uint8_t", "vtol_state"), F("uint8_t", "landed_state")}},
      {"STATUSTEXT",
       253,
       83,
       {F("uint8_t", "severity"), F("char", "text", 50), X("uint16_t", "id"),
        X("uint8_t", "chunk_seq")}},
      {"ODOMETRY", 331, 91,
       cat(std::vector<FieldDef>{F("uint64_t", "time_usec"), F("uint8_t", "frame_id"),
                                 F("uint8_t", "child_frame_id")},
           floats({"x", "y", "z"}), std::vector<FieldDef>{F("float", "q", 4)},
           floats({"vx", "vy", "vz", "rollspeed", "pitchspeed", "yawspeed"}),
           std::vector<FieldDef>{F("float", "pose_covariance", 21),
                                 F("float", "velocity_covariance", 21),
                                 X("uint8_t", "reset_counter"), X("uint8_t", "estimator_type"),
                                 X("int8_t", "quality")})},
  };
  return kDefs;
}

const MessageDef& def(const std::string& name) {
  for (const auto& d : definitions()) {
    if (d.name == name) return d;
  }
  throw std::runtime_error("no definition " + name);
}

// Records each visited field's element size, kind and array length (the codec's layout).
struct Shape {
  std::size_t size = 0;
  char kind = 'u';  // u unsigned, s signed, f float, c char
  int array_length = 0;
  bool operator==(const Shape&) const = default;
};

struct ShapeRecorder {
  std::vector<Shape> shapes;
  template <class T>
  static char kind_of() {
    if constexpr (std::is_same_v<T, char>) return 'c';
    if constexpr (std::is_floating_point_v<T>) return 'f';
    if constexpr (std::is_signed_v<T>) return 's';
    return 'u';
  }
  template <class T>
  requires std::is_arithmetic_v<T>
  void operator()(const T&) { shapes.push_back({sizeof(T), kind_of<T>(), 0}); }
  template <class T, std::size_t N>
  void operator()(const std::array<T, N>&) {
    shapes.push_back({sizeof(T), kind_of<T>(), static_cast<int>(N)});
  }
};

Shape shape_of(const FieldDef& f) {
  const std::string t = c_type(f.type);
  char kind = 'u';
  if (t == "char") kind = 'c';
  if (t == "float" || t == "double") kind = 'f';
  if (t.rfind("int", 0) == 0) kind = 's';
  return Shape{type_size(f.type), kind, f.array_length};
}

template <class M>
void check_message(const std::string& name) {
  SCOPED_TRACE(name);
  const MessageDef& d = def(name);
  EXPECT_EQ(M::kName, d.name);
  EXPECT_EQ(M::kId, d.id);
  const std::uint8_t computed = crc_extra_of(d);
  EXPECT_EQ(computed, d.crc_extra_published) << "recomputed CRC_EXTRA vs published";
  EXPECT_EQ(M::kCrcExtra, computed) << "codec CRC_EXTRA vs recomputed";
  EXPECT_EQ(M::kBaseLength, length_of(d, false));
  EXPECT_EQ(M::kMaxLength, length_of(d, true));
  ShapeRecorder rec;
  const M m{};
  M::visit(m, rec);
  std::vector<Shape> expected;
  for (const auto& f : wire_order(d))
    expected.push_back(shape_of(f));
  EXPECT_EQ(rec.shapes, expected) << "field types/order differ from the XML-derived wire order";
  const MessageInfo* info = find_message(M::kId);
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->crc_extra, M::kCrcExtra);
  EXPECT_EQ(info->base_length, M::kBaseLength);
  EXPECT_EQ(info->max_length, M::kMaxLength);
}

TEST(MavlinkDefinitions, BitwiseCrcMatchesTheMcrf4xxCheckValue) {
  const std::string s = "123456789";
  EXPECT_EQ(crc_bitwise(std::vector<std::uint8_t>(s.begin(), s.end())), 0x6F91);
}

TEST(MavlinkDefinitions, CrcExtraLengthsAndWireOrderOfEveryMessage) {
  check_message<Heartbeat>("HEARTBEAT");
  check_message<SysStatus>("SYS_STATUS");
  check_message<Attitude>("ATTITUDE");
  check_message<LocalPositionNed>("LOCAL_POSITION_NED");
  check_message<Odometry>("ODOMETRY");
  check_message<BatteryStatusMsg>("BATTERY_STATUS");
  check_message<ExtendedSysState>("EXTENDED_SYS_STATE");
  check_message<DistanceSensor>("DISTANCE_SENSOR");
  check_message<EscStatus>("ESC_STATUS");
  check_message<CommandLong>("COMMAND_LONG");
  check_message<CommandAck>("COMMAND_ACK");
  check_message<SetPositionTargetLocalNed>("SET_POSITION_TARGET_LOCAL_NED");
  check_message<PositionTargetLocalNed>("POSITION_TARGET_LOCAL_NED");
  check_message<StatusText>("STATUSTEXT");
  EXPECT_EQ(known_messages().size(), definitions().size());
}

TEST(MavlinkDefinitions, CrcExtraDetectsALayoutChange) {
  // The check can fail: swapping two fields of the same size changes CRC_EXTRA.
  MessageDef d = def("ATTITUDE");
  std::swap(d.fields[1], d.fields[2]);
  EXPECT_NE(crc_extra_of(d), 39);
}

// Named fields land at the offsets the XML-derived wire order gives (catches swapped fields of
// equal size, which the shape check cannot see).
template <class T>
T read_at(const std::array<std::uint8_t, 255>& p, std::size_t off) {
  T v{};
  std::memcpy(&v, p.data() + off, sizeof v);  // the test host is little endian, like MAVLink
  return v;
}

template <class M>
std::array<std::uint8_t, 255> payload_of(const M& m) {
  std::array<std::uint8_t, 255> p{};
  encode_payload<M>(m, std::span<std::uint8_t, M::kMaxLength>(p.data(), M::kMaxLength));
  return p;
}

TEST(MavlinkDefinitions, NamedFieldOffsets) {
  static_assert(std::endian::native == std::endian::little);
  {
    const MessageDef& d = def("HEARTBEAT");
    Heartbeat m;
    m.type = 11, m.autopilot = 12, m.base_mode = 13, m.custom_mode = 0x01020304U,
    m.system_status = 14, m.mavlink_version = 3;
    const auto p = payload_of(m);
    EXPECT_EQ(p[offset_of(d, "type")], 11);
    EXPECT_EQ(p[offset_of(d, "autopilot")], 12);
    EXPECT_EQ(p[offset_of(d, "base_mode")], 13);
    EXPECT_EQ(p[offset_of(d, "system_status")], 14);
    EXPECT_EQ(read_at<std::uint32_t>(p, offset_of(d, "custom_mode")), 0x01020304U);
  }
  {
    const MessageDef& d = def("SET_POSITION_TARGET_LOCAL_NED");
    SetPositionTargetLocalNed m;
    m.time_boot_ms = 77, m.x = 1, m.y = 2, m.z = 3, m.vx = 4, m.vy = 5, m.vz = 6, m.afx = 7,
    m.afy = 8, m.afz = 9, m.yaw = 10, m.yaw_rate = 11, m.type_mask = 0x0BCD, m.target_system = 21,
    m.target_component = 22, m.coordinate_frame = 23;
    const auto p = payload_of(m);
    const char* names[] = {"x", "y", "z", "vx", "vy", "vz", "afx", "afy", "afz", "yaw", "yaw_rate"};
    for (int i = 0; i < 11; ++i) {
      EXPECT_EQ(read_at<float>(p, offset_of(d, names[i])), static_cast<float>(i + 1)) << names[i];
    }
    EXPECT_EQ(read_at<std::uint32_t>(p, offset_of(d, "time_boot_ms")), 77U);
    EXPECT_EQ(read_at<std::uint16_t>(p, offset_of(d, "type_mask")), 0x0BCD);
    EXPECT_EQ(p[offset_of(d, "target_system")], 21);
    EXPECT_EQ(p[offset_of(d, "target_component")], 22);
    EXPECT_EQ(p[offset_of(d, "coordinate_frame")], 23);
  }
  {
    const MessageDef& d = def("COMMAND_LONG");
    CommandLong m;
    m.param1 = 1, m.param2 = 2, m.param3 = 3, m.param4 = 4, m.param5 = 5, m.param6 = 6,
    m.param7 = 7, m.command = 400, m.target_system = 1, m.target_component = 2, m.confirmation = 3;
    const auto p = payload_of(m);
    for (int i = 1; i <= 7; ++i) {
      EXPECT_EQ(read_at<float>(p, offset_of(d, "param" + std::to_string(i))),
                static_cast<float>(i));
    }
    EXPECT_EQ(read_at<std::uint16_t>(p, offset_of(d, "command")), 400);
    EXPECT_EQ(p[offset_of(d, "target_system")], 1);
    EXPECT_EQ(p[offset_of(d, "target_component")], 2);
    EXPECT_EQ(p[offset_of(d, "confirmation")], 3);
  }
  {
    const MessageDef& d = def("ODOMETRY");
    Odometry m;
    m.time_usec = 0x0102030405060708ULL, m.frame_id = 1, m.child_frame_id = 12, m.x = 1, m.y = 2,
    m.z = 3, m.q = {0.5F, 0.25F, 0.125F, 0.0625F}, m.vx = 4, m.vy = 5, m.vz = 6, m.rollspeed = 7,
    m.pitchspeed = 8, m.yawspeed = 9, m.reset_counter = 5, m.estimator_type = 6, m.quality = -1;
    for (int i = 0; i < 21; ++i) {
      m.pose_covariance[static_cast<std::size_t>(i)] = 100.0F + static_cast<float>(i);
      m.velocity_covariance[static_cast<std::size_t>(i)] = 200.0F + static_cast<float>(i);
    }
    const auto p = payload_of(m);
    EXPECT_EQ(read_at<std::uint64_t>(p, offset_of(d, "time_usec")), m.time_usec);
    EXPECT_EQ(p[offset_of(d, "frame_id")], 1);
    EXPECT_EQ(p[offset_of(d, "child_frame_id")], 12);
    EXPECT_EQ(read_at<float>(p, offset_of(d, "y")), 2.0F);
    EXPECT_EQ(read_at<float>(p, offset_of(d, "q") + 4), 0.25F);
    EXPECT_EQ(read_at<float>(p, offset_of(d, "vz")), 6.0F);
    EXPECT_EQ(read_at<float>(p, offset_of(d, "yawspeed")), 9.0F);
    EXPECT_EQ(read_at<float>(p, offset_of(d, "pose_covariance") + 4 * 6), 106.0F);
    EXPECT_EQ(read_at<float>(p, offset_of(d, "velocity_covariance") + 4 * 20), 220.0F);
    EXPECT_EQ(p[offset_of(d, "reset_counter")], 5);
    EXPECT_EQ(p[offset_of(d, "estimator_type")], 6);
    EXPECT_EQ(static_cast<std::int8_t>(p[offset_of(d, "quality")]), -1);
  }
  {
    const MessageDef& d = def("BATTERY_STATUS");
    BatteryStatusMsg m;
    m.id = 1, m.battery_function = 2, m.type = 3, m.temperature = -4, m.current_battery = 1234,
    m.current_consumed = 5678, m.energy_consumed = 91011, m.battery_remaining = 56,
    m.time_remaining = 600, m.charge_state = 2, m.mode = 1, m.fault_bitmask = 0x80;
    for (std::size_t i = 0; i < 10; ++i)
      m.voltages[i] = static_cast<std::uint16_t>(3000 + i);
    m.voltages_ext = {4001, 4002, 4003, 4004};
    const auto p = payload_of(m);
    EXPECT_EQ(p[offset_of(d, "id")], 1);
    EXPECT_EQ(p[offset_of(d, "battery_function")], 2);
    EXPECT_EQ(p[offset_of(d, "type")], 3);
    EXPECT_EQ(read_at<std::int16_t>(p, offset_of(d, "temperature")), -4);
    EXPECT_EQ(read_at<std::uint16_t>(p, offset_of(d, "voltages") + 2 * 9), 3009);
    EXPECT_EQ(read_at<std::int16_t>(p, offset_of(d, "current_battery")), 1234);
    EXPECT_EQ(read_at<std::int32_t>(p, offset_of(d, "current_consumed")), 5678);
    EXPECT_EQ(read_at<std::int32_t>(p, offset_of(d, "energy_consumed")), 91011);
    EXPECT_EQ(static_cast<std::int8_t>(p[offset_of(d, "battery_remaining")]), 56);
    EXPECT_EQ(read_at<std::int32_t>(p, offset_of(d, "time_remaining")), 600);
    EXPECT_EQ(p[offset_of(d, "charge_state")], 2);
    EXPECT_EQ(read_at<std::uint16_t>(p, offset_of(d, "voltages_ext") + 2 * 3), 4004);
    EXPECT_EQ(p[offset_of(d, "mode")], 1);
    EXPECT_EQ(read_at<std::uint32_t>(p, offset_of(d, "fault_bitmask")), 0x80U);
  }
  {
    const MessageDef& d = def("ESC_STATUS");
    EscStatus m;
    m.time_usec = 77, m.rpm = {1000, -2000, 3000, 4000}, m.voltage = {22.5F, 0, 0, 0},
    m.current = {0, 0, 0, 3.5F}, m.index = 4;
    const auto p = payload_of(m);
    EXPECT_EQ(p[offset_of(d, "index")], 4);
    EXPECT_EQ(read_at<std::uint64_t>(p, offset_of(d, "time_usec")), 77U);
    EXPECT_EQ(read_at<std::int32_t>(p, offset_of(d, "rpm") + 4), -2000);
    EXPECT_EQ(read_at<float>(p, offset_of(d, "voltage")), 22.5F);
    EXPECT_EQ(read_at<float>(p, offset_of(d, "current") + 12), 3.5F);
  }
  {
    const MessageDef& d = def("DISTANCE_SENSOR");
    DistanceSensor m;
    m.time_boot_ms = 9, m.min_distance = 10, m.max_distance = 4000, m.current_distance = 1234,
    m.type = 1, m.id = 2, m.orientation = 25, m.covariance = 3, m.horizontal_fov = 0.5F,
    m.vertical_fov = 0.25F, m.quaternion = {1, 0, 0, 0}, m.signal_quality = 99;
    const auto p = payload_of(m);
    EXPECT_EQ(read_at<std::uint16_t>(p, offset_of(d, "min_distance")), 10);
    EXPECT_EQ(read_at<std::uint16_t>(p, offset_of(d, "max_distance")), 4000);
    EXPECT_EQ(read_at<std::uint16_t>(p, offset_of(d, "current_distance")), 1234);
    EXPECT_EQ(p[offset_of(d, "orientation")], 25);
    EXPECT_EQ(p[offset_of(d, "covariance")], 3);
    EXPECT_EQ(read_at<float>(p, offset_of(d, "vertical_fov")), 0.25F);
    EXPECT_EQ(p[offset_of(d, "signal_quality")], 99);
  }
  {
    const MessageDef& d = def("SYS_STATUS");
    SysStatus m;
    m.load = 500, m.voltage_battery = 16000, m.current_battery = 250, m.battery_remaining = 77,
    m.drop_rate_comm = 1, m.errors_comm = 2, m.errors_count4 = 6;
    const auto p = payload_of(m);
    EXPECT_EQ(read_at<std::uint16_t>(p, offset_of(d, "voltage_battery")), 16000);
    EXPECT_EQ(read_at<std::int16_t>(p, offset_of(d, "current_battery")), 250);
    EXPECT_EQ(static_cast<std::int8_t>(p[offset_of(d, "battery_remaining")]), 77);
    EXPECT_EQ(read_at<std::uint16_t>(p, offset_of(d, "errors_count4")), 6);
  }
  {
    const MessageDef& d = def("COMMAND_ACK");
    CommandAck m;
    m.command = 176, m.result = 4, m.progress = 50, m.result_param2 = -7, m.target_system = 1,
    m.target_component = 191;
    const auto p = payload_of(m);
    EXPECT_EQ(read_at<std::uint16_t>(p, offset_of(d, "command")), 176);
    EXPECT_EQ(p[offset_of(d, "result")], 4);
    EXPECT_EQ(p[offset_of(d, "progress")], 50);
    EXPECT_EQ(read_at<std::int32_t>(p, offset_of(d, "result_param2")), -7);
    EXPECT_EQ(p[offset_of(d, "target_component")], 191);
  }
  {
    const MessageDef& d = def("EXTENDED_SYS_STATE");
    ExtendedSysState m;
    m.vtol_state = 1, m.landed_state = 2;
    const auto p = payload_of(m);
    EXPECT_EQ(p[offset_of(d, "vtol_state")], 1);
    EXPECT_EQ(p[offset_of(d, "landed_state")], 2);
  }
  {
    const MessageDef& d = def("STATUSTEXT");
    StatusText m;
    m.severity = 4, m.id = 0x0102, m.chunk_seq = 3;
    m.set_text("abc");
    const auto p = payload_of(m);
    EXPECT_EQ(p[offset_of(d, "severity")], 4);
    EXPECT_EQ(p[offset_of(d, "text") + 2], 'c');
    EXPECT_EQ(read_at<std::uint16_t>(p, offset_of(d, "id")), 0x0102);
    EXPECT_EQ(p[offset_of(d, "chunk_seq")], 3);
  }
}

}  // namespace
}  // namespace msh::mavlink
