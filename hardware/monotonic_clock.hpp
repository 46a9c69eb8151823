#pragma once
#include "autonomy/connector.hpp"

namespace msh::hardware {

/// CLOCK_MONOTONIC in nanoseconds: the Connector's clock on the vehicle (never used by the
/// simulator, whose clock is simulation time).
[[nodiscard]] autonomy::TimeNs monotonic_clock_ns();

}  // namespace msh::hardware
