#include "scenarios/plan_generator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace msh::scenarios {

autonomy::MissionPlan generate_plan(const autonomy::MissionPlan& base, const PlanDispersion& d,
                                    engine::Rng& rng) {
  using autonomy::Waypoint;
  using autonomy::WaypointKind;
  if (d.waypoints < 1) throw std::invalid_argument("generate_plan: need at least one waypoint");
  autonomy::MissionPlan plan;
  plan.name = base.name + "-random";
  plan.default_speed_mps = base.default_speed_mps;
  plan.default_acceptance_radius_m = base.default_acceptance_radius_m;
  // Cruise altitude, speed and tasks from the base plan.
  double altitude = 20.0;
  double speed = base.default_speed_mps;
  std::vector<autonomy::Task> tasks;
  for (const Waypoint& w : base.waypoints) {
    if (w.kind == WaypointKind::kTakeoff) altitude = w.p_W.z();
    if (w.kind == WaypointKind::kWaypoint) {
      altitude = std::max(altitude, w.p_W.z());
      if (w.speed_mps > 0) speed = w.speed_mps;
    }
    for (const auto& t : w.tasks)
      tasks.push_back(t);
  }
  Waypoint takeoff;
  takeoff.id = "takeoff";
  takeoff.kind = WaypointKind::kTakeoff;
  takeoff.p_W = {0.0, 0.0, altitude};
  takeoff.speed_mps = speed;
  takeoff.acceptance_radius_m = plan.default_acceptance_radius_m;
  plan.waypoints.push_back(takeoff);

  // Random walk: equal legs (shorter where the box clips one), heading changes up to +-90 deg,
  // reflected off the box.
  const double leg = d.length_m / d.waypoints;
  double heading = rng.uniform(0.0, 2.0 * std::numbers::pi);
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  for (int i = 0; i < d.waypoints; ++i) {
    heading += rng.uniform(-0.5 * std::numbers::pi, 0.5 * std::numbers::pi);
    Eigen::Vector2d next = p + leg * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    for (int axis = 0; axis < 2; ++axis) {
      if (next[axis] < d.min_xy[axis] || next[axis] > d.max_xy[axis]) {
        // Reflect the heading on this axis and recompute the leg.
        if (axis == 0) heading = std::numbers::pi - heading;
        if (axis == 1) heading = -heading;
        next = p + leg * Eigen::Vector2d(std::cos(heading), std::sin(heading));
      }
      next[axis] = std::clamp(next[axis], d.min_xy[axis], d.max_xy[axis]);
    }
    // A reflection on y recomputes x as well: clamp both again, so every waypoint is inside.
    next = next.cwiseMax(d.min_xy).cwiseMin(d.max_xy);
    p = next;
    Waypoint w;
    w.id = "wp" + std::to_string(i + 1);
    w.kind = WaypointKind::kWaypoint;
    w.p_W = {p.x(), p.y(), altitude};
    w.speed_mps = speed;
    w.acceptance_radius_m = plan.default_acceptance_radius_m;
    plan.waypoints.push_back(w);
  }
  // The base plan's tasks, each at a random waypoint (not the takeoff).
  for (const auto& t : tasks) {
    const auto i = 1 + rng.uniform_index(static_cast<std::uint64_t>(d.waypoints));
    plan.waypoints[i].tasks.push_back(t);
  }
  Waypoint land;
  land.id = "land";
  land.kind = WaypointKind::kLand;
  land.p_W = {p.x(), p.y(), 0.0};
  land.speed_mps = speed;
  land.acceptance_radius_m = plan.default_acceptance_radius_m;
  plan.waypoints.push_back(land);
  return plan;
}

namespace {

/// Distance of `p` outside the box (0 inside) [m].
double outside_by(const Eigen::Vector2d& p, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  const Eigen::Vector2d below = (lo - p).cwiseMax(0.0);
  const Eigen::Vector2d above = (p - hi).cwiseMax(0.0);
  return (below + above).norm();
}

std::string quoted(const std::string& id) {
  return "'" + id + "'";
}

}  // namespace

std::optional<LegOutside> first_leg_outside(const autonomy::MissionPlan& plan,
                                            const Eigen::Vector2d& min_xy,
                                            const Eigen::Vector2d& max_xy) {
  using autonomy::WaypointKind;
  std::optional<LegOutside> first;
  int count = 0;
  // One stretch: its points (in order) and a name; recorded when any point is outside.
  auto check = [&](std::size_t wp, const std::string& what, const Eigen::Vector2d* pts,
                   std::size_t n) {
    double worst = 0.0;
    Eigen::Vector2d at = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      const double d = outside_by(pts[i], min_xy, max_xy);
      if (d > worst) {
        worst = d;
        at = pts[i];
      }
    }
    if (!(worst > 0.0)) return;
    ++count;
    if (!first) first = LegOutside{wp, what, at, worst, 0};
  };
  Eigen::Vector2d cur = Eigen::Vector2d::Zero();  // home
  std::string from = "home";
  for (std::size_t i = 0; i < plan.waypoints.size(); ++i) {
    const autonomy::Waypoint& w = plan.waypoints[i];
    Eigen::Vector2d to = cur;  // takeoff climbs where the vehicle is
    if (w.kind == WaypointKind::kWaypoint || w.kind == WaypointKind::kLand) to = w.p_W.head<2>();
    if (w.kind == WaypointKind::kReturnToLaunch) to = Eigen::Vector2d::Zero();
    const Eigen::Vector2d leg[2] = {cur, to};
    check(i, "leg from " + from + " to " + quoted(w.id), leg, 2);
    cur = to;
    from = quoted(w.id);
    for (const autonomy::Task& t : w.tasks) {
      const auto* s = std::get_if<autonomy::LandingSiteSearchTask>(&t.payload);
      if (s == nullptr) continue;
      std::vector<Eigen::Vector2d> pts;
      for (const Eigen::Vector3d& q :
           autonomy::search_pattern(*s, Eigen::Vector3d(cur.x(), cur.y(), 0.0)))
        pts.emplace_back(q.head<2>());
      check(i, "landing_site_search " + quoted(t.id) + " at " + quoted(w.id), pts.data(),
            pts.size());
    }
  }
  if (first) first->legs_outside = count;
  return first;
}

}  // namespace msh::scenarios
