#pragma once
#include <functional>
#include <string>
#include <vector>

#include "autonomy/blackboard.hpp"
#include "autonomy/connector.hpp"
#include "autonomy/event.hpp"
#include "autonomy/mission/mission_plan.hpp"
#include "autonomy/params.hpp"

namespace msh::autonomy {
class EnergyModel;
}  // namespace msh::autonomy

namespace msh::autonomy::lsd {
class LandingSiteManager;
}  // namespace msh::autonomy::lsd

namespace msh::autonomy::nodes {

/// Tunables of the mission nodes (parameters `autonomy.nodes.*`).
struct MissionNodeConfig {
  double takeoff_altitude = 5.0;         // when the plan has no takeoff waypoint [m]
  double climb_speed = 1.0;              // takeoff vertical speed [m/s]
  double takeoff_timeout_factor = 2.0;   // Timeout = factor * distance / speed + slack [-]
  double takeoff_timeout_slack_s = 5.0;  // [s]
  double altitude_tolerance = 0.3;       // takeoff / search altitude reached within [m]
  double mode_timeout_s = 3.0;           // SetMode / Arm / Disarm give up after [s]
  double min_soc = 0.3;                  // HealthCheck: battery state of charge at least [-]
  double min_confidence = 0.5;           // HealthCheck: estimator confidence at least [-]
  double descend_speed = 0.7;            // Descend (takeoff abort) [m/s]
  double descend_to_agl = 1.0;           // Descend stops at this height above ground [m]
  double emergency_descent_speed = 1.2;  // EmergencyDescend, under the gear limit [m/s]
  // EmergencyDescend slows to descend_speed below this height, as PX4's land mode slows to
  // MPC_LAND_SPEED below MPC_LAND_ALT2, so touchdown stays within the gear's impact limit [m].
  double emergency_flare_agl = 4.0;
  double landed_timeout_s = 120.0;  // WaitLanded gives up after [s]
  double search_altitude = 8.0;     // LandingSiteSearch (Land state) altitude [m]
  double search_radius = 15.0;      // [m]
  double search_spacing = 5.0;      // [m]
  double search_speed = 2.0;        // [m/s]
  double point_tolerance = 0.5;     // a pattern point / position is reached within [m]
  // FlyToPosition has arrived only below this horizontal speed (a hover: the estimate's
  // velocity noise is a few cm/s, a braking vehicle passes 0.3 m/s within 0.2 s) [m/s].
  double hover_speed = 0.3;
  // A mission leg (cruise_towards): a position setpoint on it within hold_radius, else a
  // velocity setpoint tapered to stop there at brake_accel (half the preset's tilt-limited
  // 2.0 m/s^2; PX4's MPC_ACC_HOR default is 3 m/s^2), with the height error closed at
  // leg_vertical_gain (PX4's MPC_Z_P default 1.0) up to leg_vertical_speed.
  double hold_radius = 0.3;         // [m]
  double brake_accel = 1.0;         // [m/s^2]
  double leg_vertical_gain = 1.0;   // [1/s]
  double leg_vertical_speed = 1.0;  // [m/s]
  // Init's WaitSensorsReady: every preflight sensor valid and agreeing for this long [s].
  double sensors_settle_s = 1.0;
  double max_ground_agl = 1.0;  // on the ground the range finder reads at most [m]
  // PreChecks' RotorSpinUpTest: after arming, PX4 holds the rotors at idle for
  // COM_SPOOLUP_TIME (default 1.0 s) before any motion; the test then compares each rotor's
  // measured speed with its command for spinup_check_s.
  double spinup_time_s = 1.0;   // [s]
  double spinup_check_s = 1.0;  // [s]
  // |measured - commanded| / commanded at most: half the Healthguard's in-flight 20 %
  // speed-error trip, as a rotor at idle on the ground has no load to excuse (our choice) [-].
  double spinup_tolerance = 0.1;

  /// Declares every `autonomy.nodes.*` parameter with its default and range.
  static void declare_parameters(ParameterServer* params);
  /// Reads them back (declare_parameters must have run).
  [[nodiscard]] static MissionNodeConfig from_params(const ParameterServer& params);
};

/// What the mission nodes act on. Owned by the Coordinator; must outlive the trees.
///
/// GlobalBlackboard keys the nodes use (documented in docs/autonomy.md):
/// mission_index (int), waypoint_count (int), home (Vector3d), landing_sites
/// (std::vector<lsd::LandingSite>, published by the Coordinator), landing_site_id (int).
struct MissionContext {
  Connector* connector = nullptr;
  GlobalBlackboard* blackboard = nullptr;
  const MissionPlan* plan = nullptr;                 // may be null (no mission)
  lsd::LandingSiteManager* landing_sites = nullptr;  // may be null (no LSD)
  std::function<void(const Event&)> post_event;      // internal events (PostEvent node)
  const EnergyModel* energy = nullptr;               // may be null (no energy checks)
  double capacity_fallback_ah = 0.0;  // battery capacity when the telemetry has none [Ah]
  MissionNodeConfig config;
  // Written by CheckMissionEnergy: its last estimate, and why the mission was refused before
  // takeoff (empty: not refused).
  std::string energy_estimate;
  std::string refusal;
};

/// Blackboard key names.
namespace keys {
inline constexpr const char* kMissionIndex = "mission_index";
inline constexpr const char* kWaypointCount = "waypoint_count";
inline constexpr const char* kHome = "home";
inline constexpr const char* kLandingSites = "landing_sites";
}  // namespace keys

}  // namespace msh::autonomy::nodes
