# Fault-free missions: the default campaign's dispersions (mission layouts and lengths, wind,
# battery capacity, sensor noise) with no injected event and no fault. Every trial should end
# `completed`, or `refused` before takeoff when its plan does not fit the battery.
name: nominal
description: default dispersions, no event, no fault
scenario: ../default.yaml
seed: 7
trials: 200
dispersions:
  waypoints: {uniform_int: [5, 12]}
  mission_length_m: {uniform: [200, 1000]}
  wind_mps: {uniform: [0, 4]}
  battery_capacity_scale: {uniform: [0.7, 1.0]}
  sensor_noise_scale: {uniform: [0.8, 1.5]}
