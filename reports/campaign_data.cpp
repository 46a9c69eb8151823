#include "reports/campaign_data.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "reports/campaign_columns.hpp"
#include "reports/csv.hpp"

namespace msh::reports {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ReportError(path.string() + ": cannot open for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

json read_json(const fs::path& path) {
  const std::string text = read_bytes(path);
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    throw ReportError(path.string() + ": invalid JSON: " + e.what());
  }
}

std::int64_t required_int(const CsvReader& r, std::size_t row, const std::string& col) {
  auto v = r.get_int(row, col);
  if (!v) throw ReportError(r.where(row) + ": column '" + col + "' is empty");
  return *v;
}

double required_double(const CsvReader& r, std::size_t row, const std::string& col) {
  auto v = r.get_double(row, col);
  if (!v) throw ReportError(r.where(row) + ": column '" + col + "' is empty");
  return *v;
}

double or_nan(const std::optional<double>& v) {
  return v ? *v : kNaN;
}

Summary load_summary(const fs::path& path) {
  const json j = read_json(path);
  if (!j.is_object()) throw ReportError(path.string() + ": expected a JSON object");
  Summary s;
  auto type_error = [&](const char* key, const char* what) {
    throw ReportError(path.string() + ": key '" + key + "' must be " + what);
  };
  auto str = [&](const char* key, std::string* out) {
    if (!j.contains(key) || j[key].is_null()) return false;
    if (j[key].is_string()) {
      *out = j[key].get<std::string>();
    } else if (j[key].is_number_integer()) {
      *out = j[key].dump();
    } else {
      type_error(key, "a string");
    }
    return true;
  };
  auto integer = [&](const char* key, std::optional<std::int64_t>* out) {
    if (!j.contains(key) || j[key].is_null()) return;
    if (!j[key].is_number_integer()) type_error(key, "an integer");
    *out = j[key].get<std::int64_t>();
  };
  if (!str("campaign", &s.campaign)) str("name", &s.campaign);
  str("seed", &s.seed);
  integer("trials", &s.trials);
  integer("threads", &s.threads);
  str("msh_version", &s.msh_version);
  if (j.contains("wall_time_s") && !j["wall_time_s"].is_null()) {
    if (!j["wall_time_s"].is_number()) type_error("wall_time_s", "a number");
    s.wall_time_s = j["wall_time_s"].get<double>();
  }
  if (j.contains("outcomes") && !j["outcomes"].is_null()) {
    if (!j["outcomes"].is_object()) type_error("outcomes", "an object of counts");
    for (const auto& [k, v] : j["outcomes"].items()) {
      if (!v.is_number_integer()) {
        throw ReportError(path.string() + ": outcomes." + k + " must be an integer");
      }
      s.outcomes[k] = v.get<std::int64_t>();
    }
  }
  if (j.contains("totals") && !j["totals"].is_null()) {
    if (!j["totals"].is_object()) type_error("totals", "an object");
    std::map<std::string, std::string> sorted;
    for (const auto& [k, v] : j["totals"].items()) {
      if (v.is_string()) {
        sorted[k] = v.get<std::string>();
      } else if (v.is_number_float()) {
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.6g", v.get<double>());
        sorted[k] = buf;
      } else if (v.is_primitive()) {
        sorted[k] = v.dump();
      }
    }
    s.totals.assign(sorted.begin(), sorted.end());
  }
  return s;
}

std::vector<TrialRow> load_trials(const fs::path& path, std::vector<std::string>* columns) {
  const CsvReader r = CsvReader::from_file(path);
  r.require_columns(kTrialColumns);
  *columns = r.header();
  std::vector<TrialRow> trials;
  std::set<std::int64_t> seen;
  for (std::size_t i = 0; i < r.rows(); ++i) {
    TrialRow t;
    t.where = r.where(i);
    t.index = required_int(r, i, "index");
    if (!seen.insert(t.index).second) {
      throw ReportError(t.where + ": duplicate trial index " + std::to_string(t.index));
    }
    t.seed = r.get(i, "seed");
    t.outcome = r.get(i, "outcome");
    if (std::find(kOutcomeNames.begin(), kOutcomeNames.end(), t.outcome) == kOutcomeNames.end()) {
      std::string known;
      for (const auto& o : kOutcomeNames)
        known += (known.empty() ? "" : ", ") + o;
      throw ReportError(t.where + ": unknown outcome '" + t.outcome + "' (expected one of " +
                        known + ")");
    }
    t.final_state = r.get(i, "final_state");
    t.injected_event = r.get(i, "injected_event");
    t.intended_state = r.get(i, "intended_state");
    t.injected_state = r.get(i, "injected_state");
    t.injected_time_s = r.get_double(i, "injected_time_s");
    t.delivered = r.get_int(i, "delivered");
    t.fault_kind = r.get(i, "fault_kind");
    t.fault_onset_s = r.get_double(i, "fault_onset_s");
    t.fault_magnitude = r.get_double(i, "fault_magnitude");
    t.detected = r.get_int(i, "detected");
    t.detection_latency_s = r.get_double(i, "detection_latency_s");
    t.false_alarms = r.get_int(i, "false_alarms");
    t.transitions = r.get_int(i, "transitions");
    t.incorrect_transitions = r.get_int(i, "incorrect_transitions");
    t.waypoints = r.get_int(i, "waypoints");
    t.planned_distance_m = r.get_double(i, "planned_distance_m");
    t.distance_flown_m = r.get_double(i, "distance_flown_m");
    t.mission_completion = r.get_double(i, "mission_completion");
    t.energy_used_wh = r.get_double(i, "energy_used_wh");
    t.landing_x = r.get_double(i, "landing_x");
    t.landing_y = r.get_double(i, "landing_y");
    t.landing_verdict = r.get(i, "landing_verdict");
    t.sim_time_s = r.get_double(i, "sim_time_s");
    t.digest = r.get(i, "digest");
    t.error = r.get(i, "error");
    for (std::size_t c = 0; c < r.header().size(); ++c) {
      t.cells.emplace_back(r.header()[c], r.cell(i, c));
    }
    trials.push_back(std::move(t));
  }
  std::sort(trials.begin(), trials.end(),
            [](const TrialRow& a, const TrialRow& b) { return a.index < b.index; });
  return trials;
}

std::vector<EventRow> load_events(const fs::path& path) {
  const CsvReader r = CsvReader::from_file(path);
  r.require_columns(kEventColumns);
  std::vector<EventRow> out;
  for (std::size_t i = 0; i < r.rows(); ++i) {
    EventRow e;
    e.trial = required_int(r, i, "trial");
    e.time_s = required_double(r, i, "time_s");
    e.source = r.get(i, "source");
    e.name = r.get(i, "name");
    e.state = r.get(i, "state");
    e.detail = r.get(i, "detail");
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<TransitionRow> load_transitions(const fs::path& path) {
  const CsvReader r = CsvReader::from_file(path);
  r.require_columns(kTransitionColumns);
  std::vector<TransitionRow> out;
  for (std::size_t i = 0; i < r.rows(); ++i) {
    TransitionRow t;
    t.where =
        "transitions.csv:" + std::to_string(r.line_of(i));  // no directory: same bytes anywhere
    t.trial = required_int(r, i, "trial");
    t.time_s = required_double(r, i, "time_s");
    t.from = r.get(i, "from");
    t.to = r.get(i, "to");
    t.event = r.get(i, "event");
    const std::int64_t c = required_int(r, i, "correct");
    if (c != 0 && c != 1) throw ReportError(r.where(i) + ": column 'correct' must be 0 or 1");
    t.correct = c == 1;
    out.push_back(std::move(t));
  }
  return out;
}

Series load_series(const fs::path& path) {
  const CsvReader r = CsvReader::from_file(path);
  r.require_columns(kSeriesColumns);
  Series s;
  std::vector<double>* cols[] = {&s.x,     &s.y,   &s.z,   &s.est_x,  &s.est_y,
                                 &s.est_z, &s.agl, &s.soc, &s.voltage};
  const char* names[] = {"x", "y", "z", "est_x", "est_y", "est_z", "agl", "soc", "voltage"};
  for (std::size_t i = 0; i < r.rows(); ++i) {
    const double t = required_double(r, i, "time_s");
    if (!s.t.empty() && t < s.t.back()) {
      throw ReportError(r.where(i) + ": time_s goes backwards");
    }
    s.t.push_back(t);
    for (std::size_t k = 0; k < 9; ++k)
      cols[k]->push_back(or_nan(r.get_double(i, names[k])));
    s.state.push_back(r.get(i, "state"));
  }
  return s;
}

std::vector<TimingRow> load_timing(const fs::path& path) {
  const CsvReader r = CsvReader::from_file(path);
  r.require_columns(kTimingColumns);
  std::vector<TimingRow> out;
  for (std::size_t i = 0; i < r.rows(); ++i) {
    TimingRow t;
    t.index = required_int(r, i, "index");
    t.wall_time_s = r.get_double(i, "wall_time_s");
    t.real_time_factor = r.get_double(i, "real_time_factor");
    out.push_back(t);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const TimingRow& a, const TimingRow& b) { return a.index < b.index; });
  return out;
}

TerrainImage load_terrain(const fs::path& png_path, const fs::path& json_path) {
  TerrainImage t;
  t.png = read_bytes(png_path);
  std::tie(t.width_px, t.height_px) = png_size(t.png, png_path.string());
  const json j = read_json(json_path);
  if (!j.is_object()) throw ReportError(json_path.string() + ": expected a JSON object");
  auto num = [&](const char* key) {
    if (!j.contains(key) || !j[key].is_number()) {
      throw ReportError(json_path.string() + ": key '" + key + "' must be a number");
    }
    return j[key].get<double>();
  };
  t.min_x = num("min_x");
  t.min_y = num("min_y");
  t.max_x = num("max_x");
  t.max_y = num("max_y");
  if (!(t.max_x > t.min_x) || !(t.max_y > t.min_y)) {
    throw ReportError(json_path.string() + ": max_x/max_y must be greater than min_x/min_y");
  }
  return t;
}

}  // namespace

std::pair<std::uint32_t, std::uint32_t> png_size(const std::string& bytes,
                                                 const std::string& name) {
  static const char kSig[] = "\x89PNG\r\n\x1a\n";
  if (bytes.size() < 24 || bytes.compare(0, 8, std::string(kSig, 8)) != 0 ||
      bytes.compare(12, 4, "IHDR") != 0) {
    throw ReportError(name + ": not a PNG file (bad signature or no IHDR chunk)");
  }
  auto be32 = [&](std::size_t at) {
    return (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at])) << 24) |
           (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 1])) << 16) |
           (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 2])) << 8) |
           static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 3]));
  };
  const std::uint32_t w = be32(16);
  const std::uint32_t h = be32(20);
  if (w == 0 || h == 0) throw ReportError(name + ": PNG with zero width or height");
  return {w, h};
}

CampaignData load_campaign(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw ReportError(dir.string() + ": not a campaign directory (no such directory)");
  }
  const fs::path trials_csv = dir / "trials.csv";
  const fs::path summary_json = dir / "summary.json";
  if (!fs::exists(trials_csv, ec)) {
    throw ReportError(trials_csv.string() + ": missing (is " + dir.string() +
                      " a campaign directory?)");
  }
  if (!fs::exists(summary_json, ec)) throw ReportError(summary_json.string() + ": missing");
  CampaignData d;
  try {
    d.summary = load_summary(summary_json);
    d.trials = load_trials(trials_csv, &d.trial_columns);
    std::set<std::int64_t> known;
    for (const auto& t : d.trials)
      known.insert(t.index);
    if (fs::exists(dir / "events.csv", ec)) {
      d.events.emplace();
      for (auto& e : load_events(dir / "events.csv")) {
        if (known.count(e.trial)) {
          d.events->push_back(std::move(e));
        } else {
          ++d.orphan_rows;
        }
      }
    }
    if (fs::exists(dir / "transitions.csv", ec)) {
      d.transitions.emplace();
      for (auto& t : load_transitions(dir / "transitions.csv")) {
        if (known.count(t.trial)) {
          d.transitions->push_back(std::move(t));
        } else {
          ++d.orphan_rows;
        }
      }
    }
    if (fs::exists(dir / "timing.csv", ec)) {
      d.timing.emplace();
      for (auto& t : load_timing(dir / "timing.csv")) {
        if (known.count(t.index)) {
          d.timing->push_back(t);
        } else {
          ++d.orphan_rows;
        }
      }
    }
    for (const auto& t : d.trials) {
      const fs::path p = dir / "series" / (std::to_string(t.index) + ".csv");
      if (fs::exists(p, ec)) d.series.emplace(t.index, load_series(p));
    }
    const bool has_png = fs::exists(dir / "terrain.png", ec);
    const bool has_json = fs::exists(dir / "terrain.json", ec);
    if (has_png != has_json) {
      throw ReportError((dir / (has_png ? "terrain.json" : "terrain.png")).string() +
                        ": missing (terrain.png and terrain.json come together)");
    }
    if (has_png) d.terrain = load_terrain(dir / "terrain.png", dir / "terrain.json");
  } catch (const CsvError& e) {
    throw ReportError(e.what());
  }
  return d;
}

}  // namespace msh::reports
