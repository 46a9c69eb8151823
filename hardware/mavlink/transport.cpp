#include "hardware/mavlink/transport.hpp"

#include <charconv>
#include <string_view>

#include "hardware/mavlink/serial_transport.hpp"
#include "hardware/mavlink/udp_transport.hpp"

namespace msh::mavlink {
namespace {

std::uint32_t parse_number(std::string_view text, std::uint32_t max, const std::string& url,
                           const char* what) {
  std::uint32_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc{} || end != text.data() + text.size() || value > max) {
    throw TransportError("link '" + url + "': bad " + what + " '" + std::string(text) + "'");
  }
  return value;
}

}  // namespace

std::unique_ptr<Transport> open_transport(const std::string& url) {
  const auto colon = url.find(':');
  if (colon == std::string::npos) {
    throw TransportError("link '" + url +
                         "': expected udp:HOST:PORT, udpin:HOST:PORT, udpout:HOST:PORT or "
                         "serial:DEVICE[:BAUD]");
  }
  const std::string scheme = url.substr(0, colon);
  const std::string rest = url.substr(colon + 1);
  if (scheme == "udp" || scheme == "udpin" || scheme == "udpout") {
    const auto c = rest.rfind(':');
    if (c == std::string::npos || c == 0) {
      throw TransportError("link '" + url + "': expected " + scheme + ":HOST:PORT");
    }
    const std::string host = rest.substr(0, c);
    const auto port = static_cast<std::uint16_t>(
        parse_number(std::string_view(rest).substr(c + 1), 65535, url, "port"));
    UdpConfig cfg;
    if (scheme == "udpout") {
      if (port == 0) throw TransportError("link '" + url + "': remote port 0");
      cfg.bind_host = (host == "localhost" || host.starts_with("127.")) ? "127.0.0.1" : "0.0.0.0";
      cfg.bind_port = 0;
      cfg.remote_host = host;
      cfg.remote_port = port;
    } else {
      cfg.bind_host = host;
      cfg.bind_port = port;
    }
    return std::make_unique<UdpTransport>(cfg);
  }
  if (scheme == "serial") {
    SerialConfig cfg;
    // DEVICE[:BAUD]: the device path holds no ':' on Linux.
    const auto c = rest.rfind(':');
    cfg.device = c == std::string::npos ? rest : rest.substr(0, c);
    if (c != std::string::npos) {
      cfg.baud = parse_number(std::string_view(rest).substr(c + 1), 4000000, url, "baud rate");
    }
    if (cfg.device.empty()) throw TransportError("link '" + url + "': no serial device");
    return std::make_unique<SerialTransport>(cfg);
  }
  throw TransportError("link '" + url + "': unknown scheme '" + scheme +
                       "' (udp, udpin, udpout, serial)");
}

}  // namespace msh::mavlink
