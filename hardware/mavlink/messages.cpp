#include "hardware/mavlink/messages.hpp"

#include <algorithm>
#include <array>

namespace msh::mavlink {
namespace {

template <class M>
constexpr MessageInfo info_of() {
  static_assert(M::kMaxLength <= 255 && M::kBaseLength <= M::kMaxLength);
  return MessageInfo{M::kId, M::kCrcExtra, static_cast<std::uint8_t>(M::kBaseLength),
                     static_cast<std::uint8_t>(M::kMaxLength), M::kName};
}

constexpr auto make_table() {
  std::array<MessageInfo, 14> t = {
      info_of<Heartbeat>(),
      info_of<SysStatus>(),
      info_of<Attitude>(),
      info_of<LocalPositionNed>(),
      info_of<CommandLong>(),
      info_of<CommandAck>(),
      info_of<SetPositionTargetLocalNed>(),
      info_of<PositionTargetLocalNed>(),
      info_of<DistanceSensor>(),
      info_of<BatteryStatusMsg>(),
      info_of<ExtendedSysState>(),
      info_of<StatusText>(),
      info_of<Odometry>(),
      info_of<EscStatus>(),
  };
  std::sort(t.begin(), t.end(),
            [](const MessageInfo& a, const MessageInfo& b) { return a.id < b.id; });
  return t;
}

constexpr auto kTable = make_table();

}  // namespace

std::string StatusText::text_string() const {
  const auto end = std::find(text.begin(), text.end(), '\0');
  return std::string(text.begin(), end);
}

void StatusText::set_text(std::string_view value) {
  text.fill('\0');
  std::copy_n(value.begin(), std::min(value.size(), text.size()), text.begin());
}

std::span<const MessageInfo> known_messages() {
  return kTable;
}

const MessageInfo* find_message(std::uint32_t id) {
  const auto it = std::lower_bound(kTable.begin(), kTable.end(), id,
                                   [](const MessageInfo& m, std::uint32_t v) { return m.id < v; });
  if (it == kTable.end() || it->id != id) return nullptr;
  return &*it;
}

}  // namespace msh::mavlink
