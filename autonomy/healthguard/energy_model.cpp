#include "autonomy/healthguard/energy_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace msh::autonomy {

namespace {

/// One `healthguard.energy.*` parameter: its member, range and description.
struct Field {
  const char* name;
  double EnergyConfig::*member;
  double lo;
  double hi;
  const char* doc;
};
constexpr Field kFields[] = {
    {"hover_power_w", &EnergyConfig::hover_power_w, 0.0, 1.0e6,
     "electrical power in the air, 0 = unknown: no energy checks [W]"},
    {"pack_voltage_v", &EnergyConfig::pack_voltage_v, 0.0, 1.0e4,
     "mean pack voltage under the hover load, 0 = unknown [V]"},
    {"floor_soc", &EnergyConfig::floor_soc, 0.0, 1.0,
     "charge below this state of charge is not usable [-]"},
    {"reserve", &EnergyConfig::reserve, 0.0, 10.0, "fraction added to every energy estimate [-]"},
    {"waypoint_overhead_s", &EnergyConfig::waypoint_overhead_s, 0.0, 600.0,
     "time a waypoint adds for braking into and accelerating out of it [s]"},
    {"landing_time_s", &EnergyConfig::landing_time_s, 0.0, 3600.0,
     "time the Land state needs: search, approach, touchdown [s]"},
    {"power_time_constant_s", &EnergyConfig::power_time_constant_s, 0.0, 3600.0,
     "low-pass of the measured power [s]"},
};

std::string key(const Field& f) {
  return std::string("healthguard.energy.") + f.name;
}

/// The gauge's full-charge capacity, else the configured one (0: unknown) [Ah].
double capacity_ah(const BatteryStatus& battery, double fallback_ah) {
  return std::isfinite(battery.full_charge_ah) && battery.full_charge_ah > 0.0
             ? battery.full_charge_ah
             : fallback_ah;
}

}  // namespace

void EnergyConfig::declare_parameters(ParameterServer* params) {
  const EnergyConfig c;
  for (const Field& f : kFields)
    params->declare(key(f), c.*f.member, f.lo, f.hi, f.doc);
}

EnergyConfig EnergyConfig::from_params(const ParameterServer& params) {
  EnergyConfig c;
  for (const Field& f : kFields)
    c.*f.member = params.get<double>(key(f));
  return c;
}

std::string EnergyEstimate::describe() const {
  if (!known) return "energy unknown (no power model, capacity or state of charge)";
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "needs %.0f Wh (%.0f s in the air at %.0f W with reserve), has %.0f Wh usable "
                "(SoC %.3f of %.2f Ah)",
                needed_wh, flight_s, power_w, available_wh, soc, capacity_ah);
  return buf;
}

double EnergyModel::usable_wh(const BatteryStatus& battery, double fallback_capacity_ah) const {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  if (!configured() || !battery.valid || !std::isfinite(battery.state_of_charge)) return kNaN;
  const double cap = capacity_ah(battery, fallback_capacity_ah);
  if (!(cap > 0.0)) return kNaN;
  return (battery.state_of_charge - config_.floor_soc) * cap * config_.pack_voltage_v;
}

double EnergyModel::plan_time_s(const MissionPlan& plan, std::size_t first,
                                const Eigen::Vector3d& start, const StatsOptions& options) const {
  if (first >= plan.waypoints.size()) return 0.0;
  MissionPlan rest;
  rest.default_speed_mps = plan.default_speed_mps;
  rest.waypoints.assign(plan.waypoints.begin() + static_cast<std::ptrdiff_t>(first),
                        plan.waypoints.end());
  const MissionStats st = rest.statistics(options, start);
  return st.duration_s + config_.waypoint_overhead_s * static_cast<double>(rest.waypoints.size());
}

EnergyEstimate EnergyModel::estimate(double flight_s, bool with_landing, double power_w,
                                     const BatteryStatus& battery,
                                     double fallback_capacity_ah) const {
  EnergyEstimate e;
  e.flight_s = flight_s + (with_landing ? config_.landing_time_s : 0.0);
  e.power_w = std::max(power_w, config_.hover_power_w);
  e.needed_wh = e.flight_s * e.power_w / 3600.0 * (1.0 + config_.reserve);
  e.available_wh = usable_wh(battery, fallback_capacity_ah);
  e.soc = battery.state_of_charge;
  e.capacity_ah = capacity_ah(battery, fallback_capacity_ah);
  e.known = std::isfinite(e.available_wh);
  return e;
}

}  // namespace msh::autonomy
