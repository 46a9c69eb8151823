#pragma once
// What the two runners of a scenario share: `Simulation` (the autonomy in lockstep, one
// campaign trial) and `SitlEndpoint` (the autonomy on the far side of a MAVLink link) build the
// vehicle, step its physics, track its ground truth and judge how it ended in one way, here.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/sim_time.hpp"
#include "scenarios/scenario_model.hpp"
#include "scenarios/scenario_spec.hpp"
#include "scenarios/trial_record.hpp"
#include "vehicle/vehicle_sim.hpp"

namespace msh::scenarios {

/// A trial's vehicle before it exists: its configuration, and the faults that are not the
/// vehicle's own (the link's, which the runner applies to its side of the link).
struct TrialVehicle {
  vehicle::VehicleSimConfig config;
  /// The earliest `link` fault's onset; SimTime::max() without one.
  engine::SimTime link_loss_at = engine::SimTime::max();
};

/// The vehicle of the trial with `seed`: the model's preset with the trial's dispersions
/// (`dispersion`: wind speed, battery capacity, initial charge, sensor noise; unset fields keep
/// the scenario's values), the mean wind's direction drawn from the seed's wind stream, on the
/// ground at the terrain's home point, with `faults` converted into its FaultTable.
TrialVehicle build_trial_vehicle(const ScenarioModel& model, const TerrainAssets& terrain,
                                 std::uint64_t seed, const TrialOverrides& dispersion,
                                 const std::vector<FaultInjection>& faults);

/// The physics step of a periodic physics task: the time since its previous run, and one
/// period for its first (which runs at t = 0).
class PhysicsClock {
 public:
  explicit PhysicsClock(int physics_hz);
  [[nodiscard]] engine::SimTime step_at(engine::SimTime now);

 private:
  engine::SimTime period_;
  engine::SimTime last_;
  bool first_ = true;
};

/// Ground-truth bookkeeping at physics rate: horizontal distance flown, highest height above
/// ground, and whether the vehicle has flown at all.
class TruthTracker {
 public:
  /// Above this true height above ground the vehicle has flown [m].
  static constexpr double kAirborneAgl = 1.0;

  explicit TruthTracker(const terrain::Heightmap& ground) : ground_(&ground) {}
  void update(const vehicle::TruthState& truth);
  /// True height of `p_W` above the ground [m].
  [[nodiscard]] double agl(const Eigen::Vector3d& p_W) const;
  [[nodiscard]] double distance_m() const { return distance_m_; }
  [[nodiscard]] double max_agl_m() const { return max_agl_m_; }
  [[nodiscard]] bool airborne() const { return airborne_; }

 private:
  const terrain::Heightmap* ground_;
  Eigen::Vector3d last_p_ = Eigen::Vector3d::Zero();
  bool have_last_ = false;
  double distance_m_ = 0.0;
  double max_agl_m_ = 0.0;
  bool airborne_ = false;
};

/// What the autonomy's side of a lockstep trial contributes to its outcome. A SITL session
/// has none: its autonomy is the companion's, judged by the companion's own log.
struct AutonomyEnd {
  bool injection_delivered = true;  // the trial's injection reached its intended state
  bool finished = false;            // the FSM reached a final state
  bool timed_out = false;           // the trial's time limit came first
  bool emergency = false;           // EmergencyLand was entered
  bool plan_done = false;           // every waypoint of the plan was reached
  bool refused = false;             // PreChecks refused the mission (Coordinator::refusal)
};

/// How a trial ended, from ground truth first.
struct OutcomeVerdict {
  Outcome outcome = Outcome::kError;
  /// kCrash: the physical limit crossed (VehicleSim's crash reason); kUnsafeLanding: the
  /// hazards under the touchdown ("slope+rock"); otherwise empty.
  std::string detail;
};

/// The one outcome classifier. Physical harm first (it happened, whatever the trial was for):
/// a crash, then a gentle touchdown the truth hazard map calls unsafe. With the autonomy's
/// side: an undelivered injection is `invalid`; no final state in time, or the vehicle not on
/// the ground, `hung`; then `emergency_landed`, `completed` or `landed_early`. Without it
/// (SITL): `not_flown`, `hung` while still in the air, else `landed`.
OutcomeVerdict classify_outcome(const vehicle::ContactStatus& contact, bool airborne,
                                const terrain::HazardMap& truth, const AutonomyEnd* autonomy);

/// The hazard flags of an assessment joined by '+' ("slope+rock"; empty when none).
std::string hazard_flags(std::uint8_t flags);

}  // namespace msh::scenarios
