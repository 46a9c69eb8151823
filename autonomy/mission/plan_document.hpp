#pragma once
// The position-keeping reader behind the mission plan loaders (mission_parser.hpp): a YAML or
// JSON document held as JSON plus the file:line:col each value came from, the errors and
// warnings collected while reading it, and typed field access that reports into them.
// Internal to autonomy/mission.
#include <initializer_list>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "autonomy/mission/local_tangent_plane.hpp"

namespace msh::autonomy::plan_detail {

using nlohmann::json;

/// The document as JSON plus where each value came from (YAML marks, 1-based), for messages.
struct PlanDocument {
  std::string source;
  json root;
  std::map<std::string, std::pair<int, int>> marks;  // path -> (line, col)
  std::vector<std::string> errors;
  std::vector<std::string> warnings;

  /// `source:line:col: path` with the position of `path`, or of its nearest ancestor that
  /// has one (a missing key is reported at the map that lacks it).
  [[nodiscard]] std::string where(const std::string& path) const;
  void error(const std::string& path, const std::string& msg);
  void warn(const std::string& path, const std::string& msg);
};

/// `path.key` (or `key` at the root).
std::string child(const std::string& path, const std::string& key);
/// `path[i]`.
std::string index(const std::string& path, std::size_t i);

/// Shortest round-trip text of `v`.
std::string fmt(double v);
/// Compass heading [deg] (0 north, clockwise) -> ENU yaw [rad] in (-pi, pi].
double heading_to_yaw(double heading_deg);
/// ENU yaw [rad] -> compass heading [deg] in [0, 360).
double yaw_to_heading(double yaw);

/// Parses JSON text into doc->root (and its marks, best effort). Throws MissionError.
void load_json(std::string_view text, PlanDocument* doc);
/// Parses YAML text into doc->root and its marks. Throws MissionError.
void load_yaml(std::string_view text, PlanDocument* doc);

/// "null", "a bool", "a number", "a string", "a list" or "a map".
const char* kind(const json& j);
/// The kind and (shortened) text of `j`, for messages.
std::string shown(const json& j);

/// Reports keys of `obj` not in `allowed`.
void check_keys(PlanDocument* doc, const json& obj, const std::string& path,
                std::initializer_list<const char*> allowed);

struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;  // lo excluded
  const char* text = nullptr;
};
constexpr Range kPositive{0.0, std::numeric_limits<double>::infinity(), true, "a number > 0"};
constexpr Range kNonNegative{0.0, std::numeric_limits<double>::infinity(), false, "a number >= 0"};
constexpr Range kAny{-std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::infinity(), false, "a number"};
constexpr Range kHeading{-360.0, 360.0, false, "a heading in [-360, 360]"};

/// Reads obj[key] as a number in range; false (with an error if required/invalid) otherwise.
bool get_number(PlanDocument* doc, const json& obj, const std::string& path, const char* key,
                bool required, const Range& r, double* out);
/// Reads obj[key] as a string; false (with an error if required/invalid) otherwise.
bool get_string(PlanDocument* doc, const json& obj, const std::string& path, const char* key,
                bool required, std::string* out);
/// obj[key] if it is a map; nullptr (with an error if required/invalid) otherwise.
const json* get_object(PlanDocument* doc, const json& obj, const std::string& path, const char* key,
                       bool required);
/// obj[key] if it is a list; nullptr (with an error if required/invalid) otherwise.
const json* get_array(PlanDocument* doc, const json& obj, const std::string& path, const char* key,
                      bool required);

/// Checks latitude/longitude ranges, reporting each at its path.
bool check_latlon(PlanDocument* doc, const std::string& lat_path, double lat,
                  const std::string& lon_path, double lon);

/// The ellipsoid of a plan datum ("mars2000", else WGS-84).
Ellipsoid ellipsoid_for(const std::string& datum);

/// Throws MissionError with the document's errors.
[[noreturn]] void fail(PlanDocument* doc);

}  // namespace msh::autonomy::plan_detail
