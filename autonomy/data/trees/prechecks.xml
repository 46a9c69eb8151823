<?xml version="1.0"?>
<!-- PreChecks: healthy, on the ground, battery sufficient for the whole plan with a landing-site
     search, a landing and a reserve (CheckMissionEnergy: a plan that does not fit is refused
     here, before takeoff); then a rotor spin-up test (arm, spool up to idle, compare every
     rotor's measured speed with its command, disarm) before Takeoff arms for flight. -->
<root BTCPP_format="4" main_tree_to_execute="PreChecks">
  <BehaviorTree ID="PreChecks">
    <Sequence>
      <HealthCheck name="PreflightHealth" min_soc="0.5"/>
      <IsLanded/>
      <CheckMissionEnergy/>
      <RotorSpinUpTest/>
    </Sequence>
  </BehaviorTree>
</root>
