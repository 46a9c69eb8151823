<?xml version="1.0"?>
<!-- Init: load the mission plan's progress onto the GlobalBlackboard, then wait for the
     sensors to come up: the estimator through its static initialisation, the range finder
     seeing the ground, the battery monitor. Bounded by a Timeout: a sensor that never comes
     up fails Init (-> Terminate). -->
<root BTCPP_format="4" main_tree_to_execute="Init">
  <BehaviorTree ID="Init">
    <Sequence>
      <LoadMission/>
      <Timeout msec="30000">
        <WaitSensorsReady/>
      </Timeout>
    </Sequence>
  </BehaviorTree>
</root>
