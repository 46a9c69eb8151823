#include "vehicle/fault_table.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

namespace msh::vehicle {

bool FaultTable::supported(FaultComponent c, FaultType t) {
  switch (c) {
    case FaultComponent::kRotor:  // the rotor and the battery support the same faults
    case FaultComponent::kBattery:
      return t == FaultType::kOff || t == FaultType::kStuck || t == FaultType::kDegraded ||
             t == FaultType::kNoisy;
    case FaultComponent::kEstimator:
      return t != FaultType::kOffset;
    case FaultComponent::kLrf:
      return true;
    case FaultComponent::kCamera:
      return t == FaultType::kOff || t == FaultType::kStuck || t == FaultType::kDegraded ||
             t == FaultType::kNoisy;
  }
  return false;
}

void FaultTable::add(const Fault& f) {
  if (!supported(f.component, f.type)) {
    throw std::invalid_argument(std::string("fault ") + name(f.component) + "/" + name(f.type) +
                                " is not modelled");
  }
  if (!std::isfinite(f.magnitude)) throw std::invalid_argument("fault magnitude must be finite");
  const bool fraction =
      (f.type == FaultType::kDegraded && f.component != FaultComponent::kEstimator);
  if (fraction && (f.magnitude < 0.0 || f.magnitude > 1.0)) {
    throw std::invalid_argument(std::string("fault ") + name(f.component) +
                                "/degraded: magnitude is a fraction in [0, 1]");
  }
  if (f.type != FaultType::kOffset && f.magnitude < 0.0) {
    throw std::invalid_argument("fault magnitude must be >= 0");
  }
  if (f.end <= f.onset) throw std::invalid_argument("fault end must be after its onset");
  if (f.component != FaultComponent::kRotor && f.index != -1) {
    throw std::invalid_argument("only rotor faults take an index");
  }
  faults_.push_back(f);
}

const Fault* FaultTable::active(FaultComponent c, FaultType t, int index,
                                engine::SimTime now) const {
  for (const auto& f : faults_) {
    if (f.component == c && f.type == t && (f.index == -1 || f.index == index) && now >= f.onset &&
        now < f.end) {
      return &f;
    }
  }
  return nullptr;
}

bool FaultTable::any_active(FaultComponent c, int index, engine::SimTime now) const {
  for (const auto& f : faults_) {
    if (f.component == c && (f.index == -1 || f.index == index) && now >= f.onset && now < f.end) {
      return true;
    }
  }
  return false;
}

FaultComponent FaultTable::parse_component(const std::string& s) {
  if (s == "rotor") return FaultComponent::kRotor;
  if (s == "battery") return FaultComponent::kBattery;
  if (s == "estimator") return FaultComponent::kEstimator;
  if (s == "lrf") return FaultComponent::kLrf;
  if (s == "camera") return FaultComponent::kCamera;
  throw std::invalid_argument("unknown fault component '" + s +
                              "' (rotor, battery, estimator, lrf, camera)");
}

FaultType FaultTable::parse_type(const std::string& s) {
  if (s == "off") return FaultType::kOff;
  if (s == "stuck") return FaultType::kStuck;
  if (s == "degraded") return FaultType::kDegraded;
  if (s == "noisy") return FaultType::kNoisy;
  if (s == "delayed") return FaultType::kDelayed;
  if (s == "offset") return FaultType::kOffset;
  throw std::invalid_argument("unknown fault type '" + s +
                              "' (off, stuck, degraded, noisy, delayed, offset)");
}

const char* FaultTable::name(FaultComponent c) {
  switch (c) {
    case FaultComponent::kRotor:
      return "rotor";
    case FaultComponent::kBattery:
      return "battery";
    case FaultComponent::kEstimator:
      return "estimator";
    case FaultComponent::kLrf:
      return "lrf";
    case FaultComponent::kCamera:
      return "camera";
  }
  return "?";
}

const char* FaultTable::name(FaultType t) {
  switch (t) {
    case FaultType::kOff:
      return "off";
    case FaultType::kStuck:
      return "stuck";
    case FaultType::kDegraded:
      return "degraded";
    case FaultType::kNoisy:
      return "noisy";
    case FaultType::kDelayed:
      return "delayed";
    case FaultType::kOffset:
      return "offset";
  }
  return "?";
}

namespace {
[[noreturn]] void fault_error(const std::string& source, const YAML::Node& n,
                              const std::string& what) {
  const YAML::Mark m = n.Mark();
  throw std::invalid_argument(source + ":" + std::to_string(m.line + 1) + ":" +
                              std::to_string(m.column + 1) + ": " + what);
}
}  // namespace

FaultTable FaultTable::parse(const YAML::Node& list, const std::string& source) {
  FaultTable table;
  if (!list || list.IsNull()) return table;
  if (!list.IsSequence()) fault_error(source, list, "faults must be a list");
  static const std::set<std::string> kKeys = {"component", "type", "index",
                                              "onset",     "end",  "magnitude"};
  for (const auto& item : list) {
    if (!item.IsMap()) fault_error(source, item, "a fault must be a map");
    for (const auto& kv : item) {
      if (!kKeys.contains(kv.first.as<std::string>())) {
        fault_error(source, kv.first, "unknown fault key '" + kv.first.as<std::string>() + "'");
      }
    }
    auto text = [&](const char* key) {
      const YAML::Node v = item[key];
      if (!v || !v.IsScalar()) fault_error(source, item, std::string("fault needs '") + key + "'");
      return v;
    };
    auto number = [&](const YAML::Node& v, const char* key) {
      try {
        const double d = v.as<double>();
        if (!std::isfinite(d)) throw YAML::Exception(v.Mark(), "");
        return d;
      } catch (const YAML::Exception&) {
        fault_error(source, v, std::string("'") + key + "' must be a finite number");
      }
    };
    Fault f;
    const YAML::Node comp = text("component");
    const YAML::Node type = text("type");
    try {
      f.component = parse_component(comp.as<std::string>());
    } catch (const std::invalid_argument& e) {
      fault_error(source, comp, e.what());
    }
    try {
      f.type = parse_type(type.as<std::string>());
    } catch (const std::invalid_argument& e) {
      fault_error(source, type, e.what());
    }
    if (const YAML::Node idx = item["index"]) {
      try {
        f.index = idx.as<int>();
      } catch (const YAML::Exception&) {
        fault_error(source, idx, "'index' must be an integer");
      }
      if (f.index < 0) fault_error(source, idx, "'index' must be >= 0");
    }
    const double onset = number(text("onset"), "onset");
    if (onset < 0.0) fault_error(source, item["onset"], "'onset' must be >= 0");
    f.onset = engine::SimTime::from_seconds(onset);
    if (const YAML::Node end = item["end"]) {
      f.end = engine::SimTime::from_seconds(number(end, "end"));
    }
    if (const YAML::Node mag = item["magnitude"]) f.magnitude = number(mag, "magnitude");
    try {
      table.add(f);
    } catch (const std::invalid_argument& e) {
      fault_error(source, item, e.what());
    }
  }
  return table;
}

}  // namespace msh::vehicle
