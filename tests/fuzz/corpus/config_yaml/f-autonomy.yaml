# msh shipped autonomy configuration: the paper's FSM (Idle, Init, PreChecks, Takeoff, Mission,
# Land, EmergencyLand, Terminate), one behavior tree per state, the event priorities and the
# default parameters. Check it with `msh verify autonomy/data/autonomy.yaml`.
# Reasoning for each transition: docs/autonomy.md.
parameters: params.yaml

# Internal event of the Takeoff tree: the takeoff was aborted and the vehicle is back on the
# ground, disarmed.
events: [TakeoffAborted]

# Several events in the same tick are applied most urgent first (docs/autonomy.md).
priorities:
  - EmergencyBattery
  - BatteryCritical
  - StateEstimatorFailure
  - ActuatorFailure
  - AltimeterInconsistent
  - LinkLost
  - BatteryLow
  - LandingSiteSearchFailed
  - LandingSiteCheckFailed
  - NoLandingSitesFound
  - TakeoffAborted
  - Failure
  - Success

states:
  Idle:
    initial: true
    tree: trees/idle.xml
    transitions:
      Success: Init
      Failure: Terminate
      EmergencyBattery: Terminate
      BatteryCritical: Terminate
      StateEstimatorFailure: Terminate
      ActuatorFailure: Terminate

  Init:
    tree: trees/init.xml
    transitions:
      Success: PreChecks
      Failure: Terminate
      EmergencyBattery: Terminate
      BatteryCritical: Terminate
      StateEstimatorFailure: Terminate
      ActuatorFailure: Terminate
      LinkLost: Terminate

  PreChecks:
    tree: trees/prechecks.xml
    transitions:
      Success: Takeoff
      Failure: Terminate
      EmergencyBattery: Terminate
      BatteryCritical: Terminate
      BatteryLow: Terminate
      StateEstimatorFailure: Terminate
      ActuatorFailure: Terminate
      AltimeterInconsistent: Terminate
      LinkLost: Terminate

  Takeoff:
    tree: trees/takeoff.xml
    transitions:
      Success: Mission
      Failure: EmergencyLand
      TakeoffAborted: Terminate
      EmergencyBattery: EmergencyLand
      BatteryCritical: EmergencyLand
      StateEstimatorFailure: EmergencyLand
      ActuatorFailure: EmergencyLand
      LinkLost: EmergencyLand
      BatteryLow: Land
      AltimeterInconsistent: Land

  Mission:
    tree: trees/mission.xml
    transitions:
      Success: Land
      Failure: Land
      EmergencyBattery: EmergencyLand
      BatteryCritical: EmergencyLand
      StateEstimatorFailure: EmergencyLand
      ActuatorFailure: EmergencyLand
      LinkLost: EmergencyLand
      BatteryLow: Land
      AltimeterInconsistent: Land

  Land:
    tree: trees/land.xml
    transitions:
      Success: Terminate
      Failure: EmergencyLand
      EmergencyBattery: EmergencyLand
      BatteryCritical: EmergencyLand
      StateEstimatorFailure: EmergencyLand
      ActuatorFailure: EmergencyLand
      LinkLost: EmergencyLand
      LandingSiteSearchFailed: EmergencyLand
      LandingSiteCheckFailed: Land

  EmergencyLand:
    tree: trees/emergency_land.xml
    transitions:
      Success: Terminate
      Failure: Terminate

  Terminate:
    final: true
    tree: trees/terminate.xml
