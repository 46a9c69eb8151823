#pragma once
#include "autonomy/bt/factory.hpp"
#include "autonomy/nodes/mission_context.hpp"

namespace msh::autonomy::nodes {

/// Registers every mission action/condition node with `factory`, bound to `context` (which
/// must outlive the trees built from it). Node IDs (ports in docs/autonomy.md):
///
/// Flight: HealthCheck, WaitUntilReady, IsLanded, SetMode, Arm, Disarm, ComputeTakeoffTimeout,
/// Takeoff, Descend, Land, WaitLanded, EmergencyDescend, FlyToPosition.
/// Mission: LoadMission, FlyToWaypoint, ExecuteWaypointTasks, ExecuteScienceTask,
/// NextWaypoint, MissionComplete, PostEvent.
/// Landing: SelectLandingSite, FinalSiteCheck, LandingSiteSearch.
/// Energy: CheckMissionEnergy.
void register_mission_nodes(bt::Factory& factory, MissionContext* context);

}  // namespace msh::autonomy::nodes
