#pragma once
// The YAML writer of our plan format (MissionParser::to_yaml). Internal to autonomy/mission.
#include <string>

#include "autonomy/mission/mission_plan.hpp"

namespace msh::autonomy::plan_detail {

/// `plan` in our format as YAML text (round-trips through MissionParser::parse_yaml; geodetic
/// input is written back as local x/y/z).
[[nodiscard]] std::string write_plan_yaml(const MissionPlan& plan);

}  // namespace msh::autonomy::plan_detail
