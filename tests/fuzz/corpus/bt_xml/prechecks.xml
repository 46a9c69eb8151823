<?xml version="1.0"?>
<!-- PreChecks: healthy, on the ground, battery sufficient; then a rotor spin-up test (arm,
     spool up to idle, compare every rotor's measured speed with its command, disarm) before
     Takeoff arms for flight. -->
<root BTCPP_format="4" main_tree_to_execute="PreChecks">
  <BehaviorTree ID="PreChecks">
    <Sequence>
      <HealthCheck name="PreflightHealth" min_soc="0.5"/>
      <IsLanded/>
      <RotorSpinUpTest/>
    </Sequence>
  </BehaviorTree>
</root>
