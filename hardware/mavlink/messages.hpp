#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "hardware/mavlink/wire.hpp"

namespace msh::mavlink {

// The MAVLink messages a PX4 offboard companion uses, as defined in MAVLink's common.xml
// (message definitions of the MAVLink 2 "common" dialect). Each struct lists its fields in
// wire order (non-extension fields by element size, largest first, stable; then extensions in
// definition order) in `visit`, and carries its id, CRC_EXTRA (the checksum seed derived from
// the message's name and non-extension fields) and payload lengths without / with extensions.
// tests/hardware/mavlink_definitions_test.cpp recomputes every CRC_EXTRA and field offset from
// the definitions in XML order.

/// HEARTBEAT (0): presence, type and mode of a system; sent at 1 Hz by every component.
struct Heartbeat {
  static constexpr std::uint32_t kId = 0;
  static constexpr std::string_view kName = "HEARTBEAT";
  static constexpr std::uint8_t kCrcExtra = 50;
  static constexpr std::size_t kBaseLength = 9;
  static constexpr std::size_t kMaxLength = 9;

  std::uint32_t custom_mode = 0;     // autopilot-specific mode (PX4: see px4_modes.hpp)
  std::uint8_t type = 0;             // MAV_TYPE
  std::uint8_t autopilot = 0;        // MAV_AUTOPILOT
  std::uint8_t base_mode = 0;        // MAV_MODE_FLAG bits
  std::uint8_t system_status = 0;    // MAV_STATE
  std::uint8_t mavlink_version = 3;  // always 3 (uint8_t_mavlink_version)

  /// Visits the fields in wire order.
  template <class S, class V>
  static constexpr void visit(S& s, V& v) {
    v(s.custom_mode), v(s.type), v(s.autopilot), v(s.base_mode), v(s.system_status),
        v(s.mavlink_version);
  }
};

/// SYS_STATUS (1): onboard sensors, load, main battery, link errors.
struct SysStatus {
  static constexpr std::uint32_t kId = 1;
  static constexpr std::string_view kName = "SYS_STATUS";
  static constexpr std::uint8_t kCrcExtra = 124;
  static constexpr std::size_t kBaseLength = 31;
  static constexpr std::size_t kMaxLength = 43;

  std::uint32_t onboard_control_sensors_present = 0;  // MAV_SYS_STATUS_SENSOR bits
  std::uint32_t onboard_control_sensors_enabled = 0;
  std::uint32_t onboard_control_sensors_health = 0;
  std::uint16_t load = 0;                  // main loop load [d%]
  std::uint16_t voltage_battery = 0xFFFF;  // [mV], UINT16_MAX unknown
  std::int16_t current_battery = -1;       // [cA], -1 unknown
  std::uint16_t drop_rate_comm = 0;        // [c%]
  std::uint16_t errors_comm = 0;
  std::uint16_t errors_count1 = 0;
  std::uint16_t errors_count2 = 0;
  std::uint16_t errors_count3 = 0;
  std::uint16_t errors_count4 = 0;
  std::int8_t battery_remaining = -1;  // [%], -1 unknown
  // Extensions.
  std::uint32_t onboard_control_sensors_present_extended = 0;
  std::uint32_t onboard_control_sensors_enabled_extended = 0;
  std::uint32_t onboard_control_sensors_health_extended = 0;

  /// Visits the fields in wire order.
  template <class S, class V>
  static constexpr void visit(S& s, V& v) {
    v(s.onboard_control_sensors_present), v(s.onboard_control_sensors_enabled),
        v(s.onboard_control_sensors_health), v(s.load), v(s.voltage_battery), v(s.current_battery),
        v(s.drop_rate_comm), v(s.errors_comm), v(s.errors_count1), v(s.errors_count2),
        v(s.errors_count3), v(s.errors_count4), v(s.battery_remaining),
        v(s.onboard_control_sensors_present_extended),
        v(s.onboard_control_sensors_enabled_extended), v(s.onboard_control_sensors_health_extended);
  }
};

/// ATTITUDE (30): roll, pitch, yaw of the body (FRD) in the local NED frame.
struct Attitude {
  static constexpr std::uint32_t kId = 30;
  static constexpr std::string_view kName = "ATTITUDE";
  static constexpr std::uint8_t kCrcExtra = 39;
  static constexpr std::size_t kBaseLength = 28;
  static constexpr std::size_t kMaxLength = 28;

  std::uint32_t time_boot_ms = 0;  // [ms]
  float roll = 0.0F;               // [rad]
  float pitch = 0.0F;              // [rad]
  float yaw = 0.0F;                // [rad]
  float rollspeed = 0.0F;          // [rad/s]
  float pitchspeed = 0.0F;         // [rad/s]
  float yawspeed = 0.0F;           // [rad/s]

  /// Visits the fields in wire order.
  template <class S, class V>
  static constexpr void visit(S& s, V& v) {
    v(s.time_boot_ms), v(s.roll), v(s.pitch), v(s.yaw), v(s.rollspeed), v(s.pitchspeed),
        v(s.yawspeed);
  }
};

/// LOCAL_POSITION_NED (32): position and velocity in the local NED frame.
struct LocalPositionNed {
  static constexpr std::uint32_t kId = 32;
  static constexpr std::string_view kName = "LOCAL_POSITION_NED";
  static constexpr std::uint8_t kCrcExtra = 185;
  static constexpr std::size_t kBaseLength = 28;
  static constexpr std::size_t kMaxLength = 28;

  std::uint32_t time_boot_ms = 0;  // [ms]
  float x = 0.0F;                  // north [m]
  float y = 0.0F;                  // east [m]
  float z = 0.0F;                  // down [m]
  float vx = 0.0F;                 // [m/s]
  float vy = 0.0F;                 // [m/s]
  float vz = 0.0F;                 // [m/s]

  /// Visits the fields in wire order.
  template <class S, class V>
  static constexpr void visit(S& s, V& v) {
    v(s.time_boot_ms), v(s.x), v(s.y), v(s.z), v(s.vx), v(s.vy), v(s.vz);
  }
};

/// ODOMETRY (331): pose, velocity and their covariances (PX4: frame_id MAV_FRAME_LOCAL_NED,
/// child_frame_id MAV_FRAME_BODY_FRD, velocity in the child frame).
struct Odometry {
  static constexpr std::uint32_t kId = 331;
  static constexpr std::string_view kName = "ODOMETRY";
  static constexpr std::uint8_t kCrcExtra = 91;
  static constexpr std::size_t kBaseLength = 230;
  static constexpr std::size_t kMaxLength = 233;

  std::uint64_t time_usec = 0;                        // [us]
  float x = 0.0F;                                     // [m]
  float y = 0.0F;                                     // [m]
  float z = 0.0F;                                     // [m]
  std::array<float, 4> q = {1.0F, 0.0F, 0.0F, 0.0F};  // w, x, y, z: child to parent frame
  float vx = 0.0F;                                    // [m/s]
  float vy = 0.0F;                                    // [m/s]
  float vz = 0.0F;                                    // [m/s]
  float rollspeed = 0.0F;                             // [rad/s]
  float pitchspeed = 0.0F;                            // [rad/s]
  float yawspeed = 0.0F;                              // [rad/s]
  std::array<float, 21> pose_covariance = {};         // upper triangle of 6x6 (x y z r p y)
  std::array<float, 21> velocity_covariance = {};     // first element NaN: unknown
  std::uint8_t frame_id = 0;                          // MAV_FRAME of the pose
  std::uint8_t child_frame_id = 0;                    // MAV_FRAME of the velocity
  // Extensions.
  std::uint8_t reset_counter = 0;
  std::uint8_t estimator_type = 0;  // MAV_ESTIMATOR_TYPE
  std::int8_t quality = 0;          // [%], -1 failed, 0 unknown

  /// Visits the fields in wire order.
  template <class S, class V>
  static constexpr void visit(S& s, V& v) {
    v(s.time_usec), v(s.x), v(s.y), v(s.z), v(s.q), v(s.vx), v(s.vy), v(s.vz), v(s.rollspeed),
        v(s.pitchspeed), v(s.yawspeed), v(s.pose_covariance), v(s.velocity_covariance),
        v(s.frame_id), v(s.child_frame_id), v(s.reset_counter), v(s.estimator_type), v(s.quality);
  }
};

/// BATTERY_STATUS (147): one battery's cells, current and remaining charge.
struct BatteryStatusMsg {
  static constexpr std::uint32_t kId = 147;
  static constexpr std::string_view kName = "BATTERY_STATUS";
  static constexpr std::uint8_t kCrcExtra = 154;
  static constexpr std::size_t kBaseLength = 36;
  static constexpr std::size_t kMaxLength = 54;
  static constexpr std::uint16_t kCellUnused = 0xFFFF;

  std::int32_t current_consumed = -1;  // [mAh], -1 unknown
  std::int32_t energy_consumed = -1;   // [hJ], -1 unknown
  std::int16_t temperature = 0x7FFF;   // [cdegC], INT16_MAX unknown
  std::array<std::uint16_t, 10> voltages = {kCellUnused, kCellUnused, kCellUnused, kCellUnused,
                                            kCellUnused, kCellUnused, kCellUnused, kCellUnused,
                                            kCellUnused, kCellUnused};  // [mV]
  std::int16_t current_battery = -1;                                    // [cA], -1 unknown
  std::uint8_t id = 0;
  std::uint8_t battery_function = 0;   // MAV_BATTERY_FUNCTION
  std::uint8_t type = 0;               // MAV_BATTERY_TYPE
  std::int8_t battery_remaining = -1;  // [%], -1 unknown
  // Extensions.
  std::int32_t time_remaining = 0;                 // [s], 0 unknown
  std::uint8_t charge_state = 0;                   // MAV_BATTERY_CHARGE_STATE
  std::array<std::uint16_t, 4> voltages_ext = {};  // cells 11..14 [mV], 0 not present
  std::uint8_t mode = 0;                           // MAV_BATTERY_MODE
  std::uint32_t fault_bitmask = 0;                 // MAV_BATTERY_FAULT

  /// Visits the fields in wire order.
  template <class S, class V>
  static constexpr void visit(S& s, V& v) {
    v(s.current_consumed), v(s.energy_consumed), v(s.temperature), v(s.voltages),
        v(s.current_battery), v(s.id), v(s.battery_function), v(s.type), v(s.battery_remaining),
        v(s.time_remaining), v(s.charge_state), v(s.voltages_ext), v(s.mode), v(s.fault_bitmask);
  }
};

/// EXTENDED_SYS_STATE (245): VTOL state and the land detector's landed state.
struct ExtendedSysState {
  static constexpr std::uint32_t kId = 245;
  static constexpr std::string_view kName = "EXTENDED_SYS_STATE";
  static constexpr std::uint8_t kCrcExtra = 130;
  static constexpr std::size_t kBaseLength = 2;
  static constexpr std::size_t kMaxLength = 2;

  std::uint8_t vtol_state = 0;    // MAV_VTOL_STATE
  std::uint8_t landed_state = 0;  // MAV_LANDED_STATE

  /// Visits the fields in wire order.
  template <class S, class V>
  static constexpr void visit(S& s, V& v) {
    v(s.vtol_state), v(s.landed_state);
  }
};

/// DISTANCE_SENSOR (132): one range finder reading.
struct DistanceSensor {
  static constexpr std::uint32_t kId = 132;
  static constexpr std::string_view kName = "DISTANCE_SENSOR";
  static constexpr std::uint8_t kCrcExtra = 85;
  static constexpr std::size_t kBaseLength = 14;
  static constexpr std::size_t kMaxLength = 39;

  std::uint32_t time_boot_ms = 0;      // [ms]
  std::uint16_t min_distance = 0;      // [cm]
  std::uint16_t max_distance = 0;      // [cm]
  std::uint16_t current_distance = 0;  // [cm]
  std::uint8_t type = 0;               // MAV_DISTANCE_SENSOR
  std::uint8_t id = 0;
  std::uint8_t orientation = 0;  // MAV_SENSOR_ORIENTATION (25 = downward)
  std::uint8_t covariance = 0;   // [cm^2], UINT8_MAX unknown
  // Extensions.
  float horizontal_fov = 0.0F;           // [rad]
  float vertical_fov = 0.0F;             // [rad]
  std::array<float, 4> quaternion = {};  // sensor orientation, all 0 = unknown
  std::uint8_t signal_quality = 0;       // [%], 0 unknown

  /// Visits the fields in wire order.
  template <class S, class V>
  static constexpr void visit(S& s, V& v) {
    v(s.time_boot_ms), v(s.min_distance), v(s.max_distance), v(s.current_distance), v(s.type),
        v(s.id), v(s.orientation), v(s.covariance), v(s.horizontal_fov), v(s.vertical_fov),
        v(s.quaternion), v(s.signal_quality);
  }
};

/// ESC_STATUS (291): the speed, voltage and current of four ESCs (motor order), from `index`.
struct EscStatus {
  static constexpr std::uint32_t kId = 291;
  static constexpr std::string_view kName = "ESC_STATUS";
  static constexpr std::uint8_t kCrcExtra = 10;
  static constexpr std::size_t kBaseLength = 57;
  static constexpr std::size_t kMaxLength = 57;

  std::uint64_t time_usec = 0;           // [us]
  std::array<std::int32_t, 4> rpm = {};  // [rpm], negative for reverse rotation
  std::array<float, 4> voltage = {};     // [V]
  std::array<float, 4> current = {};     // [A]
  std::uint8_t index = 0;                // first ESC of this message: 0, 4, 8, ...

  /// Visits the fields in wire order.
  template <class S, class V>
  static constexpr void visit(S& s, V& v) {
    v(s.time_usec), v(s.rpm), v(s.voltage), v(s.current), v(s.index);
  }
};

/// COMMAND_LONG (76): a command with seven float parameters, answered by COMMAND_ACK.
struct CommandLong {
  static constexpr std::uint32_t kId = 76;
  static constexpr std::string_view kName = "COMMAND_LONG";
  static constexpr std::uint8_t kCrcExtra = 152;
  static constexpr std::size_t kBaseLength = 33;
  static constexpr std::size_t kMaxLength = 33;

  float param1 = 0.0F;
  float param2 = 0.0F;
  float param3 = 0.0F;
  float param4 = 0.0F;
  float param5 = 0.0F;
  float param6 = 0.0F;
  float param7 = 0.0F;
  std::uint16_t command = 0;  // MAV_CMD
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t confirmation = 0;  // 0 first transmission, +1 per retransmission

  /// Visits the fields in wire order.
  template <class S, class V>
  static constexpr void visit(S& s, V& v) {
    v(s.param1), v(s.param2), v(s.param3), v(s.param4), v(s.param5), v(s.param6), v(s.param7),
        v(s.command), v(s.target_system), v(s.target_component), v(s.confirmation);
  }
};

/// COMMAND_ACK (77): the result of a command.
struct CommandAck {
  static constexpr std::uint32_t kId = 77;
  static constexpr std::string_view kName = "COMMAND_ACK";
  static constexpr std::uint8_t kCrcExtra = 143;
  static constexpr std::size_t kBaseLength = 3;
  static constexpr std::size_t kMaxLength = 10;

  std::uint16_t command = 0;  // MAV_CMD
  std::uint8_t result = 0;    // MAV_RESULT
  // Extensions.
  std::uint8_t progress = 0;  // [%] with MAV_RESULT_IN_PROGRESS
  std::int32_t result_param2 = 0;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;

  /// Visits the fields in wire order.
  template <class S, class V>
  static constexpr void visit(S& s, V& v) {
    v(s.command), v(s.result), v(s.progress), v(s.result_param2), v(s.target_system),
        v(s.target_component);
  }
};

/// SET_POSITION_TARGET_LOCAL_NED (84): an offboard setpoint (position / velocity / yaw).
struct SetPositionTargetLocalNed {
  static constexpr std::uint32_t kId = 84;
  static constexpr std::string_view kName = "SET_POSITION_TARGET_LOCAL_NED";
  static constexpr std::uint8_t kCrcExtra = 143;
  static constexpr std::size_t kBaseLength = 53;
  static constexpr std::size_t kMaxLength = 53;

  std::uint32_t time_boot_ms = 0;  // [ms]
  float x = 0.0F;                  // [m]
  float y = 0.0F;                  // [m]
  float z = 0.0F;                  // [m]
  float vx = 0.0F;                 // [m/s]
  float vy = 0.0F;                 // [m/s]
  float vz = 0.0F;                 // [m/s]
  float afx = 0.0F;                // [m/s^2]
  float afy = 0.0F;                // [m/s^2]
  float afz = 0.0F;                // [m/s^2]
  float yaw = 0.0F;                // [rad]
  float yaw_rate = 0.0F;           // [rad/s]
  std::uint16_t type_mask = 0;     // POSITION_TARGET_TYPEMASK: set bits are ignored
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t coordinate_frame = 0;  // MAV_FRAME

  /// Visits the fields in wire order.
  template <class S, class V>
  static constexpr void visit(S& s, V& v) {
    v(s.time_boot_ms), v(s.x), v(s.y), v(s.z), v(s.vx), v(s.vy), v(s.vz), v(s.afx), v(s.afy),
        v(s.afz), v(s.yaw), v(s.yaw_rate), v(s.type_mask), v(s.target_system),
        v(s.target_component), v(s.coordinate_frame);
  }
};

/// POSITION_TARGET_LOCAL_NED (85): the setpoint the flight controller is following.
struct PositionTargetLocalNed {
  static constexpr std::uint32_t kId = 85;
  static constexpr std::string_view kName = "POSITION_TARGET_LOCAL_NED";
  static constexpr std::uint8_t kCrcExtra = 140;
  static constexpr std::size_t kBaseLength = 51;
  static constexpr std::size_t kMaxLength = 51;

  std::uint32_t time_boot_ms = 0;     // [ms]
  float x = 0.0F;                     // [m]
  float y = 0.0F;                     // [m]
  float z = 0.0F;                     // [m]
  float vx = 0.0F;                    // [m/s]
  float vy = 0.0F;                    // [m/s]
  float vz = 0.0F;                    // [m/s]
  float afx = 0.0F;                   // [m/s^2]
  float afy = 0.0F;                   // [m/s^2]
  float afz = 0.0F;                   // [m/s^2]
  float yaw = 0.0F;                   // [rad]
  float yaw_rate = 0.0F;              // [rad/s]
  std::uint16_t type_mask = 0;        // POSITION_TARGET_TYPEMASK
  std::uint8_t coordinate_frame = 0;  // MAV_FRAME

  /// Visits the fields in wire order.
  template <class S, class V>
  static constexpr void visit(S& s, V& v) {
    v(s.time_boot_ms), v(s.x), v(s.y), v(s.z), v(s.vx), v(s.vy), v(s.vz), v(s.afx), v(s.afy),
        v(s.afz), v(s.yaw), v(s.yaw_rate), v(s.type_mask), v(s.coordinate_frame);
  }
};

/// STATUSTEXT (253): a human-readable status message (not NUL-terminated when 50 long).
struct StatusText {
  static constexpr std::uint32_t kId = 253;
  static constexpr std::string_view kName = "STATUSTEXT";
  static constexpr std::uint8_t kCrcExtra = 83;
  static constexpr std::size_t kBaseLength = 51;
  static constexpr std::size_t kMaxLength = 54;

  std::uint8_t severity = 0;  // MAV_SEVERITY
  std::array<char, 50> text = {};
  // Extensions.
  std::uint16_t id = 0;  // chunk group id, 0 single message
  std::uint8_t chunk_seq = 0;

  /// Visits the fields in wire order.
  template <class S, class V>
  static constexpr void visit(S& s, V& v) {
    v(s.severity), v(s.text), v(s.id), v(s.chunk_seq);
  }

  /// The text up to the first NUL (or all 50 characters).
  [[nodiscard]] std::string text_string() const;
  /// Sets the text, cut at 50 characters.
  void set_text(std::string_view value);
};

/// What the parser needs to know of a message id.
struct MessageInfo {
  std::uint32_t id = 0;
  std::uint8_t crc_extra = 0;
  std::uint8_t base_length = 0;  // payload bytes without extensions (a MAVLink 1 frame's length)
  std::uint8_t max_length = 0;   // payload bytes with extensions
  std::string_view name;
};

/// The messages this codec knows, ordered by id.
[[nodiscard]] std::span<const MessageInfo> known_messages();
/// The entry for `id`, or nullptr when this codec does not know the message.
[[nodiscard]] const MessageInfo* find_message(std::uint32_t id);

/// Serialises M into `out` (M::kMaxLength bytes, wire order, little endian).
template <class M>
constexpr void encode_payload(const M& message, std::span<std::uint8_t, M::kMaxLength> out) {
  wire::Writer w{out.data()};
  M::visit(message, w);
}

/// Deserialises M from `payload`; bytes beyond payload.size() read as zero (MAVLink 2's
/// zero-extension of truncated payloads). Extra bytes beyond M::kMaxLength are ignored.
template <class M>
constexpr M decode_payload(std::span<const std::uint8_t> payload) {
  std::array<std::uint8_t, M::kMaxLength> full{};
  for (std::size_t i = 0; i < full.size() && i < payload.size(); ++i)
    full[i] = payload[i];
  M m{};
  wire::Reader r{full.data()};
  M::visit(m, r);
  return m;
}

static_assert(wire::payload_size<Heartbeat>() == Heartbeat::kMaxLength);
static_assert(wire::payload_size<SysStatus>() == SysStatus::kMaxLength);
static_assert(wire::payload_size<Attitude>() == Attitude::kMaxLength);
static_assert(wire::payload_size<LocalPositionNed>() == LocalPositionNed::kMaxLength);
static_assert(wire::payload_size<Odometry>() == Odometry::kMaxLength);
static_assert(wire::payload_size<BatteryStatusMsg>() == BatteryStatusMsg::kMaxLength);
static_assert(wire::payload_size<ExtendedSysState>() == ExtendedSysState::kMaxLength);
static_assert(wire::payload_size<DistanceSensor>() == DistanceSensor::kMaxLength);
static_assert(wire::payload_size<EscStatus>() == EscStatus::kMaxLength);
static_assert(wire::payload_size<CommandLong>() == CommandLong::kMaxLength);
static_assert(wire::payload_size<CommandAck>() == CommandAck::kMaxLength);
static_assert(wire::payload_size<SetPositionTargetLocalNed>() ==
              SetPositionTargetLocalNed::kMaxLength);
static_assert(wire::payload_size<PositionTargetLocalNed>() == PositionTargetLocalNed::kMaxLength);
static_assert(wire::payload_size<StatusText>() == StatusText::kMaxLength);

}  // namespace msh::mavlink
