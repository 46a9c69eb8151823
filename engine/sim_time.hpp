#pragma once
#include <cmath>
#include <compare>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace msh::engine {

/// 128-bit integers for exact intermediate products (GCC/Clang extension).
__extension__ typedef __int128 Int128;
__extension__ typedef unsigned __int128 UInt128;

/// Simulation time: a signed 64-bit count of nanoseconds. The only clock behaviour may read.
///
/// There is no implicit conversion from or to floating point: use the named helpers, which
/// round to the nearest nanosecond so that the same literal always gives the same tick.
class SimTime {
 public:
  constexpr SimTime() = default;

  static constexpr SimTime from_ns(std::int64_t ns) { return SimTime(ns); }
  static constexpr SimTime from_us(std::int64_t us) { return SimTime(us * 1000); }
  static constexpr SimTime from_ms(std::int64_t ms) { return SimTime(ms * 1000000); }
  /// Whole seconds, exact.
  static constexpr SimTime from_whole_seconds(std::int64_t s) { return SimTime(s * 1000000000); }
  /// Seconds as a double, rounded to the nearest nanosecond; throws on NaN or overflow.
  static SimTime from_seconds(double s) {
    const double ns = std::round(s * 1e9);
    if (!std::isfinite(ns) || std::fabs(ns) > 9.2e18) {
      throw std::out_of_range("SimTime::from_seconds: value out of range");
    }
    return SimTime(static_cast<std::int64_t>(ns));
  }
  /// Period of a rate in hertz, rounded to the nearest nanosecond (use Scheduler's rate API
  /// for drift-free periodic tasks whose period is not a whole number of nanoseconds).
  static SimTime period_from_hz(double hz) {
    if (!(hz > 0.0) || !std::isfinite(hz)) {
      throw std::invalid_argument("SimTime::period_from_hz: rate must be positive");
    }
    return from_seconds(1.0 / hz);
  }
  static constexpr SimTime max() { return SimTime(std::numeric_limits<std::int64_t>::max()); }

  [[nodiscard]] constexpr std::int64_t ns() const { return ns_; }
  [[nodiscard]] constexpr double seconds() const { return static_cast<double>(ns_) * 1e-9; }

  constexpr auto operator<=>(const SimTime&) const = default;
  constexpr SimTime operator+(SimTime o) const { return SimTime(ns_ + o.ns_); }
  constexpr SimTime operator-(SimTime o) const { return SimTime(ns_ - o.ns_); }
  constexpr SimTime& operator+=(SimTime o) {
    ns_ += o.ns_;
    return *this;
  }
  constexpr SimTime& operator-=(SimTime o) {
    ns_ -= o.ns_;
    return *this;
  }
  constexpr SimTime operator*(std::int64_t k) const { return SimTime(ns_ * k); }

 private:
  constexpr explicit SimTime(std::int64_t ns) : ns_(ns) {}
  std::int64_t ns_ = 0;  // [ns]
};

}  // namespace msh::engine
