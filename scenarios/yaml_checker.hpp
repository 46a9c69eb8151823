#pragma once
#include <initializer_list>
#include <string>
#include <string_view>
#include "config/input_error.hpp"

#include <yaml-cpp/yaml.h>

namespace msh::scenarios {

/// Error in a user's YAML file; what() is "file:line:col: message".
class YamlError : public msh::config::InputError {
 public:
  YamlError(const std::string& file, const YAML::Mark& mark, const std::string& message);
};

/// Strict reading of one YAML file: typed getters that report file:line:col, and maps that
/// refuse keys they do not know.
class YamlChecker {
 public:
  explicit YamlChecker(std::string file) : file_(std::move(file)) {}

  /// Parses a file; syntax errors become YamlError.
  static YAML::Node load_file(const std::string& path);

  [[nodiscard]] const std::string& file() const { return file_; }
  [[noreturn]] void fail(const YAML::Node& at, const std::string& message) const;
  /// `node` names a file, relative to this file's directory unless absolute: its canonical
  /// path, or an error at `node` when it does not exist (a path the OS refuses, too long or
  /// malformed, is reported the same way, never as a filesystem_error).
  [[nodiscard]] std::string existing_file(const YAML::Node& node, const char* what) const;
  /// Requires `node` to be a map whose keys are all in `allowed`.
  void require_map(const YAML::Node& node, std::string_view what,
                   std::initializer_list<std::string_view> allowed) const;
  /// Scalar conversion with a clear error (`what` names the key).
  template <typename T>
  T as(const YAML::Node& node, std::string_view what) const {
    if (!node.IsScalar()) fail(node, std::string(what) + ": expected a scalar");
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      fail(node, std::string(what) + ": cannot read '" + node.Scalar() + "' as " + type_name<T>());
    }
  }
  /// map[key] converted, or `fallback` when the key is absent.
  template <typename T>
  T get(const YAML::Node& map, const char* key, T fallback) const {
    const YAML::Node n = map[key];
    return n ? as<T>(n, key) : fallback;
  }
  /// map[key] converted; an error when absent.
  template <typename T>
  T need(const YAML::Node& map, const char* key) const {
    const YAML::Node n = map[key];
    if (!n) fail(map, std::string("missing required key '") + key + "'");
    return as<T>(n, key);
  }
  /// A number in [lo, hi].
  double number_in(const YAML::Node& map, const char* key, double fallback, double lo,
                   double hi) const;

 private:
  template <typename T>
  static const char* type_name() {
    if constexpr (std::is_same_v<T, bool>) return "a boolean";
    if constexpr (std::is_integral_v<T>) return "an integer";
    if constexpr (std::is_floating_point_v<T>) return "a number";
    return "a string";
  }
  std::string file_;
};

}  // namespace msh::scenarios
