#include "hardware/mavlink/channel.hpp"

#include <utility>

namespace msh::mavlink {

Channel::Channel(std::unique_ptr<Transport> transport, std::uint8_t system_id,
                 std::uint8_t component_id, ParserOptions options)
    : transport_(std::move(transport)),
      system_id_(system_id),
      component_id_(component_id),
      parser_(options),
      rx_(65536) {}

bool Channel::send_frame(const EncodedFrame& frame) {
  if (transport_->write(frame.view())) {
    ++frames_sent_;
    return true;
  }
  ++send_failures_;
  return false;
}

std::size_t Channel::poll(const Parser::FrameSink& sink, int max_reads) {
  std::size_t total = 0;
  for (int i = 0; i < max_reads; ++i) {
    const std::size_t n = transport_->read(rx_);
    if (n == 0) break;
    total += n;
    parser_.feed(std::span<const std::uint8_t>(rx_.data(), n), sink);
  }
  return total;
}

}  // namespace msh::mavlink
