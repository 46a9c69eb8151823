#include "autonomy/mission/plan_document.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>

#include "autonomy/mission/mission_parser.hpp"
#include "config/reader.hpp"

namespace msh::autonomy::plan_detail {

namespace {

constexpr double kPi = std::numbers::pi;

// ---- YAML -> JSON with marks (the config reader's document and scalar policy) ------------

json scalar_to_json(const config::Node& n) {
  const std::string& s = n.text();
  if (n.is_quoted()) return s;  // quoted: always a string
  if (config::is_null_text(s)) return nullptr;
  bool b = false;
  if (config::parse_bool(s, &b)) return b;
  std::int64_t i = 0;
  if (config::parse_int(s, &i)) return i;
  double d = 0.0;
  if (config::parse_double(s, &d)) return d;
  return s;
}

void record(const config::Node& n, const std::string& path, PlanDocument* doc) {
  if (n.line() > 0) doc->marks[path] = {n.line(), n.column()};
}

json yaml_to_json(const config::Node& n, const std::string& path, PlanDocument* doc) {
  record(n, path, doc);
  if (n.is_map()) {
    json obj = json::object();
    for (const auto& [k, v] : n.entries()) {
      const std::string key = k.is_scalar() ? k.text() : std::string("?");
      const std::string p = child(path, key);
      if (obj.contains(key)) {
        record(k, p, doc);
        doc->error(p, "duplicate key");
        continue;
      }
      obj[key] = yaml_to_json(v, p, doc);
      record(k, p + "#key", doc);
    }
    return obj;
  }
  if (n.is_list()) {
    json arr = json::array();
    std::size_t i = 0;
    for (const config::Node& item : n.items())
      arr.push_back(yaml_to_json(item, index(path, i++), doc));
    return arr;
  }
  if (n.is_scalar()) return scalar_to_json(n);
  return nullptr;
}

}  // namespace

std::string PlanDocument::where(const std::string& path) const {
  std::string p = path;
  auto it = marks.find(p);
  while (it == marks.end() && !p.empty()) {
    const auto cut = p.find_last_of(".[");
    p = cut == std::string::npos ? std::string() : p.substr(0, cut);
    it = marks.find(p);
  }
  std::string s = source;
  if (it != marks.end()) {
    s += ':' + std::to_string(it->second.first) + ':' + std::to_string(it->second.second);
  }
  return s + ": " + path;
}

void PlanDocument::error(const std::string& path, const std::string& msg) {
  errors.push_back(where(path) + ": " + msg);
}

void PlanDocument::warn(const std::string& path, const std::string& msg) {
  warnings.push_back(where(path) + ": " + msg);
}

std::string fmt(double v) {
  char buf[64];
  auto [p, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  return {buf, ec == std::errc() ? p : buf};
}

std::string child(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string index(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

double heading_to_yaw(double heading_deg) {
  double yaw = kPi / 2.0 - heading_deg * kPi / 180.0;
  yaw = std::remainder(yaw, 2.0 * kPi);
  return yaw <= -kPi ? yaw + 2.0 * kPi : yaw;
}

double yaw_to_heading(double yaw) {
  double h = 90.0 - yaw * 180.0 / kPi;
  h = std::fmod(h, 360.0);
  return h < 0.0 ? h + 360.0 : h;
}

namespace {

/// Marks only (best effort) for a JSON text: JSON is YAML 1.2 flow syntax.
void json_marks(std::string_view text, PlanDocument* doc) {
  try {
    PlanDocument scratch;
    (void)yaml_to_json(config::Node::parse(text, doc->source), "", &scratch);
    doc->marks = std::move(scratch.marks);
  } catch (const std::exception&) {
    doc->marks.clear();
  }
}

}  // namespace

void load_json(std::string_view text, PlanDocument* doc) {
  try {
    doc->root = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    // Byte offset -> line:col.
    int line = 1;
    int col = 1;
    const std::size_t end = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    for (std::size_t i = 0; i < end; ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    std::string msg = e.what();
    const auto pos = msg.find("syntax error");
    if (pos != std::string::npos) msg = msg.substr(pos);
    throw MissionError(
        {doc->source + ":" + std::to_string(line) + ":" + std::to_string(col) + ": JSON " + msg});
  } catch (const json::exception& e) {
    // A document that parses but cannot be held (a number beyond double's range: found by
    // fuzz_mission_plan); nlohmann reports no position for these.
    throw MissionError({doc->source + ": JSON " + e.what()});
  }
  json_marks(text, doc);
}

void load_yaml(std::string_view text, PlanDocument* doc) {
  config::Node n;
  try {
    n = config::Node::parse(text, doc->source);
  } catch (const config::InputError& e) {
    throw MissionError({e.what()});  // file:line:col: YAML syntax error: ...
  }
  doc->root = yaml_to_json(n, "", doc);
  if (!doc->errors.empty()) throw MissionError(doc->errors);
}

const char* kind(const json& j) {
  if (j.is_null()) return "null";
  if (j.is_boolean()) return "a bool";
  if (j.is_number()) return "a number";
  if (j.is_string()) return "a string";
  if (j.is_array()) return "a list";
  return "a map";
}

std::string shown(const json& j) {
  // Invalid UTF-8 in the input is shown as U+FFFD, not thrown (found by fuzz_mission_plan).
  std::string s = j.dump(-1, ' ', false, json::error_handler_t::replace);
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return std::string(kind(j)) + " " + s;
}

/// Reports keys of `obj` not in `allowed`.
void check_keys(PlanDocument* doc, const json& obj, const std::string& path,
                std::initializer_list<const char*> allowed) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    bool ok = false;
    for (const char* a : allowed)
      ok = ok || it.key() == a;
    if (!ok) {
      const std::string p = child(path, it.key());
      // Point at the key when we know where it is.
      auto m = doc->marks.find(p + "#key");
      if (m != doc->marks.end()) doc->marks[p] = m->second;
      doc->error(p, "unknown key");
    }
  }
}

/// Reads obj[key] as a number in range; false (with an error if required/invalid) otherwise.
bool get_number(PlanDocument* doc, const json& obj, const std::string& path, const char* key,
                bool required, const Range& r, double* out) {
  const std::string p = child(path, key);
  if (!obj.contains(key)) {
    if (required)
      doc->error(path.empty() ? std::string(key) : p,
                 "missing (expected " + std::string(r.text) + ")");
    return false;
  }
  const json& v = obj.at(key);
  if (!v.is_number()) {
    doc->error(p, std::string("expected ") + r.text + ", got " + shown(v));
    return false;
  }
  const double d = v.get<double>();
  const bool ok = std::isfinite(d) && (r.lo_open ? d > r.lo : d >= r.lo) && d <= r.hi;
  if (!ok) {
    doc->error(p, std::string("expected ") + r.text + ", got " + fmt(d));
    return false;
  }
  *out = d;
  return true;
}

bool get_string(PlanDocument* doc, const json& obj, const std::string& path, const char* key,
                bool required, std::string* out) {
  const std::string p = child(path, key);
  if (!obj.contains(key)) {
    if (required) doc->error(p, "missing (expected a string)");
    return false;
  }
  const json& v = obj.at(key);
  if (!v.is_string()) {
    doc->error(p, "expected a string, got " + shown(v));
    return false;
  }
  *out = v.get<std::string>();
  return true;
}

namespace {

/// obj[key] if it is a map (`want_map`) or a list; nullptr (with an error if required/invalid)
/// otherwise.
const json* get_container(PlanDocument* doc, const json& obj, const std::string& path,
                          const char* key, bool required, bool want_map) {
  const std::string what = want_map ? "a map" : "a list";
  const std::string p = child(path, key);
  if (!obj.contains(key)) {
    if (required) doc->error(p, "missing (expected " + what + ")");
    return nullptr;
  }
  const json& v = obj.at(key);
  if (want_map ? !v.is_object() : !v.is_array()) {
    doc->error(p, "expected " + what + ", got " + shown(v));
    return nullptr;
  }
  return &v;
}

}  // namespace

const json* get_object(PlanDocument* doc, const json& obj, const std::string& path, const char* key,
                       bool required) {
  return get_container(doc, obj, path, key, required, true);
}

const json* get_array(PlanDocument* doc, const json& obj, const std::string& path, const char* key,
                      bool required) {
  return get_container(doc, obj, path, key, required, false);
}

bool check_latlon(PlanDocument* doc, const std::string& lat_path, double lat,
                  const std::string& lon_path, double lon) {
  bool ok = true;
  if (!(lat >= -90.0 && lat <= 90.0)) {
    doc->error(lat_path, "latitude " + fmt(lat) + " out of range [-90, 90]");
    ok = false;
  }
  if (!(lon >= -180.0 && lon <= 180.0)) {
    doc->error(lon_path, "longitude " + fmt(lon) + " out of range [-180, 180]");
    ok = false;
  }
  return ok;
}

Ellipsoid ellipsoid_for(const std::string& datum) {
  return datum == "mars2000" ? Ellipsoid::mars2000() : Ellipsoid::wgs84();
}

[[noreturn]] void fail(PlanDocument* doc) {
  throw MissionError(std::move(doc->errors));
}

}  // namespace msh::autonomy::plan_detail
