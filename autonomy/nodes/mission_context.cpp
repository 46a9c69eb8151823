#include "autonomy/nodes/mission_context.hpp"

namespace msh::autonomy::nodes {

namespace {
constexpr const char* kPrefix = "autonomy.nodes.";
std::string key(const char* name) {
  return std::string(kPrefix) + name;
}
}  // namespace

// Defaults: PX4-like speeds (MPC_LAND_SPEED 0.7 m/s, MPC_Z_VEL_MAX_DN 1.5 m/s), takeoff to
// 5 m as in the paper's field tests; the rest are mission-design choices (docs/autonomy.md).
void MissionNodeConfig::declare_parameters(ParameterServer* p) {
  const MissionNodeConfig d;
  p->declare(key("takeoff_altitude"), d.takeoff_altitude, 0.5, 100.0,
             "takeoff altitude when the plan has no takeoff waypoint [m]");
  p->declare(key("climb_speed"), d.climb_speed, 0.1, 5.0, "takeoff climb speed [m/s]");
  p->declare(key("takeoff_timeout_factor"), d.takeoff_timeout_factor, 1.0, 10.0,
             "takeoff Timeout = factor * distance / speed + slack [-]");
  p->declare(key("takeoff_timeout_slack_s"), d.takeoff_timeout_slack_s, 0.0, 60.0,
             "takeoff Timeout slack [s]");
  p->declare(key("altitude_tolerance"), d.altitude_tolerance, 0.05, 5.0,
             "altitude reached within [m]");
  p->declare(key("mode_timeout_s"), d.mode_timeout_s, 0.1, 30.0,
             "SetMode/Arm/Disarm give up after [s]");
  p->declare(key("min_soc"), d.min_soc, 0.0, 1.0, "HealthCheck minimum state of charge [-]");
  p->declare(key("min_confidence"), d.min_confidence, 0.0, 1.0,
             "HealthCheck minimum estimator confidence [-]");
  p->declare(key("descend_speed"), d.descend_speed, 0.1, 5.0, "Descend speed [m/s]");
  p->declare(key("descend_to_agl"), d.descend_to_agl, 0.0, 20.0, "Descend stops at AGL [m]");
  p->declare(key("emergency_descent_speed"), d.emergency_descent_speed, 0.1, 5.0,
             "EmergencyDescend speed [m/s]");
  p->declare(key("emergency_flare_agl"), d.emergency_flare_agl, 0.0, 100.0,
             "EmergencyDescend slows to descend_speed below this AGL [m]");
  p->declare(key("landed_timeout_s"), d.landed_timeout_s, 1.0, 3600.0,
             "WaitLanded gives up after [s]");
  p->declare(key("search_altitude"), d.search_altitude, 1.0, 100.0,
             "landing site search altitude [m]");
  p->declare(key("search_radius"), d.search_radius, 1.0, 500.0, "search pattern radius [m]");
  p->declare(key("search_spacing"), d.search_spacing, 0.5, 100.0, "search row spacing [m]");
  p->declare(key("search_speed"), d.search_speed, 0.1, 20.0, "search speed [m/s]");
  p->declare(key("point_tolerance"), d.point_tolerance, 0.05, 10.0,
             "pattern point reached within [m]");
  p->declare(key("sensors_settle_s"), d.sensors_settle_s, 0.0, 60.0,
             "Init: preflight sensors valid and agreeing for [s]");
  p->declare(key("max_ground_agl"), d.max_ground_agl, 0.1, 10.0,
             "Init: range finder reading on the ground at most [m]");
  p->declare(key("spinup_time_s"), d.spinup_time_s, 0.0, 10.0,
             "PreChecks: rotor spool-up before the check (PX4 COM_SPOOLUP_TIME) [s]");
  p->declare(key("spinup_check_s"), d.spinup_check_s, 0.0, 10.0,
             "PreChecks: rotor speeds compared with their commands for [s]");
  p->declare(key("spinup_tolerance"), d.spinup_tolerance, 0.01, 1.0,
             "PreChecks: relative rotor speed error at most [-]");
}

MissionNodeConfig MissionNodeConfig::from_params(const ParameterServer& p) {
  MissionNodeConfig c;
  auto d = [&](const char* name) { return p.get<double>(key(name)); };
  c.takeoff_altitude = d("takeoff_altitude");
  c.climb_speed = d("climb_speed");
  c.takeoff_timeout_factor = d("takeoff_timeout_factor");
  c.takeoff_timeout_slack_s = d("takeoff_timeout_slack_s");
  c.altitude_tolerance = d("altitude_tolerance");
  c.mode_timeout_s = d("mode_timeout_s");
  c.min_soc = d("min_soc");
  c.min_confidence = d("min_confidence");
  c.descend_speed = d("descend_speed");
  c.descend_to_agl = d("descend_to_agl");
  c.emergency_descent_speed = d("emergency_descent_speed");
  c.emergency_flare_agl = d("emergency_flare_agl");
  c.landed_timeout_s = d("landed_timeout_s");
  c.search_altitude = d("search_altitude");
  c.search_radius = d("search_radius");
  c.search_spacing = d("search_spacing");
  c.search_speed = d("search_speed");
  c.point_tolerance = d("point_tolerance");
  c.sensors_settle_s = d("sensors_settle_s");
  c.max_ground_agl = d("max_ground_agl");
  c.spinup_time_s = d("spinup_time_s");
  c.spinup_check_s = d("spinup_check_s");
  c.spinup_tolerance = d("spinup_tolerance");
  return c;
}

}  // namespace msh::autonomy::nodes
