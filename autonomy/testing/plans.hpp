#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

#include "autonomy/mission/mission_plan.hpp"

namespace msh::autonomy::testing {

/// A test mission: a takeoff to `altitude` above the origin, then waypoints "a", "b", ... at
/// `xy` and the same altitude, flown at `speed` [m/s] and reached within `acceptance` [m].
/// Tests add their tasks to the waypoints.
MissionPlan line_plan(const std::string& name, double altitude,
                      const std::vector<Eigen::Vector2d>& xy, double speed = 4.0,
                      double acceptance = 0.5);

}  // namespace msh::autonomy::testing
