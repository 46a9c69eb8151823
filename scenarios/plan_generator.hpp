#pragma once
#include <Eigen/Core>

#include "autonomy/mission/mission_plan.hpp"
#include "engine/rng.hpp"

namespace msh::scenarios {

/// What a campaign disperses about a mission (the paper's second series: 5-15 waypoints,
/// flight distances up to 1.2 km).
struct PlanDispersion {
  int waypoints = 10;
  double length_m = 1000.0;                   // horizontal path length, takeoff to last waypoint
  Eigen::Vector2d min_xy = {-250.0, -250.0};  // keep waypoints inside [m]
  Eigen::Vector2d max_xy = {250.0, 250.0};
};

/// A random mission in the style of `base` (same altitude, speed, acceptance radius and the
/// tasks of its waypoints, reassigned to random waypoints): takeoff at home, `waypoints`
/// waypoints on a random walk of the given total length that stays inside the box, then land
/// at the last one. Deterministic in the RNG.
autonomy::MissionPlan generate_plan(const autonomy::MissionPlan& base, const PlanDispersion& d,
                                    engine::Rng& rng);

}  // namespace msh::scenarios
