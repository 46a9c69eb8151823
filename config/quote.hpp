#pragma once
#include <string>
#include <string_view>

namespace msh::config {

/// `s` as a double-quoted JSON string, which is also a YAML double-quoted scalar: `"` and `\`
/// escaped, newline and tab as \n and \t, the other control characters as \u00XX; all other
/// bytes (UTF-8 included) as they are.
[[nodiscard]] std::string quoted(std::string_view s);

}  // namespace msh::config
