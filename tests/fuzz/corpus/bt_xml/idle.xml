<?xml version="1.0"?>
<!-- Idle: wait until the flight controller link is up and the estimator valid. -->
<root BTCPP_format="4" main_tree_to_execute="Idle">
  <BehaviorTree ID="Idle">
    <Timeout msec="60000">
      <WaitUntilReady/>
    </Timeout>
  </BehaviorTree>
</root>
