# The default campaign `./run.sh` runs: the default scenario with mixed dispersions — one random
# health or landing-site event per trial in a random state, random mission layouts and lengths,
# wind, battery capacity and sensor noise.
name: default
description: default scenario, mixed events, mission lengths, wind, battery and noise
scenario: ../default.yaml
seed: 1
trials: 100
dispersions:
  waypoints: {uniform_int: [5, 12]}
  mission_length_m: {uniform: [200, 1000]}
  wind_mps: {uniform: [0, 4]}
  battery_capacity_scale: {uniform: [0.7, 1.0]}
  sensor_noise_scale: {uniform: [0.8, 1.5]}
  event:
    names: [BatteryLow, BatteryCritical, StateEstimatorFailure, EmergencyBattery,
            NoLandingSitesFound, LandingSiteCheckFailed]
    # largest delay after entering the state [s], inside what each state lasts: Init ~3 s
    # (sensor warm-up, docs/autonomy.md), Takeoff ~20 s, Mission ~395 s, Land ~30 s.
    states: {Init: 2.5, Takeoff: 4, Mission: 150, Land: 6}
