# The embedded default scenario (`./run.sh`'s campaign flies it): an MSH-class hexacopter flies
# a ~1 km loop with a science stop and a landing-site search over generated Jezero-like terrain
# (crater-and-rock-strewn delta floor; rock abundance after Golombek et al. 2003 for Mars
# landing sites), then lands at the best site its LSD found. Schema: docs/scenarios.md.
name: default
description: ~1 km Jezero-like mission with Science and LandingSiteSearch tasks
seed: 2025
terrain:
  resolution_m: 0.5
  generate:
    size_m: 640
    center: [50, 130]
    fbm_amplitude: 1.5
    fbm_wavelength: 80
    crater_density: 150
    crater_max_diameter: 40
    rock_abundance: 0.04
vehicle:
  preset: ../../vehicle/data/msh_hexacopter.yaml
mission: plans/default.yaml
autonomy:
  config: ../../autonomy/data/autonomy.yaml
rates: {physics_hz: 400, controller_hz: 200, lrf_hz: 20, camera_hz: 1, autonomy_hz: 20}
environment: {wind_mps: 2, gust_mps: 1}
limits: {max_sim_time_s: 1200}
