#include "autonomy/nodes/mission_context.hpp"

namespace msh::autonomy::nodes {

namespace {
constexpr const char* kPrefix = "autonomy.nodes.";
std::string key(const char* name) {
  return std::string(kPrefix) + name;
}

/// One `autonomy.nodes.*` parameter: its field, range and description, written once for both
/// declare_parameters and from_params.
struct Field {
  const char* name;
  double MissionNodeConfig::*member;
  double lo;
  double hi;
  const char* what;
};

// Defaults (the member initialisers): PX4-like speeds (MPC_LAND_SPEED 0.7 m/s,
// MPC_Z_VEL_MAX_DN 1.5 m/s), takeoff to 5 m as in the paper's field tests, PX4's
// COM_SPOOLUP_TIME 1 s; the rest are mission-design choices (docs/autonomy.md).
constexpr Field kFields[] = {
    {"takeoff_altitude", &MissionNodeConfig::takeoff_altitude, 0.5, 100.0,
     "takeoff altitude when the plan has no takeoff waypoint [m]"},
    {"climb_speed", &MissionNodeConfig::climb_speed, 0.1, 5.0, "takeoff climb speed [m/s]"},
    {"takeoff_timeout_factor", &MissionNodeConfig::takeoff_timeout_factor, 1.0, 10.0,
     "takeoff Timeout = factor * distance / speed + slack [-]"},
    {"takeoff_timeout_slack_s", &MissionNodeConfig::takeoff_timeout_slack_s, 0.0, 60.0,
     "takeoff Timeout slack [s]"},
    {"altitude_tolerance", &MissionNodeConfig::altitude_tolerance, 0.05, 5.0,
     "altitude reached within [m]"},
    {"mode_timeout_s", &MissionNodeConfig::mode_timeout_s, 0.1, 30.0,
     "SetMode/Arm/Disarm give up after [s]"},
    {"min_soc", &MissionNodeConfig::min_soc, 0.0, 1.0, "HealthCheck minimum state of charge [-]"},
    {"min_confidence", &MissionNodeConfig::min_confidence, 0.0, 1.0,
     "HealthCheck minimum estimator confidence [-]"},
    {"descend_speed", &MissionNodeConfig::descend_speed, 0.1, 5.0, "Descend speed [m/s]"},
    {"descend_to_agl", &MissionNodeConfig::descend_to_agl, 0.0, 20.0, "Descend stops at AGL [m]"},
    {"emergency_descent_speed", &MissionNodeConfig::emergency_descent_speed, 0.1, 5.0,
     "EmergencyDescend speed [m/s]"},
    {"emergency_flare_agl", &MissionNodeConfig::emergency_flare_agl, 0.0, 100.0,
     "EmergencyDescend slows to descend_speed below this AGL [m]"},
    {"landed_timeout_s", &MissionNodeConfig::landed_timeout_s, 1.0, 3600.0,
     "WaitLanded gives up after [s]"},
    {"search_altitude", &MissionNodeConfig::search_altitude, 1.0, 100.0,
     "landing site search altitude [m]"},
    {"search_radius", &MissionNodeConfig::search_radius, 1.0, 500.0, "search pattern radius [m]"},
    {"search_spacing", &MissionNodeConfig::search_spacing, 0.5, 100.0, "search row spacing [m]"},
    {"search_speed", &MissionNodeConfig::search_speed, 0.1, 20.0, "search speed [m/s]"},
    {"point_tolerance", &MissionNodeConfig::point_tolerance, 0.05, 10.0,
     "pattern point reached within [m]"},
    {"hover_speed", &MissionNodeConfig::hover_speed, 0.01, 10.0,
     "FlyToPosition has arrived only below this horizontal speed [m/s]"},
    {"hold_radius", &MissionNodeConfig::hold_radius, 0.01, 10.0,
     "mission leg: a position setpoint on it within this distance [m]"},
    {"brake_accel", &MissionNodeConfig::brake_accel, 0.05, 10.0,
     "mission leg: deceleration the speed is tapered for [m/s^2]"},
    {"leg_vertical_gain", &MissionNodeConfig::leg_vertical_gain, 0.01, 10.0,
     "mission leg: vertical speed per metre of height error [1/s]"},
    {"leg_vertical_speed", &MissionNodeConfig::leg_vertical_speed, 0.05, 5.0,
     "mission leg: vertical speed at most [m/s]"},
    {"sensors_settle_s", &MissionNodeConfig::sensors_settle_s, 0.0, 60.0,
     "Init: preflight sensors valid and agreeing for [s]"},
    {"max_ground_agl", &MissionNodeConfig::max_ground_agl, 0.1, 10.0,
     "Init: range finder reading on the ground at most [m]"},
    {"spinup_time_s", &MissionNodeConfig::spinup_time_s, 0.0, 10.0,
     "PreChecks: rotor spool-up before the check (PX4 COM_SPOOLUP_TIME) [s]"},
    {"spinup_check_s", &MissionNodeConfig::spinup_check_s, 0.0, 10.0,
     "PreChecks: rotor speeds compared with their commands for [s]"},
    {"spinup_tolerance", &MissionNodeConfig::spinup_tolerance, 0.01, 1.0,
     "PreChecks: relative rotor speed error at most [-]"},
};
}  // namespace

void MissionNodeConfig::declare_parameters(ParameterServer* p) {
  const MissionNodeConfig d;
  for (const Field& f : kFields)
    p->declare(key(f.name), d.*f.member, f.lo, f.hi, f.what);
}

MissionNodeConfig MissionNodeConfig::from_params(const ParameterServer& p) {
  MissionNodeConfig c;
  for (const Field& f : kFields)
    c.*f.member = p.get<double>(key(f.name));
  return c;
}

}  // namespace msh::autonomy::nodes
