<?xml version="1.0"?>
<!-- EmergencyLand: rapid descent at the current position (OFFBOARD velocity control); if
     OFFBOARD is not available, PX4's AUTO.LAND at the current position. Then disarm. -->
<root BTCPP_format="4" main_tree_to_execute="EmergencyLand">
  <BehaviorTree ID="EmergencyLand">
    <Sequence>
      <Fallback>
        <EmergencyDescend/>
        <Sequence>
          <Land/>
          <WaitLanded/>
        </Sequence>
      </Fallback>
      <Disarm/>
    </Sequence>
  </BehaviorTree>
</root>
