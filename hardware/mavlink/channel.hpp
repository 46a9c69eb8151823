#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "hardware/mavlink/frame.hpp"
#include "hardware/mavlink/parser.hpp"
#include "hardware/mavlink/transport.hpp"

namespace msh::mavlink {

/// One MAVLink system/component on a transport: frames outgoing messages with its ids and a
/// running sequence number, and parses incoming bytes. Both ends use it: the PX4 Connector
/// (msh-voxl2) and the simulator's SITL endpoint.
class Channel {
 public:
  /// Takes the transport; `system_id` / `component_id` go into every frame sent.
  Channel(std::unique_ptr<Transport> transport, std::uint8_t system_id, std::uint8_t component_id,
          ParserOptions options = {});

  /// Encodes and sends one message; false when the transport could not send it.
  template <class M>
  bool send(const M& message) {
    const EncodedFrame f = encode(message, FrameHeader{seq_, system_id_, component_id_});
    ++seq_;
    return send_frame(f);
  }
  /// Sends an already encoded frame (counts it).
  bool send_frame(const EncodedFrame& frame);

  /// Reads everything the transport has now (at most `max_reads` reads) and calls `sink` for
  /// each good frame. Returns the number of bytes read.
  std::size_t poll(const Parser::FrameSink& sink, int max_reads = 64);

  /// The transport (e.g. to ask a UdpTransport for its port).
  [[nodiscard]] Transport& transport() { return *transport_; }
  /// Parser counters.
  [[nodiscard]] const ParserStats& stats() const { return parser_.stats(); }
  /// Frames sent / that could not be sent.
  [[nodiscard]] std::uint64_t frames_sent() const { return frames_sent_; }
  [[nodiscard]] std::uint64_t send_failures() const { return send_failures_; }
  [[nodiscard]] std::uint8_t system_id() const { return system_id_; }
  [[nodiscard]] std::uint8_t component_id() const { return component_id_; }

 private:
  std::unique_ptr<Transport> transport_;
  std::uint8_t system_id_ = 0;
  std::uint8_t component_id_ = 0;
  std::uint8_t seq_ = 0;
  Parser parser_;
  std::vector<std::uint8_t> rx_;  // one read's worth (a whole UDP datagram)
  std::uint64_t frames_sent_ = 0;
  std::uint64_t send_failures_ = 0;
};

}  // namespace msh::mavlink
