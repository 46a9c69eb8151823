#include "hardware/monotonic_clock.hpp"

#include <time.h>

namespace msh::hardware {

autonomy::TimeNs monotonic_clock_ns() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<autonomy::TimeNs>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace msh::hardware
