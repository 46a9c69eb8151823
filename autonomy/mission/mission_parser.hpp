#pragma once
#include "config/input_error.hpp"
// Loading mission plans: our own format (YAML or JSON, one schema: docs/mission-plan.md) and
// QGroundControl `.plan` import. Every error names the file, the place (line:col where the
// format gives one) and the item/field path, e.g.
//   plan.yaml:12:9: waypoints[2].speed: expected a number > 0, got -1
//   survey.plan: mission.items[3].params[4]: latitude 91 out of range [-90, 90]
// and all errors of a file are reported together (MissionError::errors()); nothing partial is
// ever returned.
//
// Our schema (YAML shown; JSON is the same structure):
//   version: 1                      # required, must be 1
//   name: jezero-demo               # optional
//   datum: wgs84                    # optional: wgs84 (default) | mars2000, for lat/lon
//   home: {lat: 18.44, lon: 77.45, alt: -2569}   # required iff a waypoint uses lat/lon
//   defaults: {speed: 5.0, acceptance_radius: 1.0, altitude_reference: home}   # optional
//   waypoints:                      # required, >= 1
//     - id: wp1                     # optional, unique (default "wp<index>")
//       action: waypoint            # optional: takeoff | waypoint (default) | land | rtl
//       x: 10, y: 20, z: 15         # local ENU [m] relative to home, or:
//       lat: .., lon: .., alt: ..   # [deg], [deg], altitude relative to home [m]
//       altitude_reference: terrain # optional: home (default) | terrain | datum; the plan's
//                                   # default in defaults.altitude_reference
//       speed: 4.0                  # optional [m/s] > 0
//       acceptance_radius: 1.5      # optional [m] > 0
//       heading_deg: 90             # optional compass heading (0 north, clockwise)
//       tasks:                      # optional
//         - type: science           # hover/observe
//           id: rock1               # optional, unique in the plan
//           duration_s: 10          # >= 0
//           heading_deg: 45         # optional
//           name: outcrop           # optional label
//         - type: landing_site_search
//           pattern: lawnmower      # lawnmower | spiral
//           radius: 20              # [m] > 0
//           altitude: 8             # [m] above home, > 0
//           spacing: 4              # [m] > 0
//           when: {key: operator.search_approved, op: "==", value: true}   # optional
//   takeoff: z only (x/y optional, default 0); land: x/y (or lat/lon), z ignored; rtl: nothing.
// Unknown keys are errors.
//
// QGroundControl `.plan` (JSON, fileType "Plan", mission.version 2) mapping of SimpleItems:
//   22 NAV_TAKEOFF        -> takeoff waypoint to param7 altitude (lat/lon 0 or null: above
//                            home); param4 yaw
//   16 NAV_WAYPOINT       -> waypoint; param1 hold [s] > 0 adds ScienceTask "hold";
//                            param2 acceptance radius [m] (0: plan default); param4 yaw [deg]
//                            (null/NaN: none); param3 pass radius ignored (warning if != 0)
//   19 NAV_LOITER_TIME    -> waypoint + ScienceTask "loiter" of param1 seconds
//   21 NAV_LAND           -> land waypoint (lat/lon 0 or null: at the previous position)
//   20 NAV_RETURN_TO_LAUNCH -> rtl waypoint
//   93 NAV_DELAY          -> ScienceTask "delay" of param1 seconds on the previous waypoint
//  178 DO_CHANGE_SPEED    -> speed param2 [m/s] for the following waypoints (param1 0/1:
//                            air/ground speed; 2/3 climb/descent: ignored with a warning;
//                            param2 -1: no change)
//  115 CONDITION_YAW      -> yaw of the previous waypoint (param4 0 absolute; relative: warning)
// 2000 IMAGE_START_CAPTURE -> ScienceTask "image_capture" on the previous waypoint, duration
//                            param2 interval x param3 count (0 if either is 0)
// 2001 IMAGE_STOP_CAPTURE, 2500/2501 VIDEO_START/STOP_CAPTURE, 530 SET_CAMERA_MODE,
//  203 DO_DIGICAM_CONTROL, 206 DO_SET_CAM_TRIGG_DIST, 205 DO_MOUNT_CONTROL,
// 1000 DO_GIMBAL_MANAGER_PITCHYAW -> ignored, one warning each (no camera/gimbal model)
// anything else (DO_JUMP 177, NAV_LOITER_UNLIM 17, ...) -> error "unsupported command".
// ComplexItem (survey, corridor scan, structure scan) -> error "unsupported" with its index.
// Frames: 3 GLOBAL_RELATIVE_ALT and 6 GLOBAL_RELATIVE_ALT_INT: alt relative to home;
// 0 GLOBAL and 5 GLOBAL_INT: alt AMSL, minus the home altitude (reference datum), or with QGC's
// AltitudeMode 3 (above terrain) the item's "Altitude" above the ground (reference terrain);
// 10 GLOBAL_TERRAIN_ALT and 11 GLOBAL_TERRAIN_ALT_INT: alt above the ground (terrain);
// 2 MISSION: DO_/CONDITION_ items only; 1 LOCAL_NED: params 5,6,7 are north, east, down [m];
// others: error. An AltitudeMode that contradicts the frame is an error;
// globalPlanAltitudeMode is the plan's default reference. plannedHomePosition [lat, lon, alt AMSL]
// is the home; cruiseSpeed / hoverSpeed give the default speed (hoverSpeed for rotorcraft,
// vehicleType 2/3/4/13/14/15, else cruiseSpeed). Unknown top-level keys, non-empty geoFence /
// rallyPoints and autoContinue false are warnings (MissionPlan::warnings); lat/lon are converted on
// WGS-84 (QGC plans are Earth plans).
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "autonomy/mission/mission_plan.hpp"

namespace msh::autonomy {

/// Invalid mission plan input. what() has all messages, one per line.
class MissionError : public msh::config::InputError {
 public:
  /// From the individual messages.
  explicit MissionError(std::vector<std::string> errors);
  /// The messages, in file order.
  [[nodiscard]] const std::vector<std::string>& errors() const { return errors_; }

 private:
  std::vector<std::string> errors_;
};

/// The mission plan loaders.
class MissionParser {
 public:
  /// Loads a plan from a file, choosing the format by extension: `.plan` QGroundControl,
  /// `.json` our JSON, `.yaml`/`.yml` our YAML. Throws MissionError.
  [[nodiscard]] static MissionPlan load_file(const std::string& path);

  /// Our format from YAML text (`source` names it in messages). Throws MissionError.
  [[nodiscard]] static MissionPlan parse_yaml(std::string_view text, std::string_view source);
  /// Our format from JSON text. Throws MissionError.
  [[nodiscard]] static MissionPlan parse_json(std::string_view text, std::string_view source);
  /// A QGroundControl `.plan` (JSON). Throws MissionError.
  [[nodiscard]] static MissionPlan parse_qgc_plan(std::string_view text, std::string_view source);

  /// Our format as YAML text (round-trips through parse_yaml; geodetic input is written back
  /// as local x/y/z).
  [[nodiscard]] static std::string to_yaml(const MissionPlan& plan);
};

}  // namespace msh::autonomy
