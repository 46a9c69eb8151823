#include "scenarios/scenario_spec.hpp"

#include <filesystem>

#include "scenarios/yaml_checker.hpp"
#include "vehicle/fault_table.hpp"

namespace msh::scenarios {
namespace {

namespace fs = std::filesystem;

std::string resolve(const YamlChecker& yc, const YAML::Node& node, const char* what) {
  return yc.existing_file(node, what);
}

int rate(const YamlChecker& yc, const YAML::Node& map, const char* key, int fallback, int lo,
         int hi) {
  return static_cast<int>(yc.number_in(map, key, fallback, lo, hi));
}

EventInjection parse_event(const YamlChecker& yc, const YAML::Node& n) {
  yc.require_map(n, "event", {"event", "at_time_s", "on_state", "at_waypoint", "delay_s"});
  EventInjection e;
  e.event = yc.need<std::string>(n, "event");
  int triggers = 0;
  if (n["at_time_s"]) {
    e.trigger = EventInjection::Trigger::kAtTime;
    e.time_s = yc.number_in(n, "at_time_s", 0.0, 0.0, 1e6);
    ++triggers;
  }
  if (n["on_state"]) {
    e.trigger = EventInjection::Trigger::kOnState;
    e.state = yc.need<std::string>(n, "on_state");
    ++triggers;
  }
  if (n["at_waypoint"]) {
    e.trigger = EventInjection::Trigger::kAtWaypoint;
    e.waypoint = static_cast<int>(yc.number_in(n, "at_waypoint", 0, 0, 10000));
    ++triggers;
  }
  if (triggers != 1) {
    yc.fail(n, "event '" + e.event + "': give exactly one of at_time_s, on_state, at_waypoint");
  }
  e.delay_s = yc.number_in(n, "delay_s", 0.0, 0.0, 1e6);
  return e;
}

FaultInjection parse_fault(const YamlChecker& yc, const YAML::Node& n) {
  yc.require_map(n, "fault", {"component", "index", "type", "onset_s", "magnitude"});
  FaultInjection f;
  f.component = yc.need<std::string>(n, "component");
  const char* components[] = {"rotor", "battery", "estimator", "lrf", "camera", "link"};
  bool known = false;
  for (const char* c : components)
    known = known || f.component == c;
  if (!known) {
    yc.fail(n["component"], "fault component '" + f.component +
                                "' is not one of rotor, battery, estimator, lrf, camera, link");
  }
  f.index = static_cast<int>(yc.number_in(n, "index", 0, 0, 64));
  f.type = yc.need<std::string>(n, "type");
  if (!fault_supported(f.component, f.type)) {
    yc.fail(n["type"], "fault " + f.component + "." + f.type + " is not modelled");
  }
  f.onset_s = yc.number_in(n, "onset_s", 0.0, 0.0, 1e6);
  f.magnitude = yc.number_in(n, "magnitude", 1.0, -1e6, 1e6);
  return f;
}

}  // namespace

bool fault_supported(const std::string& component, const std::string& type) {
  if (component == "link") return type == "off";  // the link can only be cut
  try {
    return vehicle::FaultTable::supported(vehicle::FaultTable::parse_component(component),
                                          vehicle::FaultTable::parse_type(type));
  } catch (const std::invalid_argument&) {
    return false;
  }
}

ScenarioSpec load_scenario_spec(const std::string& path) {
  const YAML::Node root = YamlChecker::load_file(path);
  const YamlChecker yc(path);
  yc.require_map(root, "scenario",
                 {"name", "description", "seed", "terrain", "vehicle", "mission", "autonomy",
                  "rates", "environment", "battery", "events", "faults", "limits"});
  ScenarioSpec s;
  s.file = path;
  s.name = yc.need<std::string>(root, "name");
  s.seed = yc.get<std::uint64_t>(root, "seed", 1);

  const YAML::Node terrain = root["terrain"];
  if (!terrain) yc.fail(root, "missing required key 'terrain'");
  yc.require_map(terrain, "terrain", {"dem", "generate", "resolution_m"});
  if (terrain["dem"] && terrain["generate"]) {
    yc.fail(terrain, "terrain: give either 'dem' or 'generate', not both");
  }
  if (terrain["dem"]) {
    s.dem_file = resolve(yc, terrain["dem"], "dem");
  } else if (terrain["generate"]) {
    s.terrain_generate = terrain["generate"];
    if (!s.terrain_generate.IsMap()) yc.fail(s.terrain_generate, "generate: expected a map");
  } else {
    yc.fail(terrain, "terrain: give 'dem' (a file) or 'generate' (parameters)");
  }
  s.terrain_resolution_m = yc.number_in(terrain, "resolution_m", 0.5, 0.01, 100.0);

  const YAML::Node vehicle = root["vehicle"];
  if (!vehicle) yc.fail(root, "missing required key 'vehicle'");
  yc.require_map(vehicle, "vehicle", {"preset", "overrides"});
  if (!vehicle["preset"]) yc.fail(vehicle, "vehicle: missing required key 'preset'");
  s.vehicle_preset = resolve(yc, vehicle["preset"], "preset");
  if (vehicle["overrides"]) s.vehicle_overrides = vehicle["overrides"];

  if (!root["mission"]) yc.fail(root, "missing required key 'mission'");
  s.mission_plan = resolve(yc, root["mission"], "mission");

  const YAML::Node autonomy = root["autonomy"];
  if (!autonomy) yc.fail(root, "missing required key 'autonomy'");
  yc.require_map(autonomy, "autonomy", {"config", "params", "expected"});
  if (!autonomy["config"]) yc.fail(autonomy, "autonomy: missing required key 'config'");
  s.autonomy_config = resolve(yc, autonomy["config"], "config");
  if (autonomy["expected"]) s.expected_fsm = resolve(yc, autonomy["expected"], "expected");
  if (autonomy["params"]) s.autonomy_params = autonomy["params"];

  if (const YAML::Node r = root["rates"]) {
    yc.require_map(r, "rates",
                   {"physics_hz", "controller_hz", "lrf_hz", "camera_hz", "autonomy_hz",
                    "telemetry_hz", "trace_hz"});
    s.rates.physics_hz = rate(yc, r, "physics_hz", s.rates.physics_hz, 50, 10000);
    s.rates.controller_hz = rate(yc, r, "controller_hz", s.rates.controller_hz, 10, 10000);
    s.rates.lrf_hz = rate(yc, r, "lrf_hz", s.rates.lrf_hz, 1, 1000);
    s.rates.camera_hz = rate(yc, r, "camera_hz", s.rates.camera_hz, 1, 100);
    s.rates.autonomy_hz = rate(yc, r, "autonomy_hz", s.rates.autonomy_hz, 1, 1000);
    s.rates.telemetry_hz = rate(yc, r, "telemetry_hz", s.rates.telemetry_hz, 1, 1000);
    s.rates.trace_hz = rate(yc, r, "trace_hz", s.rates.trace_hz, 1, 1000);
  }
  if (const YAML::Node env = root["environment"]) {
    yc.require_map(env, "environment", {"wind_mps", "gust_mps"});
    s.wind_mps = yc.number_in(env, "wind_mps", 0.0, 0.0, 50.0);
    s.gust_mps = yc.number_in(env, "gust_mps", 0.0, 0.0, 50.0);
  }
  if (const YAML::Node bat = root["battery"]) {
    yc.require_map(bat, "battery", {"initial_soc"});
    s.initial_soc = yc.number_in(bat, "initial_soc", 1.0, 0.0, 1.0);
  }
  if (const YAML::Node ev = root["events"]) {
    if (!ev.IsSequence()) yc.fail(ev, "events: expected a list");
    for (const auto& e : ev)
      s.events.push_back(parse_event(yc, e));
  }
  if (const YAML::Node fa = root["faults"]) {
    if (!fa.IsSequence()) yc.fail(fa, "faults: expected a list");
    for (const auto& f : fa)
      s.faults.push_back(parse_fault(yc, f));
  }
  if (const YAML::Node lim = root["limits"]) {
    yc.require_map(lim, "limits", {"max_sim_time_s"});
    s.max_sim_time_s = yc.number_in(lim, "max_sim_time_s", s.max_sim_time_s, 1.0, 1e6);
  }
  return s;
}

}  // namespace msh::scenarios
