#pragma once
// The one reader of YAML input (DESIGN.md "Errors and bad input"). A Node is a place in a loaded
// document that knows its file: every error it reports is an InputError whose message starts
// `file:line:col:`. Maps refuse keys their reader does not know, scalars convert with a clear
// type error, and structs whose fields are declared once (a `visit` member, in the style of
// Drake's `Serialize(Archive*)`) are read field by field:
//
//   struct Rotor {
//     double radius = 0.5;
//     int blades = 2;
//     template <class A> void visit(A& a) {
//       a("radius", &radius);
//       a("blades", &blades, config::Range{1, 8});
//     }
//   };
//   Rotor r;  config::read(node["rotor"], &r, "rotor");   // absent keys keep their defaults
//
// The same declaration refuses unknown keys (StructReader::finish) and can drive any other
// archive (a writer, a documentation dump). yaml-cpp stays behind this header.
//
// Scalars follow the YAML 1.2 core schema (docs/decisions.md): booleans are true/True/TRUE and
// false/False/FALSE only (YAML 1.1's yes/no/on/off are refused), integers are decimal, numbers
// are finite decimals, and a quoted scalar is always a string.
#include <concepts>
#include <cstdint>
#include <initializer_list>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "config/input_error.hpp"

namespace msh::config {

// ---- the scalar policy (also used by readers that collect errors instead of throwing) --------

/// YAML 1.2 core booleans: true/True/TRUE, false/False/FALSE.
[[nodiscard]] bool parse_bool(std::string_view text, bool* out);
/// A decimal integer with an optional sign.
[[nodiscard]] bool parse_int(std::string_view text, std::int64_t* out);
/// A decimal non-negative integer with an optional '+'.
[[nodiscard]] bool parse_uint(std::string_view text, std::uint64_t* out);
/// A finite decimal number (fixed or exponent form) with an optional sign.
[[nodiscard]] bool parse_double(std::string_view text, double* out);
/// YAML 1.2 core nulls: "", ~, null, Null, NULL.
[[nodiscard]] bool is_null_text(std::string_view text);

/// The whole content of a file; "path: cannot open <what>" (an InputError) when it cannot be
/// read.
[[nodiscard]] std::string read_text_file(const std::string& path, std::string_view what);

/// "file:line:col" (1-based line and column), or "file" when line is 0.
[[nodiscard]] std::string place(const std::string& file, int line, int column);

/// One node of a loaded document (a cheap handle: copies share the document).
class Node {
 public:
  /// The undefined node (a key that is absent).
  Node();

  /// Loads a file; a missing file or a syntax error is an InputError at file(:line:col).
  static Node load_file(const std::string& path);
  /// Parses text; `file` names it in every message.
  static Node parse(std::string_view text, const std::string& file);

  /// False for an absent key (the undefined node).
  [[nodiscard]] bool defined() const;
  explicit operator bool() const { return defined(); }
  [[nodiscard]] bool is_null() const;
  [[nodiscard]] bool is_map() const;
  [[nodiscard]] bool is_list() const;
  [[nodiscard]] bool is_scalar() const;
  /// A scalar written in quotes (always a string).
  [[nodiscard]] bool is_quoted() const;
  /// "a map", "a list", "a scalar", "a quoted string", "nothing (null)" or "an undefined node".
  [[nodiscard]] const char* kind() const;
  /// A scalar's text ("" for anything else).
  [[nodiscard]] const std::string& text() const;
  /// Entries of a map or items of a list (0 for anything else).
  [[nodiscard]] std::size_t size() const;

  /// A map's value for `key`; the undefined node when absent or when this is not a map.
  [[nodiscard]] Node operator[](std::string_view key) const;
  /// A list's item `i`; the undefined node when out of range.
  [[nodiscard]] Node operator[](std::size_t i) const;
  /// A list's items in order (empty for anything else).
  [[nodiscard]] std::vector<Node> items() const;
  /// A map's (key, value) pairs in document order (empty for anything else).
  [[nodiscard]] std::vector<std::pair<Node, Node>> entries() const;

  [[nodiscard]] const std::string& file() const;
  /// 1-based position; 0 when unknown (an undefined node).
  [[nodiscard]] int line() const;
  [[nodiscard]] int column() const;
  /// "file:line:col" of this node, or "file" when it has no position.
  [[nodiscard]] std::string where() const;
  /// Throws InputError "file:line:col: message" at this node.
  [[noreturn]] void fail(const std::string& message) const;

  /// Requires a map whose keys are all in `allowed` ("what: unknown key 'k' (allowed: ...)"),
  /// each given once ("what: duplicate key 'k'").
  void require_map(std::string_view what, std::initializer_list<std::string_view> allowed) const;
  /// Requires a map whose keys (any) are each given once.
  void require_unique_keys(std::string_view what) const;
  /// Requires a list ("what: expected a list").
  void require_list(std::string_view what) const;

  /// The scalar converted to T (bool, an integer type, double, std::string), or an error
  /// naming `what`: "what: expected a scalar" / "what: cannot read 'x' as a number".
  template <typename T>
  [[nodiscard]] T as(std::string_view what) const;
  /// map[key] converted, or `fallback` when the key is absent.
  template <typename T>
  [[nodiscard]] T get(std::string_view key, T fallback) const {
    const Node n = (*this)[key];
    return n ? n.as<T>(key) : fallback;
  }
  /// map[key] converted; "missing required key 'key'" (at this map) when absent.
  template <typename T>
  [[nodiscard]] T need(std::string_view key) const {
    return required(key).as<T>(key);
  }
  /// map[key]; "missing required key 'key'" (at this map) when absent.
  [[nodiscard]] Node required(std::string_view key) const;
  /// map[key] as a number in [lo, hi], or `fallback` when absent.
  [[nodiscard]] double number_in(std::string_view key, double fallback, double lo, double hi) const;
  /// This map emitted as YAML text, with its `key` set to the scalar `value` (added when
  /// absent): e.g. a copy of a file with a path in it made absolute.
  [[nodiscard]] std::string emit_with(std::string_view key, const std::string& value) const;
  /// The scalar names a file, relative to this document's directory unless absolute: its
  /// canonical path, or an error here when it does not exist.
  [[nodiscard]] std::string existing_file(std::string_view what) const;

 private:
  struct Data;
  explicit Node(std::shared_ptr<const Data> data);
  [[noreturn]] void type_error(std::string_view what, const char* type) const;
  std::shared_ptr<const Data> d_;
};

// ---- reading values and structs -----------------------------------------------------------

/// An inclusive range a field's value must lie in.
struct Range {
  double lo;
  double hi;
};

/// A list of exactly `count` numbers into out[0..count) (a vector type's Codec), or
/// "what: expected <shape>" (e.g. "[x, y, z]").
void read_numbers(const Node& node, double* out, std::size_t count, const std::string& what,
                  const char* shape);

/// Specialise to read a type the library does not know (e.g. an Eigen vector):
/// `template <> struct Codec<T> { static void read(const Node&, T*, const std::string& what); };`
template <typename T>
struct Codec;

class StructReader;

/// Types with a `template <class A> void visit(A&)` member: read as maps, field by field.
template <typename T>
concept Visitable = requires(T t, StructReader& a) {
  t.visit(a);
};

/// Where each key path ("rotor.radius") was read: for errors found after reading.
using Places = std::map<std::string, std::string>;

/// Reads `node` into *out: a type with a Codec, a struct with `visit`, a std::vector of such, or
/// a scalar. `what` names it in messages; `places`, if given, receives where each key was read.
template <typename T>
void read(const Node& node, T* out, const std::string& what, Places* places = nullptr);

/// The archive a struct's `visit` is called with when reading: each `a(key, &field)` reads the
/// key when present (absent keys keep the field's value), and finish() refuses the keys no
/// field claimed.
class StructReader {
 public:
  /// `path` prefixes the keys in messages ("rotor" -> "rotor.radius"); `places`, if given,
  /// receives where each key path was read.
  StructReader(Node map, std::string path, Places* places = nullptr);

  template <typename T>
  void operator()(const char* key, T* field) {
    if (const Node v = claim(key)) read(v, field, qualified(key), places_);
  }
  /// A number read into `field` only when in `range` ("key: v is outside [lo, hi]").
  template <typename T>
  void operator()(const char* key, T* field, Range range) {
    if (const Node v = claim(key)) {
      T value{};
      read(v, &value, qualified(key), places_);
      check_range(v, static_cast<double>(value), range, qualified(key));
      *field = value;
    }
  }
  /// Refuses any key no field claimed, and keys given twice.
  void finish() const;
  /// Claims `key` (so finish() accepts it) and returns its node (undefined when absent).
  Node claim(std::string_view key);
  [[nodiscard]] const Node& node() const { return map_; }
  [[nodiscard]] std::string qualified(std::string_view key) const;
  [[nodiscard]] Places* places() const { return places_; }

 private:
  static void check_range(const Node& v, double value, Range range, const std::string& what);
  Node map_;
  std::string path_;
  Places* places_;
  std::vector<std::string> claimed_;
};

/// Reads a map into a struct through its `visit` member (see StructReader); unknown keys are
/// errors. `path` prefixes keys in messages; `places` records where each key was read.
template <Visitable T>
void read_struct(const Node& node, T* out, const std::string& path, Places* places = nullptr) {
  if (!node.is_map()) node.fail(path.empty() ? "expected a map" : path + ": expected a map");
  StructReader r(node, path, places);
  out->visit(r);
  r.finish();
}

/// The archive that lists a struct's keys in declaration order (documentation, a writer's
/// key order): `keys_of<T>()`.
class KeyLister {
 public:
  template <typename T, typename... Options>
  void operator()(const char* key, T* /*field*/, Options... /*options*/) {
    keys_.emplace_back(key);
  }
  [[nodiscard]] const std::vector<std::string>& keys() const { return keys_; }

 private:
  std::vector<std::string> keys_;
};

/// The keys a struct's `visit` declares, in order.
template <Visitable T>
std::vector<std::string> keys_of() {
  T t{};
  KeyLister lister;
  t.visit(lister);
  return lister.keys();
}

template <typename T>
struct IsVector : std::false_type {};
template <typename T, typename A>
struct IsVector<std::vector<T, A>> : std::true_type {};

/// Types with a Codec specialisation (checked first: Eigen's matrices have a `visit` member too).
template <typename T>
concept HasCodec = requires(const Node& n, T* out, const std::string& what) {
  Codec<T>::read(n, out, what);
};

template <typename T>
void read(const Node& node, T* out, const std::string& what, Places* places) {
  if constexpr (HasCodec<T>) {
    Codec<T>::read(node, out, what);
  } else if constexpr (Visitable<T>) {
    read_struct(node, out, what, places);
  } else if constexpr (IsVector<T>::value) {
    node.require_list(what);
    out->clear();
    for (const Node& item : node.items()) {
      typename T::value_type v{};
      read(item, &v, what + "[]", places);
      out->push_back(std::move(v));
    }
  } else {
    static_assert(std::is_arithmetic_v<T> || std::is_same_v<T, std::string>,
                  "config::read: give the type a visit member or a Codec specialisation");
    *out = node.as<T>(what);
  }
}

// The explicit specialisations of Node::as, defined in reader.cpp.
template <>
bool Node::as<bool>(std::string_view what) const;
template <>
int Node::as<int>(std::string_view what) const;
template <>
std::int64_t Node::as<std::int64_t>(std::string_view what) const;
template <>
std::uint64_t Node::as<std::uint64_t>(std::string_view what) const;
template <>
double Node::as<double>(std::string_view what) const;
template <>
std::string Node::as<std::string>(std::string_view what) const;

}  // namespace msh::config
