<?xml version="1.0"?>
<!-- Init: load the mission plan's progress onto the GlobalBlackboard. -->
<root BTCPP_format="4" main_tree_to_execute="Init">
  <BehaviorTree ID="Init">
    <LoadMission/>
  </BehaviorTree>
</root>
