#include "autonomy/nodes/register_mission_nodes.hpp"

#include "autonomy/nodes/node_base.hpp"

namespace msh::autonomy::nodes {

void register_mission_nodes(bt::Factory& factory, MissionContext* context) {
  register_flight_nodes(factory, context);
  register_mission_task_nodes(factory, context);
  register_landing_nodes(factory, context);
  register_energy_nodes(factory, context);
}

}  // namespace msh::autonomy::nodes
