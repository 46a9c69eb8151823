#include "autonomy/testing/plans.hpp"

namespace msh::autonomy::testing {

MissionPlan line_plan(const std::string& name, double altitude,
                      const std::vector<Eigen::Vector2d>& xy, double speed, double acceptance) {
  MissionPlan plan;
  plan.name = name;
  Waypoint takeoff;
  takeoff.id = "takeoff";
  takeoff.kind = WaypointKind::kTakeoff;
  takeoff.p_W = {0.0, 0.0, altitude};
  plan.waypoints.push_back(takeoff);
  for (std::size_t i = 0; i < xy.size(); ++i) {
    Waypoint w;
    w.id = std::string(1, static_cast<char>('a' + i));
    w.p_W = {xy[i].x(), xy[i].y(), altitude};
    w.speed_mps = speed;
    w.acceptance_radius_m = acceptance;
    plan.waypoints.push_back(w);
  }
  return plan;
}

}  // namespace msh::autonomy::testing
