# A 1.2 km mission, the longest of the paper's second campaign: battery margins matter.
name: long-range
description: 1.2 km out-and-back survey with science and a landing-site search
seed: 11
terrain:
  resolution_m: 0.5
  generate:
    size_m: 600
    center: [200, 130]
    fbm_amplitude: 2.0
    crater_density: 200
    crater_max_diameter: 50
    rock_abundance: 0.05
vehicle:
  preset: ../../vehicle/data/msh_hexacopter.yaml
mission: plans/long-range.yaml
autonomy:
  config: ../../autonomy/data/autonomy.yaml
environment: {wind_mps: 3, gust_mps: 1.5}
limits: {max_sim_time_s: 1800}
