#include "vehicle/fault_table.hpp"

#include <cmath>
#include <stdexcept>

#include "config/reader.hpp"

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
// Runs `f`; a std::invalid_argument it throws becomes an InputError at `at`.
template <typename F>
void located(const config::Node& at, F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    at.fail(e.what());
  }
}
}  // namespace

FaultTable FaultTable::parse(const config::Node& list) {
  FaultTable table;
  if (!list || list.is_null()) return table;
  list.require_list("faults");
  for (const config::Node& item : list.items()) {
    item.require_map("fault", {"component", "type", "index", "onset", "end", "magnitude"});
    Fault f;
    const config::Node comp = item.required("component");
    const config::Node type = item.required("type");
    located(comp, [&] { f.component = parse_component(comp.as<std::string>("component")); });
    located(type, [&] { f.type = parse_type(type.as<std::string>("type")); });
    if (const config::Node idx = item["index"]) {
      f.index = idx.as<int>("index");
      if (f.index < 0) idx.fail("index must be >= 0");
    }
    const config::Node onset = item.required("onset");
    const double onset_s = onset.as<double>("onset");
    if (onset_s < 0.0) onset.fail("onset must be >= 0");
    f.onset = engine::SimTime::from_seconds(onset_s);
    if (const config::Node end = item["end"]) {
      f.end = engine::SimTime::from_seconds(end.as<double>("end"));
    }
    if (const config::Node mag = item["magnitude"]) f.magnitude = mag.as<double>("magnitude");
    located(item, [&] { table.add(f); });
  }
  return table;
}

}  // namespace msh::vehicle
