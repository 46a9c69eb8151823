#include "autonomy/mission/mission_parser.hpp"

#include <charconv>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "autonomy/mission/local_tangent_plane.hpp"
#include "config/reader.hpp"

namespace msh::autonomy {

namespace {

using nlohmann::json;

constexpr double kPi = std::numbers::pi;

std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) {
    if (!out.empty()) out += '\n';
    out += l;
  }
  return out;
}

std::string fmt(double v) {
  char buf[64];
  auto [p, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  return {buf, ec == std::errc() ? p : buf};
}

/// Compass heading [deg] (0 north, clockwise) -> ENU yaw [rad] in (-pi, pi].
double heading_to_yaw(double heading_deg) {
  double yaw = kPi / 2.0 - heading_deg * kPi / 180.0;
  yaw = std::remainder(yaw, 2.0 * kPi);
  return yaw <= -kPi ? yaw + 2.0 * kPi : yaw;
}

/// ENU yaw [rad] -> compass heading [deg] in [0, 360).
double yaw_to_heading(double yaw) {
  double h = 90.0 - yaw * 180.0 / kPi;
  h = std::fmod(h, 360.0);
  return h < 0.0 ? h + 360.0 : h;
}

/// The document as JSON plus where each value came from (YAML marks, 1-based), for messages.
struct Doc {
  std::string source;
  json root;
  std::map<std::string, std::pair<int, int>> marks;  // path -> (line, col)
  std::vector<std::string> errors;
  std::vector<std::string> warnings;

  /// `source:line:col: path` with the position of `path`, or of its nearest ancestor that
  /// has one (a missing key is reported at the map that lacks it).
  std::string where(const std::string& path) const {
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
  void error(const std::string& path, const std::string& msg) {
    errors.push_back(where(path) + ": " + msg);
  }
  void warn(const std::string& path, const std::string& msg) {
    warnings.push_back(where(path) + ": " + msg);
  }
};

std::string child(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}
std::string index(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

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

void record(const config::Node& n, const std::string& path, Doc* doc) {
  if (n.line() > 0) doc->marks[path] = {n.line(), n.column()};
}

json yaml_to_json(const config::Node& n, const std::string& path, Doc* doc) {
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

/// Marks only (best effort) for a JSON text: JSON is YAML 1.2 flow syntax.
void json_marks(std::string_view text, Doc* doc) {
  try {
    Doc scratch;
    (void)yaml_to_json(config::Node::parse(text, doc->source), "", &scratch);
    doc->marks = std::move(scratch.marks);
  } catch (const std::exception&) {
    doc->marks.clear();
  }
}

void load_json(std::string_view text, Doc* doc) {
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

void load_yaml(std::string_view text, Doc* doc) {
  config::Node n;
  try {
    n = config::Node::parse(text, doc->source);
  } catch (const config::InputError& e) {
    throw MissionError({e.what()});  // file:line:col: YAML syntax error: ...
  }
  doc->root = yaml_to_json(n, "", doc);
  if (!doc->errors.empty()) throw MissionError(doc->errors);
}

// ---- typed field access -------------------------------------------------------------------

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
void check_keys(Doc* doc, const json& obj, const std::string& path,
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

/// Reads obj[key] as a number in range; false (with an error if required/invalid) otherwise.
bool get_number(Doc* doc, const json& obj, const std::string& path, const char* key, bool required,
                const Range& r, double* out) {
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

bool get_string(Doc* doc, const json& obj, const std::string& path, const char* key, bool required,
                std::string* out) {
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

const json* get_object(Doc* doc, const json& obj, const std::string& path, const char* key,
                       bool required) {
  const std::string p = child(path, key);
  if (!obj.contains(key)) {
    if (required) doc->error(p, "missing (expected a map)");
    return nullptr;
  }
  const json& v = obj.at(key);
  if (!v.is_object()) {
    doc->error(p, "expected a map, got " + shown(v));
    return nullptr;
  }
  return &v;
}

const json* get_array(Doc* doc, const json& obj, const std::string& path, const char* key,
                      bool required) {
  const std::string p = child(path, key);
  if (!obj.contains(key)) {
    if (required) doc->error(p, "missing (expected a list)");
    return nullptr;
  }
  const json& v = obj.at(key);
  if (!v.is_array()) {
    doc->error(p, "expected a list, got " + shown(v));
    return nullptr;
  }
  return &v;
}

bool check_latlon(Doc* doc, const std::string& lat_path, double lat, const std::string& lon_path,
                  double lon) {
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

[[noreturn]] void fail(Doc* doc) {
  throw MissionError(std::move(doc->errors));
}

// ---- our format -----------------------------------------------------------------------------

std::optional<Condition> parse_condition(Doc* doc, const json& obj, const std::string& path) {
  check_keys(doc, obj, path, {"key", "op", "value"});
  Condition c;
  std::string op = "==";
  bool ok = get_string(doc, obj, path, "key", true, &c.key);
  if (ok && c.key.empty()) {
    doc->error(child(path, "key"), "must not be empty");
    ok = false;
  }
  if (obj.contains("op")) {
    if (get_string(doc, obj, path, "op", true, &op) && !Condition::parse_op(op, &c.op)) {
      doc->error(child(path, "op"), "unknown operator '" + op + "' (== != < <= > >=)");
      ok = false;
    }
  }
  if (!obj.contains("value")) {
    doc->error(child(path, "value"), "missing (expected a bool, number or string)");
    return std::nullopt;
  }
  const json& v = obj.at("value");
  const std::string vp = child(path, "value");
  if (v.is_boolean()) {
    c.value = v.get<bool>();
  } else if (v.is_number_integer()) {
    c.value = v.get<std::int64_t>();
  } else if (v.is_number()) {
    c.value = v.get<double>();
  } else if (v.is_string()) {
    c.value = v.get<std::string>();
  } else {
    doc->error(vp, "expected a bool, number or string, got " + shown(v));
    return std::nullopt;
  }
  if ((v.is_boolean() || v.is_string()) && c.op != Condition::Op::kEq &&
      c.op != Condition::Op::kNe) {
    doc->error(child(path, "op"), "'" + op + "' needs a number, value is " + kind(v));
    ok = false;
  }
  if (!ok) return std::nullopt;
  return c;
}

void parse_tasks(Doc* doc, const json& arr, const std::string& path, Waypoint* wp,
                 std::set<std::string>* task_ids, int* task_counter) {
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const std::string p = index(path, i);
    const json& t = arr[i];
    if (!t.is_object()) {
      doc->error(p, "expected a map, got " + shown(t));
      continue;
    }
    std::string type;
    if (!get_string(doc, t, p, "type", true, &type)) continue;
    Task task;
    if (!get_string(doc, t, p, "id", false, &task.id))
      task.id = "t" + std::to_string(*task_counter);
    ++*task_counter;
    if (!task_ids->insert(task.id).second) {
      doc->error(child(p, "id"), "duplicate task id '" + task.id + "'");
    }
    if (const json* w = get_object(doc, t, p, "when", false)) {
      task.condition = parse_condition(doc, *w, child(p, "when"));
    }
    if (type == "science") {
      check_keys(doc, t, p, {"type", "id", "name", "duration_s", "heading_deg", "when"});
      ScienceTask s;
      (void)get_string(doc, t, p, "name", false, &s.name);
      (void)get_number(doc, t, p, "duration_s", true, kNonNegative, &s.duration_s);
      double h = 0.0;
      if (get_number(doc, t, p, "heading_deg", false,
                     Range{-360.0, 360.0, false, "a heading in [-360, 360]"}, &h)) {
        s.yaw_rad = heading_to_yaw(h);
      }
      task.payload = s;
    } else if (type == "landing_site_search") {
      check_keys(doc, t, p, {"type", "id", "pattern", "radius", "altitude", "spacing", "when"});
      LandingSiteSearchTask s;
      std::string pattern;
      if (get_string(doc, t, p, "pattern", true, &pattern)) {
        if (pattern == "lawnmower") {
          s.pattern = SearchPattern::kLawnmower;
        } else if (pattern == "spiral") {
          s.pattern = SearchPattern::kSpiral;
        } else {
          doc->error(child(p, "pattern"), "unknown pattern '" + pattern + "' (lawnmower, spiral)");
        }
      }
      (void)get_number(doc, t, p, "radius", true, kPositive, &s.radius_m);
      (void)get_number(doc, t, p, "altitude", true, kPositive, &s.altitude_m);
      (void)get_number(doc, t, p, "spacing", true, kPositive, &s.spacing_m);
      task.payload = s;
    } else {
      doc->error(child(p, "type"),
                 "unknown task type '" + type + "' (science, landing_site_search)");
      continue;
    }
    wp->tasks.push_back(std::move(task));
  }
}

MissionPlan parse_ours(Doc* doc) {
  MissionPlan plan;
  const json& r = doc->root;
  if (!r.is_object()) {
    doc->errors.push_back(doc->source + ": a mission plan must be a map, got " + kind(r));
    fail(doc);
  }
  check_keys(doc, r, "", {"version", "name", "datum", "home", "defaults", "waypoints"});
  double version = 0.0;
  if (get_number(doc, r, "", "version", true, kAny, &version) && version != 1.0) {
    doc->error("version", "unsupported version " + fmt(version) + " (expected 1)");
  }
  (void)get_string(doc, r, "", "name", false, &plan.name);
  if (get_string(doc, r, "", "datum", false, &plan.datum) && plan.datum != "wgs84" &&
      plan.datum != "mars2000") {
    doc->error("datum", "unknown datum '" + plan.datum + "' (wgs84, mars2000)");
  }
  std::optional<LocalTangentPlane> ltp;
  if (const json* h = get_object(doc, r, "", "home", false)) {
    check_keys(doc, *h, "home", {"lat", "lon", "alt"});
    GeoHome home;
    // Each field is read (and reported) even when an earlier one failed.
    bool ok = get_number(doc, *h, "home", "lat", true, kAny, &home.lat_deg);
    ok = get_number(doc, *h, "home", "lon", true, kAny, &home.lon_deg) && ok;
    ok = get_number(doc, *h, "home", "alt", true, kAny, &home.alt_m) && ok;
    if (ok && check_latlon(doc, "home.lat", home.lat_deg, "home.lon", home.lon_deg)) {
      plan.home = home;
      ltp.emplace(home.lat_deg, home.lon_deg, 0.0, ellipsoid_for(plan.datum));
    }
  }
  if (const json* d = get_object(doc, r, "", "defaults", false)) {
    check_keys(doc, *d, "defaults", {"speed", "acceptance_radius"});
    (void)get_number(doc, *d, "defaults", "speed", false, kPositive, &plan.default_speed_mps);
    (void)get_number(doc, *d, "defaults", "acceptance_radius", false, kPositive,
                     &plan.default_acceptance_radius_m);
  }
  const json* wps = get_array(doc, r, "", "waypoints", true);
  if (wps != nullptr && wps->empty()) doc->error("waypoints", "needs at least one waypoint");
  std::set<std::string> ids;
  std::set<std::string> task_ids;
  int task_counter = 0;
  for (std::size_t i = 0; wps != nullptr && i < wps->size(); ++i) {
    const std::string p = index("waypoints", i);
    const json& w = (*wps)[i];
    if (!w.is_object()) {
      doc->error(p, "expected a map, got " + shown(w));
      continue;
    }
    check_keys(doc, w, p,
               {"id", "action", "x", "y", "z", "lat", "lon", "alt", "speed", "acceptance_radius",
                "heading_deg", "tasks"});
    Waypoint wp;
    wp.source_index = static_cast<int>(i);
    if (!get_string(doc, w, p, "id", false, &wp.id)) wp.id = "wp" + std::to_string(i);
    if (!ids.insert(wp.id).second)
      doc->error(child(p, "id"), "duplicate waypoint id '" + wp.id + "'");
    std::string action = "waypoint";
    (void)get_string(doc, w, p, "action", false, &action);
    if (action == "takeoff") {
      wp.kind = WaypointKind::kTakeoff;
    } else if (action == "waypoint") {
      wp.kind = WaypointKind::kWaypoint;
    } else if (action == "land") {
      wp.kind = WaypointKind::kLand;
    } else if (action == "rtl") {
      wp.kind = WaypointKind::kReturnToLaunch;
    } else {
      doc->error(child(p, "action"),
                 "unknown action '" + action + "' (takeoff, waypoint, land, rtl)");
    }
    const bool local = w.contains("x") || w.contains("y") || w.contains("z");
    const bool geo = w.contains("lat") || w.contains("lon") || w.contains("alt");
    // Which coordinates each action needs: horizontal (xy) and/or vertical (z).
    const bool need_xy = wp.kind == WaypointKind::kWaypoint || wp.kind == WaypointKind::kLand;
    const bool need_z = wp.kind == WaypointKind::kWaypoint || wp.kind == WaypointKind::kTakeoff;
    const bool allow_xy = wp.kind != WaypointKind::kReturnToLaunch;
    if (local && geo) {
      doc->error(p, "mixes x/y/z with lat/lon/alt: use one or the other");
    } else if (wp.kind == WaypointKind::kReturnToLaunch && (local || geo)) {
      doc->error(p, "rtl takes no position (it returns to home)");
    } else if (wp.kind == WaypointKind::kLand && (w.contains("z") || w.contains("alt"))) {
      doc->error(child(p, w.contains("z") ? "z" : "alt"),
                 "land takes no altitude (it descends to the ground)");
    } else if (geo) {
      if (!ltp) {
        doc->error(child(p, w.contains("lat") ? "lat" : (w.contains("lon") ? "lon" : "alt")),
                   "lat/lon/alt need a valid 'home'");
      } else {
        double lat = plan.home->lat_deg;
        double lon = plan.home->lon_deg;
        double alt = 0.0;
        bool ok = true;
        if (allow_xy && (need_xy || w.contains("lat") || w.contains("lon"))) {
          ok &= get_number(doc, w, p, "lat", true, kAny, &lat);
          ok &= get_number(doc, w, p, "lon", true, kAny, &lon);
        }
        if (need_z) ok &= get_number(doc, w, p, "alt", true, kAny, &alt);
        if (ok && check_latlon(doc, child(p, "lat"), lat, child(p, "lon"), lon)) {
          wp.p_W = ltp->to_enu(lat, lon, alt);
        }
      }
    } else {
      double x = 0.0;
      double y = 0.0;
      double z = 0.0;
      if (need_xy || w.contains("x") || w.contains("y")) {
        (void)get_number(doc, w, p, "x", true, kAny, &x);
        (void)get_number(doc, w, p, "y", true, kAny, &y);
      }
      if (need_z) (void)get_number(doc, w, p, "z", true, kAny, &z);
      wp.p_W = {x, y, z};
    }
    if (wp.kind == WaypointKind::kTakeoff && !(wp.p_W.z() > 0.0) && w.contains(geo ? "alt" : "z") &&
        w.at(geo ? "alt" : "z").is_number()) {
      doc->error(child(p, geo ? "alt" : "z"), "takeoff altitude must be > 0");
    }
    wp.speed_mps = plan.default_speed_mps;
    (void)get_number(doc, w, p, "speed", false, kPositive, &wp.speed_mps);
    wp.acceptance_radius_m = plan.default_acceptance_radius_m;
    (void)get_number(doc, w, p, "acceptance_radius", false, kPositive, &wp.acceptance_radius_m);
    double h = 0.0;
    if (get_number(doc, w, p, "heading_deg", false,
                   Range{-360.0, 360.0, false, "a heading in [-360, 360]"}, &h)) {
      wp.yaw_rad = heading_to_yaw(h);
    }
    if (const json* t = get_array(doc, w, p, "tasks", false)) {
      parse_tasks(doc, *t, child(p, "tasks"), &wp, &task_ids, &task_counter);
    }
    plan.waypoints.push_back(std::move(wp));
  }
  if (!doc->errors.empty()) fail(doc);
  return plan;
}

// ---- QGroundControl .plan -----------------------------------------------------------------

// MAV_CMD ids (mavlink common.xml).
constexpr int kNavWaypoint = 16;
constexpr int kNavLoiterUnlim = 17;
constexpr int kNavLoiterTime = 19;
constexpr int kNavReturnToLaunch = 20;
constexpr int kNavLand = 21;
constexpr int kNavTakeoff = 22;
constexpr int kNavDelay = 93;
constexpr int kConditionYaw = 115;
constexpr int kDoJump = 177;
constexpr int kDoChangeSpeed = 178;
constexpr int kImageStartCapture = 2000;

const char* ignored_command(int cmd) {
  switch (cmd) {
    case 203:
      return "DO_DIGICAM_CONTROL";
    case 205:
      return "DO_MOUNT_CONTROL";
    case 206:
      return "DO_SET_CAM_TRIGG_DIST";
    case 530:
      return "SET_CAMERA_MODE";
    case 1000:
      return "DO_GIMBAL_MANAGER_PITCHYAW";
    case 2001:
      return "IMAGE_STOP_CAPTURE";
    case 2500:
      return "VIDEO_START_CAPTURE";
    case 2501:
      return "VIDEO_STOP_CAPTURE";
    default:
      return nullptr;
  }
}

MissionPlan parse_qgc(Doc* doc) {
  MissionPlan plan;
  const json& r = doc->root;
  if (!r.is_object()) {
    doc->errors.push_back(doc->source + ": a .plan file must be a JSON object, got " + kind(r));
    fail(doc);
  }
  std::string file_type;
  if (get_string(doc, r, "", "fileType", true, &file_type) && file_type != "Plan") {
    doc->error("fileType", "expected \"Plan\", got \"" + file_type + "\"");
  }
  for (auto it = r.begin(); it != r.end(); ++it) {
    static const std::set<std::string> kKnown = {"fileType", "version",  "groundStation",
                                                 "mission",  "geoFence", "rallyPoints"};
    if (kKnown.count(it.key()) == 0) doc->warn(it.key(), "unknown key ignored");
  }
  const json* m = get_object(doc, r, "", "mission", true);
  if (m == nullptr) fail(doc);
  double mversion = 0.0;
  if (get_number(doc, *m, "mission", "version", true, kAny, &mversion) && mversion != 2.0) {
    doc->error("mission.version", "unsupported mission version " + fmt(mversion) + " (expected 2)");
  }
  // Home.
  std::optional<LocalTangentPlane> ltp;
  if (const json* h = get_array(doc, *m, "mission", "plannedHomePosition", true)) {
    const std::string hp = "mission.plannedHomePosition";
    bool ok = h->size() == 3;
    for (std::size_t i = 0; ok && i < 3; ++i)
      ok = (*h)[i].is_number();
    if (!ok) {
      doc->error(hp, "expected [latitude, longitude, altitude AMSL], got " + shown(*h));
    } else {
      GeoHome home{(*h)[0].get<double>(), (*h)[1].get<double>(), (*h)[2].get<double>()};
      if (check_latlon(doc, index(hp, 0), home.lat_deg, index(hp, 1), home.lon_deg)) {
        plan.home = home;
        ltp.emplace(home.lat_deg, home.lon_deg, 0.0, Ellipsoid::wgs84());
      }
    }
  }
  double cruise = 0.0;
  double hover = 0.0;
  double vtype = 2.0;
  const bool has_cruise = get_number(doc, *m, "mission", "cruiseSpeed", false, kPositive, &cruise);
  const bool has_hover = get_number(doc, *m, "mission", "hoverSpeed", false, kPositive, &hover);
  (void)get_number(doc, *m, "mission", "vehicleType", false, kAny, &vtype);
  // MAV_TYPE: 2 quadrotor, 3 coaxial, 4 helicopter, 13 hexarotor, 14 octorotor, 15 tricopter.
  const int vt = static_cast<int>(vtype);
  const bool rotary = vt == 2 || vt == 3 || vt == 4 || vt == 13 || vt == 14 || vt == 15;
  if (rotary && has_hover) {
    plan.default_speed_mps = hover;
  } else if (has_cruise) {
    plan.default_speed_mps = cruise;
  }
  if (const json* gf = get_object(doc, r, "", "geoFence", false)) {
    for (const char* k : {"circles", "polygons"}) {
      if (gf->contains(k) && gf->at(k).is_array() && !gf->at(k).empty()) {
        doc->warn(child("geoFence", k), "geofence ignored (not enforced by the autonomy)");
      }
    }
  }
  if (const json* rp = get_object(doc, r, "", "rallyPoints", false)) {
    if (rp->contains("points") && rp->at("points").is_array() && !rp->at("points").empty()) {
      doc->warn("rallyPoints.points", "rally points ignored");
    }
  }
  const json* items = get_array(doc, *m, "mission", "items", true);
  if (items != nullptr && items->empty()) doc->error("mission.items", "no mission items");
  if (!doc->errors.empty() || items == nullptr) fail(doc);

  double speed = plan.default_speed_mps;
  int task_counter = 0;
  const auto add_task = [&](std::size_t item, const std::string& path, ScienceTask s) -> bool {
    if (plan.waypoints.empty()) {
      doc->error(path, "needs a preceding waypoint to attach its task to");
      return false;
    }
    Task t;
    t.id = "t" + std::to_string(task_counter++);
    t.payload = std::move(s);
    plan.waypoints.back().tasks.push_back(std::move(t));
    (void)item;
    return true;
  };

  for (std::size_t i = 0; i < items->size(); ++i) {
    const std::string p = index("mission.items", i);
    const json& it = (*items)[i];
    if (!it.is_object()) {
      doc->error(p, "expected an object, got " + shown(it));
      continue;
    }
    std::string type;
    if (!get_string(doc, it, p, "type", true, &type)) continue;
    if (type == "ComplexItem") {
      std::string ct = "?";
      if (it.contains("complexItemType") && it.at("complexItemType").is_string()) {
        ct = it.at("complexItemType").get<std::string>();
      }
      doc->error(p, "ComplexItem '" + ct + "' unsupported (convert it to simple waypoints)");
      continue;
    }
    if (type != "SimpleItem") {
      doc->error(child(p, "type"), "unknown item type '" + type + "'");
      continue;
    }
    double cmd_d = 0.0;
    double frame_d = 0.0;
    if (!get_number(doc, it, p, "command", true, kNonNegative, &cmd_d) ||
        !get_number(doc, it, p, "frame", true, kNonNegative, &frame_d)) {
      continue;
    }
    const int cmd = static_cast<int>(cmd_d);
    const int frame = static_cast<int>(frame_d);
    const json* params = get_array(doc, it, p, "params", true);
    if (params == nullptr) continue;
    const std::string pp = child(p, "params");
    if (params->size() != 7) {
      doc->error(pp, "expected 7 params, got " + std::to_string(params->size()));
      continue;
    }
    bool params_ok = true;
    std::array<double, 7> prm{};
    for (std::size_t k = 0; k < 7; ++k) {
      const json& v = (*params)[k];
      if (v.is_null()) {
        prm[k] = std::numeric_limits<double>::quiet_NaN();  // QGC writes NaN as null
      } else if (v.is_number()) {
        prm[k] = v.get<double>();
      } else {
        doc->error(index(pp, k), "expected a number or null, got " + shown(v));
        params_ok = false;
      }
    }
    if (!params_ok) continue;
    if (it.contains("autoContinue") && it.at("autoContinue").is_boolean() &&
        !it.at("autoContinue").get<bool>()) {
      doc->warn(child(p, "autoContinue"), "false ignored: the autonomy always continues");
    }

    // Position of a NAV item; `optional_xy`: lat/lon may be absent (0/null) = current position.
    const auto position = [&](bool optional_xy, bool need_alt, Eigen::Vector3d* out) -> bool {
      const Eigen::Vector3d prev =
          plan.waypoints.empty() ? Eigen::Vector3d::Zero() : plan.waypoints.back().p_W;
      const double lat = prm[4];
      const double lon = prm[5];
      const double alt = prm[6];
      if (need_alt && std::isnan(alt)) {
        doc->error(index(pp, 6), "altitude missing");
        return false;
      }
      if (frame == 1) {  // MAV_FRAME_LOCAL_NED: x north, y east, z down
        if (std::isnan(lat) || std::isnan(lon)) {
          if (!optional_xy) {
            doc->error(index(pp, std::isnan(lat) ? 4 : 5), "local position missing");
            return false;
          }
          *out = {prev.x(), prev.y(), need_alt ? -alt : prev.z()};
          return true;
        }
        *out = {lon, lat, need_alt ? -alt : prev.z()};
        return true;
      }
      double z = 0.0;
      switch (frame) {
        case 3:  // MAV_FRAME_GLOBAL_RELATIVE_ALT
        case 6:  // MAV_FRAME_GLOBAL_RELATIVE_ALT_INT
          z = alt;
          break;
        case 0:  // MAV_FRAME_GLOBAL (AMSL)
        case 5:  // MAV_FRAME_GLOBAL_INT
          z = alt - (plan.home ? plan.home->alt_m : 0.0);
          break;
        case 2:
          doc->error(child(p, "frame"), "frame 2 (MAV_FRAME_MISSION) has no position for command " +
                                            std::to_string(cmd));
          return false;
        case 10:
        case 11:
          doc->error(
              child(p, "frame"),
              "frame " + std::to_string(frame) +
                  " (terrain-relative altitude) unsupported: altitudes are relative to home");
          return false;
        default:
          doc->error(child(p, "frame"), "unsupported frame " + std::to_string(frame));
          return false;
      }
      if (!need_alt) z = prev.z();
      const bool no_xy = std::isnan(lat) || std::isnan(lon) || (lat == 0.0 && lon == 0.0);
      if (no_xy) {
        if (!optional_xy) {
          doc->error(index(pp, std::isnan(lat) ? 4 : 5),
                     std::string(std::isnan(lat) ? "latitude" : "longitude") + " missing");
          return false;
        }
        *out = {prev.x(), prev.y(), z};
        return true;
      }
      if (!check_latlon(doc, index(pp, 4), lat, index(pp, 5), lon)) return false;
      if (!ltp) {
        doc->error(p, "global coordinates need mission.plannedHomePosition");
        return false;
      }
      *out = ltp->to_enu(lat, lon, z);
      return true;
    };
    const auto yaw_from = [](double deg) -> std::optional<double> {
      if (std::isnan(deg)) return std::nullopt;
      return heading_to_yaw(deg);
    };
    const auto nav = [&](WaypointKind kind, bool optional_xy, bool need_alt) -> Waypoint* {
      Waypoint wp;
      wp.kind = kind;
      wp.source_index = static_cast<int>(i);
      wp.id = "wp" + std::to_string(plan.waypoints.size());
      wp.speed_mps = speed;
      wp.acceptance_radius_m = plan.default_acceptance_radius_m;
      if (kind == WaypointKind::kReturnToLaunch) {
        wp.p_W = Eigen::Vector3d::Zero();
      } else if (!position(optional_xy, need_alt, &wp.p_W)) {
        return nullptr;
      }
      plan.waypoints.push_back(std::move(wp));
      return &plan.waypoints.back();
    };

    switch (cmd) {
      case kNavTakeoff: {
        if (Waypoint* wp = nav(WaypointKind::kTakeoff, true, true)) {
          if (!(wp->p_W.z() > 0.0)) doc->error(index(pp, 6), "takeoff altitude must be > 0");
          wp->yaw_rad = yaw_from(prm[3]);
        }
        break;
      }
      case kNavWaypoint: {
        if (!std::isnan(prm[0]) && prm[0] < 0.0) {
          doc->error(index(pp, 0), "hold time must be >= 0");
          break;
        }
        if (!std::isnan(prm[1]) && prm[1] < 0.0) {
          doc->error(index(pp, 1), "acceptance radius must be >= 0");
          break;
        }
        if (Waypoint* wp = nav(WaypointKind::kWaypoint, false, true)) {
          if (!std::isnan(prm[1]) && prm[1] > 0.0) wp->acceptance_radius_m = prm[1];
          wp->yaw_rad = yaw_from(prm[3]);
          if (!std::isnan(prm[2]) && prm[2] != 0.0) {
            doc->warn(index(pp, 2), "pass radius ignored");
          }
          if (!std::isnan(prm[0]) && prm[0] > 0.0) {
            (void)add_task(i, p, ScienceTask{"hold", prm[0], wp->yaw_rad});
          }
        }
        break;
      }
      case kNavLoiterTime: {
        if (std::isnan(prm[0]) || prm[0] < 0.0) {
          doc->error(index(pp, 0), "loiter time must be a number >= 0");
          break;
        }
        if (nav(WaypointKind::kWaypoint, false, true) != nullptr) {
          (void)add_task(i, p, ScienceTask{"loiter", prm[0], std::nullopt});
        }
        break;
      }
      case kNavLand: {
        if (Waypoint* wp = nav(WaypointKind::kLand, true, false)) {
          wp->yaw_rad = yaw_from(prm[3]);
        }
        break;
      }
      case kNavReturnToLaunch:
        (void)nav(WaypointKind::kReturnToLaunch, true, false);
        break;
      case kNavDelay:
        if (std::isnan(prm[0]) || prm[0] < 0.0) {
          doc->error(index(pp, 0), "delay must be a number >= 0 (time-of-day delays unsupported)");
          break;
        }
        (void)add_task(i, p, ScienceTask{"delay", prm[0], std::nullopt});
        break;
      case kDoChangeSpeed: {
        const int st = std::isnan(prm[0]) ? 1 : static_cast<int>(prm[0]);
        if (st == 2 || st == 3) {
          doc->warn(index(pp, 0), "climb/descent speed change ignored");
        } else if (st != 0 && st != 1) {
          doc->error(index(pp, 0), "unknown speed type " + fmt(prm[0]));
        } else if (std::isnan(prm[1]) || prm[1] == -1.0) {
          // -1: no change
        } else if (!(prm[1] > 0.0)) {
          doc->error(index(pp, 1), "speed must be > 0 (or -1 for no change), got " + fmt(prm[1]));
        } else {
          speed = prm[1];
        }
        break;
      }
      case kConditionYaw:
        if (plan.waypoints.empty()) {
          doc->error(p, "CONDITION_YAW needs a preceding waypoint");
        } else if (!std::isnan(prm[3]) && prm[3] != 0.0) {
          doc->warn(p, "relative CONDITION_YAW ignored");
        } else if (std::isnan(prm[0])) {
          doc->error(index(pp, 0), "yaw angle missing");
        } else {
          plan.waypoints.back().yaw_rad = heading_to_yaw(prm[0]);
        }
        break;
      case kImageStartCapture: {
        const double interval = std::isnan(prm[1]) ? 0.0 : prm[1];
        const double count = std::isnan(prm[2]) ? 0.0 : prm[2];
        if (interval < 0.0 || count < 0.0) {
          doc->error(index(pp, interval < 0.0 ? 1 : 2), "must be >= 0");
          break;
        }
        (void)add_task(i, p, ScienceTask{"image_capture", interval * count, std::nullopt});
        break;
      }
      case kDoJump:
        doc->error(child(p, "command"), "unsupported command 177 (DO_JUMP): plans do not loop");
        break;
      case kNavLoiterUnlim:
        doc->error(child(p, "command"),
                   "unsupported command 17 (NAV_LOITER_UNLIM): the mission would never end");
        break;
      default:
        if (const char* name = ignored_command(cmd)) {
          doc->warn(child(p, "command"),
                    std::string("command ") + std::to_string(cmd) + " (" + name + ") ignored");
        } else {
          doc->error(child(p, "command"), "unsupported command " + std::to_string(cmd));
        }
    }
  }
  if (plan.waypoints.empty() && doc->errors.empty()) {
    doc->error("mission.items", "no navigation items (takeoff, waypoint, land, ...)");
  }
  if (!doc->errors.empty()) fail(doc);
  plan.warnings = std::move(doc->warnings);
  return plan;
}

std::string read_file(const std::string& path) {
  try {
    return config::read_text_file(path, "mission plan");
  } catch (const config::InputError& e) {
    throw MissionError({e.what()});
  }
}

std::string quote(const std::string& s) {
  return json(s).dump(-1, ' ', false, json::error_handler_t::replace);
}

}  // namespace

MissionError::MissionError(std::vector<std::string> errors)
    : msh::config::InputError(join_lines(errors)), errors_(std::move(errors)) {}

MissionPlan MissionParser::parse_yaml(std::string_view text, std::string_view source) {
  Doc doc;
  doc.source = std::string(source);
  load_yaml(text, &doc);
  return parse_ours(&doc);
}

MissionPlan MissionParser::parse_json(std::string_view text, std::string_view source) {
  Doc doc;
  doc.source = std::string(source);
  load_json(text, &doc);
  return parse_ours(&doc);
}

MissionPlan MissionParser::parse_qgc_plan(std::string_view text, std::string_view source) {
  Doc doc;
  doc.source = std::string(source);
  load_json(text, &doc);
  return parse_qgc(&doc);
}

MissionPlan MissionParser::load_file(const std::string& path) {
  const auto dot = path.rfind('.');
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  if (ext != ".plan" && ext != ".json" && ext != ".yaml" && ext != ".yml") {
    throw MissionError({path + ": unknown mission plan extension (expected .plan, .json, .yaml)"});
  }
  const std::string text = read_file(path);
  if (ext == ".plan") return parse_qgc_plan(text, path);
  if (ext == ".json") return parse_json(text, path);
  return parse_yaml(text, path);
}

std::string MissionParser::to_yaml(const MissionPlan& plan) {
  std::ostringstream o;
  o << "version: 1\n";
  if (!plan.name.empty()) o << "name: " << quote(plan.name) << "\n";
  o << "datum: " << plan.datum << "\n";
  if (plan.home) {
    o << "home: {lat: " << fmt(plan.home->lat_deg) << ", lon: " << fmt(plan.home->lon_deg)
      << ", alt: " << fmt(plan.home->alt_m) << "}\n";
  }
  o << "defaults: {speed: " << fmt(plan.default_speed_mps)
    << ", acceptance_radius: " << fmt(plan.default_acceptance_radius_m) << "}\n";
  o << "waypoints:\n";
  for (const Waypoint& wp : plan.waypoints) {
    o << "  - id: " << quote(wp.id) << "\n    action: " << waypoint_kind_name(wp.kind) << "\n";
    switch (wp.kind) {
      case WaypointKind::kTakeoff:
      case WaypointKind::kWaypoint:
        o << "    x: " << fmt(wp.p_W.x()) << "\n    y: " << fmt(wp.p_W.y())
          << "\n    z: " << fmt(wp.p_W.z()) << "\n";
        break;
      case WaypointKind::kLand:
        o << "    x: " << fmt(wp.p_W.x()) << "\n    y: " << fmt(wp.p_W.y()) << "\n";
        break;
      case WaypointKind::kReturnToLaunch:
        break;
    }
    o << "    speed: " << fmt(wp.speed_mps)
      << "\n    acceptance_radius: " << fmt(wp.acceptance_radius_m) << "\n";
    if (wp.yaw_rad) o << "    heading_deg: " << fmt(yaw_to_heading(*wp.yaw_rad)) << "\n";
    if (wp.tasks.empty()) continue;
    o << "    tasks:\n";
    for (const Task& t : wp.tasks) {
      o << "      - id: " << quote(t.id) << "\n";
      if (const auto* s = std::get_if<ScienceTask>(&t.payload)) {
        o << "        type: science\n        duration_s: " << fmt(s->duration_s) << "\n";
        if (!s->name.empty()) o << "        name: " << quote(s->name) << "\n";
        if (s->yaw_rad) o << "        heading_deg: " << fmt(yaw_to_heading(*s->yaw_rad)) << "\n";
      } else if (const auto* l = std::get_if<LandingSiteSearchTask>(&t.payload)) {
        o << "        type: landing_site_search\n        pattern: "
          << (l->pattern == SearchPattern::kSpiral ? "spiral" : "lawnmower")
          << "\n        radius: " << fmt(l->radius_m)
          << "\n        altitude: " << fmt(l->altitude_m)
          << "\n        spacing: " << fmt(l->spacing_m) << "\n";
      }
      if (t.condition) {
        const Condition& c = *t.condition;
        std::string v;
        if (const auto* b = std::get_if<bool>(&c.value)) {
          v = *b ? "true" : "false";
        } else if (const auto* i = std::get_if<std::int64_t>(&c.value)) {
          v = std::to_string(*i);
        } else if (const auto* d = std::get_if<double>(&c.value)) {
          v = fmt(*d);
          if (v.find_first_of(".eE") == std::string::npos) v += ".0";
        } else {
          v = quote(std::get<std::string>(c.value));
        }
        o << "        when: {key: " << quote(c.key) << ", op: \"" << Condition::op_name(c.op)
          << "\", value: " << v << "}\n";
      }
    }
  }
  return o.str();
}

}  // namespace msh::autonomy
