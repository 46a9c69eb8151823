# The paper's first Monte Carlo series (Table I): 170 trials of the fixed default mission, each
# with one random health event injected during Init, Takeoff, Mission or Land, to check that
# the autonomy takes the table's transition and still reaches Terminate safely.
name: paper-events
description: 170 trials, random health events injected in Init, Takeoff, Mission and Land
scenario: ../default.yaml
seed: 170
trials: 170
dispersions:
  event:
    names: [StateEstimatorFailure, BatteryLow, BatteryCritical, EmergencyBattery,
            NoLandingSitesFound, LandingSiteCheckFailed]
    # state: largest delay after entering it [s] (short states get short delays so the event
    # lands inside the state)
    states: {Init: 0.5, Takeoff: 4, Mission: 150, Land: 6}
  wind_mps: {uniform: [0, 4]}
  sensor_noise_scale: {uniform: [0.8, 1.5]}
