# A small campaign used by the Monte Carlo machinery tests.
name: tiny
description: runner tests
scenario: ../scenarios/minimal.yaml
seed: 77
trials: 24
dispersions:
  waypoints: {uniform_int: [5, 15]}
  wind_mps: {uniform: [0, 5]}
  initial_soc: {normal: [0.95, 0.02], clamp: [0.8, 1.0]}
  event:
    names: [BatteryLow, BatteryCritical, StateEstimatorFailure]
    weights: [1, 1, 2]
    states: {Init: 0.5, Takeoff: 3, Mission: 60, Land: 3}
  fault:
    kinds:
      - {component: rotor, type: degraded, index_count: 6, magnitude: {uniform: [0.3, 0.7]}}
      - {component: battery, type: "off", magnitude: {constant: 1}}
    onset_s: {uniform: [30, 300]}
