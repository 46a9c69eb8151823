#pragma once
#include <string>
#include <vector>

namespace msh::config {

/// `lines` joined by '\n' (no trailing newline): the message of an error that lists several
/// problems, one a line.
[[nodiscard]] std::string join_lines(const std::vector<std::string>& lines);

}  // namespace msh::config
