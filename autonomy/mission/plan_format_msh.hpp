#pragma once
// Our own plan format (YAML or JSON, one schema: mission_parser.hpp, docs/mission-plan.md)
// from a loaded document. Internal to autonomy/mission.
#include "autonomy/mission/mission_plan.hpp"
#include "autonomy/mission/plan_document.hpp"

namespace msh::autonomy::plan_detail {

/// The plan of a loaded document in our format. Throws MissionError with all its errors.
[[nodiscard]] MissionPlan read_msh_plan(PlanDocument* doc);

}  // namespace msh::autonomy::plan_detail
