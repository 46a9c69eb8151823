#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>

namespace msh::mavlink {

/// A transport could not be opened, or a link URL is malformed (the message names it).
class TransportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A non-blocking byte link to the other MAVLink system (UDP datagrams or a serial port).
/// Nothing here blocks or starts a thread: the owner polls it from its loop.
class Transport {
 public:
  Transport() = default;
  Transport(const Transport&) = delete;
  Transport& operator=(const Transport&) = delete;
  Transport(Transport&&) = delete;
  Transport& operator=(Transport&&) = delete;
  virtual ~Transport() = default;

  /// Sends `bytes` (one datagram on UDP). False when they could not be sent now (no peer
  /// yet, the kernel buffer is full, or an error); the caller drops them (MAVLink is lossy).
  virtual bool write(std::span<const std::uint8_t> bytes) = 0;
  /// Reads what is available without waiting (at most one datagram on UDP); 0 when nothing.
  virtual std::size_t read(std::span<std::uint8_t> buffer) = 0;
  /// The link as a URL (e.g. "udpin:127.0.0.1:14540", "serial:/dev/ttyUSB0:921600").
  [[nodiscard]] virtual std::string describe() const = 0;
};

/// Opens a link from a URL (pymavlink's conventions):
///   udp:HOST:PORT  or udpin:HOST:PORT   bind HOST:PORT, answer whoever sent last (a server:
///                                       `msh sitl` listens like this);
///   udpout:HOST:PORT                    send to HOST:PORT from an ephemeral port (a client:
///                                       `msh-voxl2` against `msh sitl`);
///   serial:DEVICE[:BAUD]                a serial port, raw 8N1, 921600 baud by default.
/// HOST is a numeric IPv4 address or "localhost". Throws TransportError naming the URL.
[[nodiscard]] std::unique_ptr<Transport> open_transport(const std::string& url);

}  // namespace msh::mavlink
