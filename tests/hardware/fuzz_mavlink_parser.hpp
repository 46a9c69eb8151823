#pragma once
#include <cstddef>
#include <cstdint>

namespace msh::mavlink::fuzz {

/// Feeds `data` to fresh parsers whole, in input-chosen chunks and byte by byte; true when
/// every property holds (see fuzz_mavlink_parser.cpp).
bool check_parser(const std::uint8_t* data, std::size_t size);

}  // namespace msh::mavlink::fuzz
