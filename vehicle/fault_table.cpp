#include "vehicle/fault_table.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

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

namespace {

// The names of the components and the fault types: name, parse_component / parse_type and their
// error messages all read these.
constexpr std::pair<FaultComponent, const char*> kComponentNames[] = {
    {FaultComponent::kRotor, "rotor"},
    {FaultComponent::kBattery, "battery"},
    {FaultComponent::kEstimator, "estimator"},
    {FaultComponent::kLrf, "lrf"},
    {FaultComponent::kCamera, "camera"}};
constexpr std::pair<FaultType, const char*> kTypeNames[] = {
    {FaultType::kOff, "off"},           {FaultType::kStuck, "stuck"},
    {FaultType::kDegraded, "degraded"}, {FaultType::kNoisy, "noisy"},
    {FaultType::kDelayed, "delayed"},   {FaultType::kOffset, "offset"}};

template <class E, std::size_t N>
const char* name_in(const std::pair<E, const char*> (&names)[N], E e) {
  for (const auto& [value, name] : names) {
    if (value == e) return name;
  }
  return "?";
}

// The value named `s`; else std::invalid_argument "unknown fault <what> 's' (all names)".
template <class E, std::size_t N>
E parse_in(const std::pair<E, const char*> (&names)[N], const std::string& s, const char* what) {
  std::string all;
  for (const auto& [value, name] : names) {
    if (s == name) return value;
    if (!all.empty()) all += ", ";
    all += name;
  }
  throw std::invalid_argument(std::string("unknown fault ") + what + " '" + s + "' (" + all + ")");
}

}  // namespace

FaultComponent FaultTable::parse_component(const std::string& s) {
  return parse_in(kComponentNames, s, "component");
}

FaultType FaultTable::parse_type(const std::string& s) {
  return parse_in(kTypeNames, s, "type");
}

const char* FaultTable::name(FaultComponent c) {
  return name_in(kComponentNames, c);
}

const char* FaultTable::name(FaultType t) {
  return name_in(kTypeNames, t);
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
