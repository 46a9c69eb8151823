#pragma once
#include <cstddef>
#include <optional>
#include <string>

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

/// A stretch of a plan's flight outside an xy box.
struct LegOutside {
  std::size_t waypoint = 0;  // index of the waypoint the leg flies to (or whose task it is)
  std::string what;          // "leg from home to 'wp1'", "landing_site_search 't0' at 'wp5'"
  Eigen::Vector2d p_xy = Eigen::Vector2d::Zero();  // its point farthest outside, from home [m]
  double distance_m = 0.0;                         // how far that point is outside [m]
  int legs_outside = 0;                            // how many stretches leave the box in all
};

/// The first stretch, in flight order, of `plan` that leaves the box [min_xy, max_xy] (relative
/// to home): straight legs from home through the waypoints as the executor flies them (takeoff
/// climbs where it is, rtl returns home) and the search patterns of landing_site_search tasks;
/// nullopt when everything stays inside. The box is convex, so a straight leg is inside when
/// both its ends are.
[[nodiscard]] std::optional<LegOutside> first_leg_outside(const autonomy::MissionPlan& plan,
                                                          const Eigen::Vector2d& min_xy,
                                                          const Eigen::Vector2d& max_xy);

}  // namespace msh::scenarios
