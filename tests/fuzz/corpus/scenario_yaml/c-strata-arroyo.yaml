# A small stratified campaign (the form paper-events uses) on the Arroyo flight: every cell's
# injection must be delivered in its state (tests/integration/trial_test.cpp).
name: strata-arroyo
description: two events in each of Init, Takeoff, Mission and Land
scenario: ../../../scenarios/data/arroyo.yaml
seed: 5
strata:
  states: {Init: 0, Takeoff: 2, Mission: 10, Land: 2}
  counts:
    BatteryLow: [1, 1, 1, 1]
    LandingSiteCheckFailed: [1, 1, 1, 1]
