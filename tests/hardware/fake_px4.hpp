#pragma once
// A tiny PX4 stand-in for the connector tests: a MAVLink channel on a UDP loopback port that
// acknowledges commands like PX4's commander (OFFBOARD only with a live setpoint stream; arm
// accepted, denied or left unanswered as scripted) and sends telemetry on request.
#include <memory>
#include <vector>

#include "hardware/mavlink/channel.hpp"
#include "hardware/mavlink/enums.hpp"
#include "hardware/mavlink/messages.hpp"
#include "hardware/mavlink/px4_modes.hpp"
#include "hardware/mavlink/udp_transport.hpp"

namespace msh::hardware::test {

class FakePx4 {
 public:
  FakePx4()
      : channel_(std::make_unique<mavlink::UdpTransport>(mavlink::UdpConfig{"127.0.0.1", 0, "", 0}),
                 1, 1) {}

  std::uint16_t port() {
    return static_cast<mavlink::UdpTransport&>(channel_.transport()).local_port();
  }

  // Behaviour knobs.
  int setpoints_for_offboard = 5;  // setpoints PX4 must have seen before it enters OFFBOARD
  int drop_arm_commands = 0;       // ignore this many ARM commands (lost ACKs)
  bool deny_arm = false;
  bool answer_commands = true;

  // What it saw.
  int heartbeats_from_companion = 0;
  int setpoints = 0;
  int offboard_rejections = 0;
  int setpoints_when_offboard_requested = -1;
  std::vector<mavlink::CommandLong> commands;
  mavlink::SetPositionTargetLocalNed last_setpoint;
  mavlink::Heartbeat last_companion_heartbeat;

  // Its state.
  bool armed = false;
  mavlink::Px4Mode mode = mavlink::px4_mode::kPosctl;

  void pump() {
    channel_.poll([this](const mavlink::Frame& f) { handle(f); });
  }

  void send_heartbeat() {
    mavlink::Heartbeat hb;
    hb.type = mavlink::mav_type::kQuadrotor;
    hb.autopilot = mavlink::mav_autopilot::kPx4;
    hb.base_mode = static_cast<std::uint8_t>(mavlink::mav_mode_flag::kCustomModeEnabled |
                                             (armed ? mavlink::mav_mode_flag::kSafetyArmed : 0));
    hb.custom_mode = mode.custom_mode();
    hb.system_status = mavlink::mav_state::kActive;
    channel_.send(hb);
  }

  template <class M>
  void send(const M& m) {
    channel_.send(m);
  }

  mavlink::Channel& channel() { return channel_; }

 private:
  void ack(std::uint16_t command, std::uint8_t result) {
    mavlink::CommandAck a;
    a.command = command;
    a.result = result;
    a.target_system = 1;
    a.target_component = 191;
    channel_.send(a);
  }

  void handle(const mavlink::Frame& f) {
    if (auto hb = f.as<mavlink::Heartbeat>()) {
      if (f.header.component_id == mavlink::mav_comp::kOnboardComputer) {
        ++heartbeats_from_companion;
        last_companion_heartbeat = *hb;
      }
    } else if (auto sp = f.as<mavlink::SetPositionTargetLocalNed>()) {
      ++setpoints;
      last_setpoint = *sp;
    } else if (auto cmd = f.as<mavlink::CommandLong>()) {
      commands.push_back(*cmd);
      if (!answer_commands) return;
      if (cmd->command == mavlink::mav_cmd::kDoSetMode) {
        const mavlink::Px4Mode wanted{static_cast<std::uint8_t>(cmd->param2),
                                      static_cast<std::uint8_t>(cmd->param3)};
        if (wanted == mavlink::px4_mode::kOffboard) {
          setpoints_when_offboard_requested = setpoints;
          if (setpoints < setpoints_for_offboard) {
            ++offboard_rejections;
            ack(cmd->command, mavlink::mav_result::kTemporarilyRejected);
            return;
          }
        }
        mode = wanted;
        ack(cmd->command, mavlink::mav_result::kAccepted);
        send_heartbeat();
      } else if (cmd->command == mavlink::mav_cmd::kComponentArmDisarm) {
        if (drop_arm_commands > 0) {
          --drop_arm_commands;
          return;
        }
        if (deny_arm) {
          ack(cmd->command, mavlink::mav_result::kDenied);
          return;
        }
        armed = cmd->param1 > 0.5F;
        ack(cmd->command, mavlink::mav_result::kAccepted);
        send_heartbeat();
      } else {
        ack(cmd->command, mavlink::mav_result::kUnsupported);
      }
    }
  }

  mavlink::Channel channel_;
};

}  // namespace msh::hardware::test
