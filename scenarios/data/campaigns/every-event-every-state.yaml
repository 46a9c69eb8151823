# "Every event in every state": each health / LSD event injected in each mission state at
# least three times (the paper's 30 tethered flights and 270 simulations covered each event at
# least three times per state).
name: every-event-every-state
description: each event in each state, 3 times
scenario: ../default.yaml
seed: 333
enumerate:
  events: [StateEstimatorFailure, BatteryLow, BatteryCritical, EmergencyBattery, ActuatorFailure,
           LinkLost, AltimeterInconsistent, NoLandingSitesFound, LandingSiteCheckFailed]
  # largest delay after entering the state [s]; Init and PreChecks are left at their first
  # autonomy step today (their trees only load the plan and check health), so their events are
  # injected at that step: with a longer delay they were never delivered (outcome `invalid`).
  states: {Init: 0, PreChecks: 0, Takeoff: 4, Mission: 150, Land: 6}
  repeats: 3
