#include "montecarlo/campaign_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/rng.hpp"
#include "scenarios/yaml_checker.hpp"

namespace msh::montecarlo {
namespace {

using scenarios::YamlChecker;

InjectionStates parse_states(const YamlChecker& yc, const YAML::Node& n, const std::string& what,
                             bool zero_ok = false) {
  if (!n || !n.IsMap() || n.size() == 0) {
    yc.fail(n, what + ": expected a map of state name -> max delay after entry [s]");
  }
  InjectionStates s;
  for (const auto& kv : n) {
    s.names.push_back(kv.first.Scalar());
    const double d = yc.as<double>(kv.second, what + "." + kv.first.Scalar());
    const bool ok = (zero_ok ? d >= 0.0 : d > 0.0) && d <= 1e5;
    if (!ok)
      yc.fail(kv.second, what + ": max delay must be in " + (zero_ok ? "[" : "(") + "0, 1e5] s");
    s.max_delay_s.push_back(d);
  }
  return s;
}

Strata parse_strata(const YamlChecker& yc, const YAML::Node& n) {
  yc.require_map(n, "strata", {"states", "counts"});
  Strata st;
  st.states = parse_states(yc, n["states"], "strata.states", true);
  const YAML::Node counts = n["counts"];
  if (!counts || !counts.IsMap() || counts.size() == 0) {
    yc.fail(n, "strata.counts: expected a map of event name -> trials per state");
  }
  for (const auto& kv : counts) {
    const std::string ev = kv.first.Scalar();
    if (std::find(st.events.begin(), st.events.end(), ev) != st.events.end()) {
      yc.fail(kv.first, "strata.counts: event '" + ev + "' listed twice");
    }
    if (!kv.second.IsSequence() || kv.second.size() != st.states.names.size()) {
      yc.fail(kv.second, "strata.counts." + ev + ": expected a list of " +
                             std::to_string(st.states.names.size()) +
                             " trial counts, one per state of strata.states");
    }
    std::vector<std::uint64_t> row;
    for (const auto& c : kv.second) {
      const auto v = yc.as<std::int64_t>(c, "strata.counts." + ev);
      if (v < 0 || v > 1000000) yc.fail(c, "strata.counts." + ev + ": expected 0..1000000");
      row.push_back(static_cast<std::uint64_t>(v));
    }
    st.events.push_back(ev);
    st.counts.push_back(row);
  }
  return st;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// Fixed draw order, independent of the YAML's key order, so a campaign file's layout never
// changes its trials. Stream ids within the dispersion RNG are fixed per parameter.
enum DispersionStream : std::uint64_t {
  kTerrainSeed = 1,
  kWaypoints,
  kMissionLength,
  kWind,
  kCapacity,
  kInitialSoc,
  kNoise,
  kEvent,
  kFault,
};

engine::Rng stream(const CampaignSpec& spec, std::uint64_t index, DispersionStream s) {
  const std::uint64_t base = engine::derive_seed(
      spec.seed, index, static_cast<std::uint64_t>(engine::Stream::kDispersion));
  return engine::Rng(engine::derive_seed(base, 0, s));
}

}  // namespace

CampaignSpec load_campaign_spec(const std::string& path) {
  const YAML::Node root = YamlChecker::load_file(path);
  const YamlChecker yc(path);
  yc.require_map(
      root, "campaign",
      {"name", "description", "scenario", "seed", "trials", "dispersions", "enumerate", "strata"});
  CampaignSpec c;
  c.file = path;
  c.name = yc.need<std::string>(root, "name");
  c.description = yc.get<std::string>(root, "description", "");
  if (!root["scenario"]) yc.fail(root, "missing required key 'scenario'");
  c.scenario = yc.existing_file(root["scenario"], "scenario");
  c.seed = yc.get<std::uint64_t>(root, "seed", 1);
  if (root["trials"]) {
    const double t = yc.number_in(root, "trials", 0, 1, 1e7);
    if (t != std::floor(t)) yc.fail(root["trials"], "trials: expected an integer");
    c.trials = static_cast<std::uint64_t>(t);
  }

  if (const YAML::Node d = root["dispersions"]) {
    yc.require_map(d, "dispersions",
                   {"event", "fault", "waypoints", "mission_length_m", "wind_mps",
                    "battery_capacity_scale", "initial_soc", "sensor_noise_scale", "terrain_seed"});
    auto dist = [&](const char* key, std::optional<Distribution>* out) {
      if (d[key]) *out = Distribution::parse(yc, d[key], std::string("dispersions.") + key);
    };
    dist("waypoints", &c.waypoints);
    dist("mission_length_m", &c.mission_length_m);
    dist("wind_mps", &c.wind_mps);
    dist("battery_capacity_scale", &c.battery_capacity_scale);
    dist("initial_soc", &c.initial_soc);
    dist("sensor_noise_scale", &c.sensor_noise_scale);
    dist("terrain_seed", &c.terrain_seed);
    if (const YAML::Node e = d["event"]) {
      yc.require_map(e, "dispersions.event", {"names", "weights", "states"});
      EventDispersion ed;
      ed.events = Choice::parse(yc, e["names"], e["weights"], "dispersions.event.names");
      ed.states = parse_states(yc, e["states"], "dispersions.event.states", true);
      c.event = ed;
    }
    if (const YAML::Node f = d["fault"]) {
      yc.require_map(f, "dispersions.fault", {"kinds", "onset_s", "probability"});
      FaultDispersion fd;
      if (!f["kinds"] || !f["kinds"].IsSequence() || f["kinds"].size() == 0) {
        yc.fail(f, "dispersions.fault.kinds: expected a non-empty list");
      }
      for (const auto& k : f["kinds"]) {
        yc.require_map(k, "fault kind",
                       {"component", "type", "index_count", "magnitude", "weight"});
        FaultKind fk;
        fk.component = yc.need<std::string>(k, "component");
        fk.type = yc.need<std::string>(k, "type");
        if (!scenarios::fault_supported(fk.component, fk.type)) {
          yc.fail(k, "fault " + fk.component + "." + fk.type + " is not modelled");
        }
        fk.index_count = static_cast<int>(yc.number_in(k, "index_count", 1, 1, 64));
        if (k["magnitude"]) fk.magnitude = Distribution::parse(yc, k["magnitude"], "magnitude");
        fk.weight = yc.number_in(k, "weight", 1.0, 0.0, 1e9);
        fd.kinds.push_back(fk);
      }
      if (!f["onset_s"]) yc.fail(f, "dispersions.fault: missing required key 'onset_s'");
      fd.onset_s = Distribution::parse(yc, f["onset_s"], "dispersions.fault.onset_s");
      fd.probability = yc.number_in(f, "probability", 1.0, 0.0, 1.0);
      c.fault = fd;
    }
  }
  if (const YAML::Node e = root["enumerate"]) {
    yc.require_map(e, "enumerate", {"events", "states", "repeats"});
    Enumeration en;
    const Choice names = Choice::parse(yc, e["events"], YAML::Node(), "enumerate.events");
    en.events = names.names;
    en.states = parse_states(yc, e["states"], "enumerate.states", true);
    en.repeats = static_cast<int>(yc.number_in(e, "repeats", 1, 1, 10000));
    const std::uint64_t n =
        en.events.size() * en.states.names.size() * static_cast<std::uint64_t>(en.repeats);
    if (c.trials != 0 && c.trials != n) {
      yc.fail(root["trials"], "trials: " + std::to_string(c.trials) +
                                  " does not match enumerate (" + std::to_string(n) +
                                  " = events x states x repeats); omit it");
    }
    c.trials = n;
    if (c.event) yc.fail(e, "enumerate and dispersions.event cannot both be given");
    c.enumerate = en;
  }
  if (const YAML::Node s = root["strata"]) {
    if (c.event || c.enumerate) {
      yc.fail(s, "strata cannot be combined with dispersions.event or enumerate");
    }
    c.strata = parse_strata(yc, s);
    std::uint64_t n = 0;
    for (const auto& row : c.strata->counts) {
      for (const std::uint64_t k : row)
        n += k;
    }
    if (n == 0) yc.fail(s, "strata.counts: no trials");
    if (c.trials != 0 && c.trials != n) {
      yc.fail(root["trials"], "trials: " + std::to_string(c.trials) +
                                  " does not match the sum of strata.counts (" + std::to_string(n) +
                                  "); omit it");
    }
    c.trials = n;
  }
  if (c.trials == 0) yc.fail(root, "missing required key 'trials'");
  return c;
}

TrialPlan plan_trial(const CampaignSpec& spec, std::uint64_t index) {
  TrialPlan p;
  p.index = index;
  p.seed = engine::derive_seed(spec.seed, index, 0);
  auto disperse = [&](const std::optional<Distribution>& d, DispersionStream s, const char* name,
                      auto setter) {
    if (!d) return;
    engine::Rng rng = stream(spec, index, s);
    const double v = d->draw(rng);
    setter(v);
    p.dispersed.emplace_back(name, fmt(v));
  };
  auto& o = p.overrides;
  disperse(spec.terrain_seed, kTerrainSeed, "terrain_seed",
           [&](double v) { o.terrain_seed = static_cast<std::uint64_t>(v); });
  disperse(spec.waypoints, kWaypoints, "waypoints",
           [&](double v) { o.waypoints = static_cast<int>(std::lround(v)); });
  disperse(spec.mission_length_m, kMissionLength, "mission_length_m",
           [&](double v) { o.mission_length_m = v; });
  disperse(spec.wind_mps, kWind, "wind_mps", [&](double v) { o.wind_mps = v; });
  disperse(spec.battery_capacity_scale, kCapacity, "battery_capacity_scale",
           [&](double v) { o.battery_capacity_scale = v; });
  disperse(spec.initial_soc, kInitialSoc, "initial_soc", [&](double v) { o.initial_soc = v; });
  disperse(spec.sensor_noise_scale, kNoise, "sensor_noise_scale",
           [&](double v) { o.sensor_noise_scale = v; });

  auto inject = [&](const std::string& event, const InjectionStates& states, std::size_t si,
                    engine::Rng& rng) {
    scenarios::EventInjection e;
    e.event = event;
    e.trigger = scenarios::EventInjection::Trigger::kOnState;
    e.state = states.names[si];
    e.delay_s = rng.uniform(0.0, states.max_delay_s[si]);
    o.events.push_back(e);
  };
  if (spec.event) {
    engine::Rng rng = stream(spec, index, kEvent);
    const std::string& ev = spec.event->events.draw(rng);
    const std::size_t si = rng.uniform_index(spec.event->states.names.size());
    inject(ev, spec.event->states, si, rng);
  }
  if (spec.enumerate) {
    const auto& en = *spec.enumerate;
    const std::uint64_t cell = index % (en.events.size() * en.states.names.size());
    engine::Rng rng = stream(spec, index, kEvent);
    inject(en.events[cell / en.states.names.size()], en.states, cell % en.states.names.size(), rng);
  }
  if (spec.strata) {
    const Strata& st = *spec.strata;
    std::uint64_t first = 0;
    for (std::size_t e = 0; e < st.events.size(); ++e) {
      for (std::size_t s = 0; s < st.states.names.size(); ++s) {
        if (index < first + st.counts[e][s]) {
          engine::Rng rng = stream(spec, index, kEvent);
          inject(st.events[e], st.states, s, rng);
          e = st.events.size() - 1;  // done: leave both loops
          break;
        }
        first += st.counts[e][s];
      }
    }
  }
  if (spec.fault) {
    engine::Rng rng = stream(spec, index, kFault);
    if (rng.bernoulli(spec.fault->probability)) {
      std::vector<double> w;
      for (const auto& k : spec.fault->kinds)
        w.push_back(k.weight);
      const FaultKind& k = spec.fault->kinds[rng.choose_weighted(w)];
      scenarios::FaultInjection f;
      f.component = k.component;
      f.type = k.type;
      f.index = static_cast<int>(rng.uniform_index(static_cast<std::uint64_t>(k.index_count)));
      f.magnitude = k.magnitude.draw(rng);
      f.onset_s = spec.fault->onset_s.draw(rng);
      o.faults.push_back(f);
    }
  }
  return p;
}

}  // namespace msh::montecarlo
