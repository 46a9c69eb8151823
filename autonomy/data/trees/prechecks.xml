<?xml version="1.0"?>
<!-- PreChecks: healthy, on the ground, battery sufficient before arming. -->
<root BTCPP_format="4" main_tree_to_execute="PreChecks">
  <BehaviorTree ID="PreChecks">
    <Sequence>
      <HealthCheck name="PreflightHealth" min_soc="0.5"/>
      <IsLanded/>
    </Sequence>
  </BehaviorTree>
</root>
