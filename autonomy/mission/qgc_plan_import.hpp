#pragma once
// QGroundControl `.plan` import (MissionParser::parse_qgc_plan; the mapping is described in
// mission_parser.hpp). Internal to autonomy/mission.
#include "autonomy/mission/mission_plan.hpp"
#include "autonomy/mission/plan_document.hpp"

namespace msh::autonomy::plan_detail {

/// The plan of a loaded QGC `.plan` document. Throws MissionError with all its errors.
[[nodiscard]] MissionPlan import_qgc_plan(PlanDocument* doc);

}  // namespace msh::autonomy::plan_detail
