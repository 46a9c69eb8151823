#pragma once
#include <cstdint>
#include <string>

#include "hardware/mavlink/transport.hpp"

namespace msh::mavlink {

/// A serial port link (the VOXL2 reaches the Pixhawk over a UART or UART-to-USB adapter).
struct SerialConfig {
  std::string device;           // e.g. /dev/ttyUSB0, /dev/ttyHS1
  std::uint32_t baud = 921600;  // PX4's TELEM2 default for a companion link is 921600
};

/// MAVLink over a serial port: termios raw mode (8N1, no flow control, no echo), non-blocking.
class SerialTransport final : public Transport {
 public:
  /// Opens and configures the port; throws TransportError naming the device on failure or for
  /// a baud rate termios does not know.
  explicit SerialTransport(const SerialConfig& config);
  ~SerialTransport() override;

  bool write(std::span<const std::uint8_t> bytes) override;
  std::size_t read(std::span<std::uint8_t> buffer) override;
  [[nodiscard]] std::string describe() const override;

 private:
  SerialConfig config_;
  int fd_ = -1;
};

}  // namespace msh::mavlink
