#pragma once
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace msh::scenarios {

/// Outcome of a trial, judged from ground truth (never from what the autonomy believes).
enum class Outcome : std::uint8_t {
  kCompleted,        // plan done, landed safely
  kLandedEarly,      // safe landing after a health event, plan not done
  kEmergencyLanded,  // safe landing through EmergencyLand
  kCrash,            // impact / tilt / rotor contact / touchdown on unsafe ground
  kHung,             // no final state by the time limit
  kError,            // exception; `error` holds the message
};

/// Lower-case name used in CSVs and reports ("completed", "emergency_landed", ...).
const char* outcome_name(Outcome o);

inline constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

/// One event of a trial (events.csv).
struct EventRow {
  double time_s = 0.0;
  std::string source;
  std::string name;
  std::string state;  // FSM state when it happened
  std::string detail;
};

/// One FSM transition (transitions.csv), with the oracle's verdict.
struct TransitionRow {
  double time_s = 0.0;
  std::string from;
  std::string to;
  std::string event;
  bool correct = true;
};

/// One sample of the per-trial time series (series/<index>.csv).
struct SeriesRow {
  double time_s = 0.0;
  double x = 0.0, y = 0.0, z = 0.0;              // truth, world ENU [m]
  double est_x = 0.0, est_y = 0.0, est_z = 0.0;  // estimate [m]
  double agl = 0.0;                              // true height above ground [m]
  double soc = 0.0;                              // battery state of charge [-]
  double voltage = 0.0;                          // [V]
  std::string state;
};

/// Everything one trial produced: one trials.csv row plus its events, transitions and series.
/// Columns are documented in docs/campaign-outputs.md. NaN means "not applicable".
struct TrialRecord {
  std::uint64_t index = 0;
  std::uint64_t seed = 0;
  Outcome outcome = Outcome::kError;
  std::string final_state;
  std::string injected_event;
  std::string injected_state;
  double injected_time_s = kNone;
  std::string fault_kind;
  double fault_onset_s = kNone;
  double fault_magnitude = kNone;
  int detected = -1;  // -1 n/a, 0 missed, 1 detected
  double detection_latency_s = kNone;
  int false_alarms = 0;
  int transitions = 0;
  int incorrect_transitions = 0;
  int waypoints = 0;
  double planned_distance_m = 0.0;
  double distance_flown_m = 0.0;
  double mission_completion = 0.0;  // fraction of waypoints reached [0..1]
  double energy_used_wh = 0.0;
  double landing_x = kNone;
  double landing_y = kNone;
  std::string landing_verdict = "none";
  double sim_time_s = 0.0;
  std::string digest;
  std::string error;
  std::vector<std::pair<std::string, std::string>> dispersed;  // disp.<name> columns, ordered

  double wall_time_s = 0.0;  // measurement only; goes to timing.csv

  std::vector<EventRow> events;
  std::vector<TransitionRow> transition_rows;
  std::vector<SeriesRow> series;
};

}  // namespace msh::scenarios
