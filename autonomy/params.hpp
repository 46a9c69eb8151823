#pragma once
#include "config/input_error.hpp"
#include "config/reader.hpp"
// ParameterServer: the autonomy's typed configuration (the paper's "ParameterServer").
//
// Modules declare their parameters with a default, a range and a one-line description
// (`declare<T>(name, default, min, max, doc)`), usually from a static
// `declare_parameters(ParameterServer*)`. Values are then overridden from YAML files, where
// nested maps are flattened to dotted names:
//
//   healthguard:
//     battery:
//       soc_low: {trip: 0.25}     # -> healthguard.battery.soc_low.trip
//   healthguard.link.heartbeat_age.trip: 2.0   # dotted keys work too
//
// Values are read by the config reader's scalar policy (config/reader.hpp: YAML 1.2 booleans
// true/false only, decimal numbers, quoted scalars are strings). Unknown keys, wrong types and
// out-of-range values are errors reported as
// `file:line:col: parameter 'x': what` (1-based line and column). A file with any error changes
// nothing (all errors are collected and thrown together in one ParamError).
//
// Modules read their values once at init (get<T>(name), or a ParamHandle<T> for O(1) reads)
// and keep them in their own config struct; nothing reads parameters per tick by name.
#include <cstddef>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

namespace msh::autonomy {

/// The value types a parameter can have.
enum class ParamType : std::uint8_t { kBool, kInt, kDouble, kString, kDoubleVector };

/// Name of a ParamType as used in error messages ("bool", "int", "double", "string",
/// "double list").
[[nodiscard]] const char* param_type_name(ParamType type);

/// A parameter value (index order matches ParamType).
using ParamValue = std::variant<bool, std::int64_t, double, std::string, std::vector<double>>;

/// Bad parameter input (YAML syntax, unknown key, wrong type, out of range). what() holds all
/// messages, one per line; errors() gives them one by one.
class ParamError : public msh::config::InputError {
 public:
  /// Builds the error from its messages (each `file:line:col: parameter 'x': ...`).
  explicit ParamError(std::vector<std::string> errors);
  /// The individual messages, in file order.
  [[nodiscard]] const std::vector<std::string>& errors() const { return errors_; }

 private:
  std::vector<std::string> errors_;
};

/// O(1) typed access to one declared parameter (an index into the server's table).
template <typename T>
struct ParamHandle {
  std::size_t index = 0;
};

/// Typed parameters with defaults, ranges and documentation, loaded from YAML.
///
/// Not thread-safe for writes; concurrent const reads are fine. Declaring the same name twice,
/// or a name that is a dotted prefix of another ("a.b" and "a.b.c"), is a programming error
/// (std::logic_error). get<T> of an undeclared name or of the wrong type is std::logic_error.
class ParameterServer {
 public:
  /// One declared parameter and its effective value.
  struct Entry {
    std::string name;
    ParamType type = ParamType::kDouble;
    ParamValue value;
    ParamValue default_value;
    double min = 0.0;        // inclusive lower bound for int/double/each list element
    double max = 0.0;        // inclusive upper bound
    bool has_range = false;  // false for bool/string or when declared without a range
    std::string doc;
    std::string origin = "default";  // "default", "file:line:col" or "set"
  };

  /// Maps a C++ type to the stored type (int/long -> int64, float -> double, const char* ->
  /// string); `kType` is its ParamType.
  template <typename T, typename = void>
  struct Stored;

  ParameterServer() = default;

  /// Declares a bool or string parameter (no range). T = bool, std::string (or const char*).
  template <typename T>
  ParamHandle<typename ParameterServer::Stored<T>::type> declare(std::string_view name,
                                                                 T default_value,
                                                                 std::string_view doc);

  /// Declares an int64 / double parameter, or a double list with a per-element range, with
  /// inclusive bounds [min, max]. Throws std::logic_error if the default is out of range.
  template <typename T, typename B>
  ParamHandle<typename ParameterServer::Stored<T>::type> declare(std::string_view name,
                                                                 T default_value, B min, B max,
                                                                 std::string_view doc);

  /// True if `name` was declared.
  [[nodiscard]] bool has(std::string_view name) const;

  /// Handle for a declared parameter of type T (std::logic_error if absent / other type).
  template <typename T>
  [[nodiscard]] ParamHandle<T> handle(std::string_view name) const;

  /// Effective value by name (std::logic_error if absent / other type). O(log n).
  template <typename T>
  [[nodiscard]] const T& get(std::string_view name) const;

  /// Effective value by handle. O(1).
  template <typename T>
  [[nodiscard]] const T& get(ParamHandle<T> handle) const {
    return std::get<T>(entries_[handle.index].value);
  }

  /// Sets a value programmatically (range-checked; std::invalid_argument on violation).
  template <typename T>
  void set(std::string_view name, const T& value);

  /// Loads overrides from a YAML file. Throws ParamError (nothing applied) on any error,
  /// including a missing/unreadable file or a YAML syntax error.
  void load_yaml_file(const std::string& path);

  /// Loads overrides from YAML text; `source_name` is used in messages in place of a path.
  void load_yaml_string(std::string_view yaml, std::string_view source_name);

  /// Loads overrides from a map of a document read with the config reader (e.g. a scenario's
  /// `autonomy.params`); messages name the document's file and places. Throws ParamError.
  void load_yaml(const config::Node& root);

  /// Applies one `name=value` override (e.g. from a CLI flag), value in YAML syntax
  /// (`a.b=0.3`, `a.list=[1,2]`). Throws ParamError.
  void apply_override(std::string_view assignment);

  /// All effective values as nested YAML (sorted by name), each preceded by a `# doc` comment.
  /// Loading the dump back reproduces the same values.
  [[nodiscard]] std::string dump_yaml() const;

  /// All entries, sorted by name.
  [[nodiscard]] std::vector<const Entry*> entries() const;

  /// The entry for `name` (nullptr if undeclared).
  [[nodiscard]] const Entry* find(std::string_view name) const;

  /// "file:line:col" where the effective value of `name` came from ("default" / "set").
  [[nodiscard]] const std::string& origin(std::string_view name) const;

 private:
  std::size_t add(std::string_view name, ParamType type, ParamValue value, bool has_range,
                  double min, double max, std::string_view doc);
  [[nodiscard]] std::size_t index_of(std::string_view name, ParamType type) const;
  void assign(std::size_t index, ParamValue value, std::string origin);
  [[nodiscard]] bool in_range(const Entry& entry, const ParamValue& value) const;
  struct Load;
  void collect(const config::Node& map, const std::string& prefix, Load* load) const;
  void collect_value(std::size_t index, const config::Node& key, const config::Node& val,
                     Load* load) const;

  std::vector<Entry> entries_;
  std::map<std::string, std::size_t, std::less<>> by_name_;
};

// ---- template definitions --------------------------------------------------------------------

template <>
struct ParameterServer::Stored<bool> {
  using type = bool;
  static constexpr ParamType kType = ParamType::kBool;
};
template <typename T>
struct ParameterServer::Stored<
    T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>>> {
  using type = std::int64_t;
  static constexpr ParamType kType = ParamType::kInt;
};
template <typename T>
struct ParameterServer::Stored<T, std::enable_if_t<std::is_floating_point_v<T>>> {
  using type = double;
  static constexpr ParamType kType = ParamType::kDouble;
};
template <typename T>
struct ParameterServer::Stored<
    T, std::enable_if_t<std::is_convertible_v<T, std::string_view> && !std::is_arithmetic_v<T>>> {
  using type = std::string;
  static constexpr ParamType kType = ParamType::kString;
};
template <>
struct ParameterServer::Stored<std::vector<double>> {
  using type = std::vector<double>;
  static constexpr ParamType kType = ParamType::kDoubleVector;
};

template <typename T>
ParamHandle<typename ParameterServer::Stored<T>::type> ParameterServer::declare(
    std::string_view name, T default_value, std::string_view doc) {
  using S = Stored<T>;
  static_assert(S::kType == ParamType::kBool || S::kType == ParamType::kString ||
                    S::kType == ParamType::kInt || S::kType == ParamType::kDouble ||
                    S::kType == ParamType::kDoubleVector,
                "unsupported parameter type");
  ParamValue v;
  if constexpr (S::kType == ParamType::kString) {
    v = std::string(std::string_view(default_value));
  } else {
    v = static_cast<typename S::type>(default_value);
  }
  return {add(name, S::kType, std::move(v), false, 0.0, 0.0, doc)};
}

template <typename T, typename B>
ParamHandle<typename ParameterServer::Stored<T>::type> ParameterServer::declare(
    std::string_view name, T default_value, B min, B max, std::string_view doc) {
  using S = Stored<T>;
  static_assert(S::kType == ParamType::kInt || S::kType == ParamType::kDouble ||
                    S::kType == ParamType::kDoubleVector,
                "ranges apply to int, double and double-list parameters only");
  static_assert(std::is_arithmetic_v<B>, "bounds must be numbers");
  return {add(name, S::kType, ParamValue(static_cast<typename S::type>(default_value)), true,
              static_cast<double>(min), static_cast<double>(max), doc)};
}

template <typename T>
ParamHandle<T> ParameterServer::handle(std::string_view name) const {
  return {index_of(name, Stored<T>::kType)};
}

template <typename T>
const T& ParameterServer::get(std::string_view name) const {
  static_assert(std::is_same_v<typename Stored<T>::type, T>,
                "get<T>: T must be bool, std::int64_t, double, std::string or std::vector<double>");
  return std::get<T>(entries_[index_of(name, Stored<T>::kType)].value);
}

template <typename T>
void ParameterServer::set(std::string_view name, const T& value) {
  using S = Stored<T>;
  const std::size_t i = index_of(name, S::kType);
  ParamValue v;
  if constexpr (S::kType == ParamType::kString) {
    v = std::string(std::string_view(value));
  } else {
    v = static_cast<typename S::type>(value);
  }
  if (!in_range(entries_[i], v)) {
    throw std::invalid_argument("parameter '" + std::string(name) + "': value out of range");
  }
  assign(i, std::move(v), "set");
}

}  // namespace msh::autonomy
