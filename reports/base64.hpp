#pragma once
#include <string>
#include <string_view>

namespace msh::reports {

/// Standard base64 (RFC 4648, alphabet A–Z a–z 0–9 + /, '=' padding, no line breaks), as used
/// in data: URIs.
std::string base64_encode(std::string_view bytes);

}  // namespace msh::reports
