<?xml version="1.0"?>
<!-- Mission: fly the plan's waypoints in order and run each waypoint's tasks. -->
<root BTCPP_format="4" main_tree_to_execute="Mission">
  <BehaviorTree ID="Mission">
    <Sequence>
      <SetMode mode="Offboard"/>
      <Repeat num_cycles="{@waypoint_count}">
        <Sequence name="Leg">
          <FlyToWaypoint index="{@mission_index}"/>
          <ExecuteWaypointTasks index="{@mission_index}"/>
          <NextWaypoint index="{@mission_index}"/>
        </Sequence>
      </Repeat>
      <MissionComplete/>
    </Sequence>
  </BehaviorTree>
</root>
