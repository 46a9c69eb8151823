# "Every event in every state": each health / LSD event injected in each mission state at
# least three times (the paper's 30 tethered flights and 270 simulations covered each event at
# least three times per state).
name: every-event-every-state
description: each event in each state, 3 times
scenario: ../default.yaml
seed: 333
enumerate:
  events: [StateEstimatorFailure, BatteryLow, BatteryCritical, EmergencyBattery, ActuatorFailure,
           LinkLost, AltimeterInconsistent, NoLandingSitesFound, LandingSiteCheckFailed]
  # largest delay after entering the state [s], inside what each state lasts in the default
  # mission: Init ~3 s (sensor warm-up), PreChecks ~2.2 s (rotor spin-up test), Takeoff ~20 s
  # (docs/autonomy.md). A later delay would not be delivered (outcome `invalid`).
  states: {Init: 2.5, PreChecks: 1.8, Takeoff: 4, Mission: 150, Land: 6}
  repeats: 3
