#pragma once
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>

namespace msh::mavlink {

/// Little-endian field serialisation of MAVLink payloads. A message type `M` lists its fields
/// once, in wire order, in `template <class S, class V> static void visit(S& self, V& v)`;
/// the visitors below write, read or count them. Wire order is MAVLink's: the non-extension
/// fields sorted by the size of their element type (largest first, stable), then the
/// extension fields in definition order.
namespace wire {

/// Unsigned integer of the same width as T (T is an arithmetic field type).
template <class T>
using UnsignedOf = std::conditional_t<
    sizeof(T) == 1, std::uint8_t,
    std::conditional_t<sizeof(T) == 2, std::uint16_t,
                       std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>>;

/// Writes fields at increasing offsets into a buffer of at least M::kMaxLength bytes.
class Writer {
 public:
  /// Starts writing at `out[0]`.
  explicit constexpr Writer(std::uint8_t* out) : out_(out) {}

  /// Writes one scalar field, little endian.
  template <class T>
  requires std::is_arithmetic_v<T>
  constexpr void operator()(const T& value) {
    auto bits = std::bit_cast<UnsignedOf<T>>(value);
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      out_[offset_++] = static_cast<std::uint8_t>(bits & 0xFFU);
      if constexpr (sizeof(T) > 1) bits = static_cast<UnsignedOf<T>>(bits >> 8U);
    }
  }

  /// Writes an array field element by element.
  template <class T, std::size_t N>
  constexpr void operator()(const std::array<T, N>& values) {
    for (const T& v : values)
      (*this)(v);
  }

  /// Bytes written so far.
  [[nodiscard]] constexpr std::size_t offset() const { return offset_; }

 private:
  std::uint8_t* out_ = nullptr;
  std::size_t offset_ = 0;
};

/// Reads fields at increasing offsets from a (zero-extended) payload.
class Reader {
 public:
  /// Starts reading at `in[0]`.
  explicit constexpr Reader(const std::uint8_t* in) : in_(in) {}

  /// Reads one scalar field, little endian.
  template <class T>
  requires std::is_arithmetic_v<T>
  constexpr void operator()(T& value) {
    UnsignedOf<T> bits = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      bits = static_cast<UnsignedOf<T>>(bits |
                                        (static_cast<UnsignedOf<T>>(in_[offset_++]) << (8U * i)));
    }
    value = std::bit_cast<T>(bits);
  }

  /// Reads an array field element by element.
  template <class T, std::size_t N>
  constexpr void operator()(std::array<T, N>& values) {
    for (T& v : values)
      (*this)(v);
  }

 private:
  const std::uint8_t* in_ = nullptr;
  std::size_t offset_ = 0;
};

/// Counts the bytes a message's fields occupy (checks kMaxLength at compile time).
class Counter {
 public:
  /// Counts one scalar field.
  template <class T>
  requires std::is_arithmetic_v<T>
  constexpr void operator()(const T& /*value*/) { size_ += sizeof(T); }
  /// Counts an array field.
  template <class T, std::size_t N>
  constexpr void operator()(const std::array<T, N>& /*values*/) {
    size_ += sizeof(T) * N;
  }
  /// Bytes counted.
  [[nodiscard]] constexpr std::size_t size() const { return size_; }

 private:
  std::size_t size_ = 0;
};

/// Size in bytes of all of M's fields, extensions included.
template <class M>
constexpr std::size_t payload_size() {
  const M m{};
  Counter c;
  M::visit(m, c);
  return c.size();
}

}  // namespace wire
}  // namespace msh::mavlink
