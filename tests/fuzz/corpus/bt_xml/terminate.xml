<?xml version="1.0"?>
<!-- Terminate (final): make sure the vehicle is disarmed on the ground. -->
<root BTCPP_format="4" main_tree_to_execute="Terminate">
  <BehaviorTree ID="Terminate">
    <Sequence>
      <WaitLanded/>
      <Disarm/>
    </Sequence>
  </BehaviorTree>
</root>
