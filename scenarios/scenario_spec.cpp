#include "scenarios/scenario_spec.hpp"

#include "autonomy/coordinator.hpp"
#include "config/reader.hpp"
#include "scenarios/terrain_config.hpp"
#include "vehicle/fault_table.hpp"
#include "vehicle/power_budget.hpp"

namespace msh::scenarios {
namespace {

using config::Node;

int rate(const Node& map, const char* key, int fallback, int lo, int hi) {
  return static_cast<int>(map.number_in(key, fallback, lo, hi));
}

EventInjection parse_event(const Node& n) {
  n.require_map("event", {"event", "at_time_s", "on_state", "at_waypoint", "delay_s"});
  EventInjection e;
  e.event = n.need<std::string>("event");
  int triggers = 0;
  if (n["at_time_s"]) {
    e.trigger = EventInjection::Trigger::kAtTime;
    e.time_s = n.number_in("at_time_s", 0.0, 0.0, 1e6);
    ++triggers;
  }
  if (n["on_state"]) {
    e.trigger = EventInjection::Trigger::kOnState;
    e.state = n.need<std::string>("on_state");
    ++triggers;
  }
  if (n["at_waypoint"]) {
    e.trigger = EventInjection::Trigger::kAtWaypoint;
    e.waypoint = static_cast<int>(n.number_in("at_waypoint", 0, 0, 10000));
    ++triggers;
  }
  if (triggers != 1) {
    n.fail("event '" + e.event + "': give exactly one of at_time_s, on_state, at_waypoint");
  }
  e.delay_s = n.number_in("delay_s", 0.0, 0.0, 1e6);
  return e;
}

FaultInjection parse_fault(const Node& n) {
  n.require_map("fault", {"component", "index", "type", "onset_s", "magnitude"});
  FaultInjection f;
  f.component = n.need<std::string>("component");
  const char* components[] = {"rotor", "battery", "estimator", "lrf", "camera", "link"};
  bool known = false;
  for (const char* c : components)
    known = known || f.component == c;
  if (!known) {
    n["component"].fail("fault component '" + f.component +
                        "' is not one of rotor, battery, estimator, lrf, camera, link");
  }
  f.index = static_cast<int>(n.number_in("index", 0, 0, 64));
  f.type = n.need<std::string>("type");
  if (!fault_supported(f.component, f.type)) {
    n["type"].fail("fault " + f.component + "." + f.type + " is not modelled");
  }
  f.onset_s = n.number_in("onset_s", 0.0, 0.0, 1e6);
  f.magnitude = n.number_in("magnitude", 1.0, -1e6, 1e6);
  return f;
}

void read_terrain(const Node& root, ScenarioSpec* s) {
  const Node terrain = root.required("terrain");
  terrain.require_map("terrain", {"dem", "generate", "resolution_m"});
  if (terrain["dem"] && terrain["generate"]) {
    terrain.fail("terrain: give either 'dem' or 'generate', not both");
  }
  s->terrain_resolution_m = terrain.number_in("resolution_m", 0.5, 0.01, 100.0);
  if (terrain["dem"]) {
    s->dem_file = terrain["dem"].existing_file("dem");
  } else if (terrain["generate"]) {
    s->terrain_generate = parse_generator_params(terrain["generate"], s->terrain_resolution_m);
  } else {
    terrain.fail("terrain: give 'dem' (a file) or 'generate' (parameters)");
  }
}

void read_vehicle(const Node& root, ScenarioSpec* s) {
  const Node vehicle = root.required("vehicle");
  vehicle.require_map("vehicle", {"preset", "overrides"});
  if (!vehicle["preset"]) vehicle.fail("vehicle: missing required key 'preset'");
  s->vehicle_preset = vehicle["preset"].existing_file("preset");
  s->vehicle = vehicle::load_vehicle_params(s->vehicle_preset);
  if (const Node o = vehicle["overrides"]) vehicle::apply_vehicle_overrides(&s->vehicle, o);
}

void read_autonomy(const Node& root, ScenarioSpec* s) {
  const Node autonomy = root.required("autonomy");
  autonomy.require_map("autonomy", {"config", "params", "expected"});
  if (!autonomy["config"]) autonomy.fail("autonomy: missing required key 'config'");
  s->autonomy_config = autonomy["config"].existing_file("config");
  if (autonomy["expected"]) s->expected_fsm = autonomy["expected"].existing_file("expected");
  s->autonomy_parameters = autonomy::Coordinator::default_parameters(s->autonomy_config);
  if (const Node p = autonomy["params"]; p && !p.is_null()) {
    if (!p.is_map()) p.fail("params: expected a map");
    s->autonomy_parameters.load_yaml(p);
  }
  // The energy model's power and voltage are the vehicle's design figures (the preset's own
  // derivation), unless the scenario gives its own.
  const vehicle::PowerBudget budget = vehicle::hover_power_budget(s->vehicle);
  auto& params = s->autonomy_parameters;
  if (params.origin("healthguard.energy.hover_power_w") == "default")
    params.set("healthguard.energy.hover_power_w", budget.hover_power);
  if (params.origin("healthguard.energy.pack_voltage_v") == "default")
    params.set("healthguard.energy.pack_voltage_v", budget.pack_voltage);
}

void read_rates(const Node& r, Rates* rates) {
  r.require_map("rates", {"physics_hz", "controller_hz", "lrf_hz", "camera_hz", "autonomy_hz",
                          "telemetry_hz", "trace_hz"});
  rates->physics_hz = rate(r, "physics_hz", rates->physics_hz, 50, 10000);
  rates->controller_hz = rate(r, "controller_hz", rates->controller_hz, 10, 10000);
  rates->lrf_hz = rate(r, "lrf_hz", rates->lrf_hz, 1, 1000);
  rates->camera_hz = rate(r, "camera_hz", rates->camera_hz, 1, 100);
  rates->autonomy_hz = rate(r, "autonomy_hz", rates->autonomy_hz, 1, 1000);
  rates->telemetry_hz = rate(r, "telemetry_hz", rates->telemetry_hz, 1, 1000);
  rates->trace_hz = rate(r, "trace_hz", rates->trace_hz, 1, 1000);
}

// environment, battery, events, faults and limits.
void read_conditions(const Node& root, ScenarioSpec* s) {
  if (const Node env = root["environment"]) {
    env.require_map("environment", {"wind_mps", "gust_mps"});
    s->wind_mps = env.number_in("wind_mps", 0.0, 0.0, 50.0);
    s->gust_mps = env.number_in("gust_mps", 0.0, 0.0, 50.0);
  }
  if (const Node bat = root["battery"]) {
    bat.require_map("battery", {"initial_soc"});
    s->initial_soc = bat.number_in("initial_soc", 1.0, 0.0, 1.0);
  }
  if (const Node ev = root["events"]) {
    ev.require_list("events");
    for (const Node& e : ev.items())
      s->events.push_back(parse_event(e));
  }
  if (const Node fa = root["faults"]) {
    fa.require_list("faults");
    for (const Node& f : fa.items())
      s->faults.push_back(parse_fault(f));
  }
  if (const Node lim = root["limits"]) {
    lim.require_map("limits", {"max_sim_time_s"});
    s->max_sim_time_s = lim.number_in("max_sim_time_s", s->max_sim_time_s, 1.0, 1e6);
  }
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
  const Node root = Node::load_file(path);
  root.require_map("scenario",
                   {"name", "description", "seed", "terrain", "vehicle", "mission", "autonomy",
                    "rates", "environment", "battery", "events", "faults", "limits"});
  ScenarioSpec s;
  s.file = path;
  s.name = root.need<std::string>("name");
  s.seed = root.get<std::uint64_t>("seed", 1);
  read_terrain(root, &s);
  read_vehicle(root, &s);
  s.mission_plan = root.required("mission").existing_file("mission");
  read_autonomy(root, &s);
  if (const Node r = root["rates"]) read_rates(r, &s.rates);
  read_conditions(root, &s);
  return s;
}

}  // namespace msh::scenarios
