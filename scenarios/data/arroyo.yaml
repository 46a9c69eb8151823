# The paper's field test (Arroyo Seco): a 10 x 10 m square at 10 m altitude over gently
# sloping, sparsely rocky desert floor.
name: arroyo
description: 10 x 10 m square at 10 m, the paper's Arroyo Seco flight
seed: 7
terrain:
  resolution_m: 0.25
  generate:
    size_m: 80
    center: [5, 5]
    fbm_amplitude: 0.3
    fbm_wavelength: 30
    slope_deg: 1.5
    crater_density: 0
    rock_abundance: 0.01
vehicle:
  preset: ../../vehicle/data/msh_hexacopter.yaml
mission: plans/arroyo.yaml
autonomy:
  config: ../../autonomy/data/autonomy.yaml
limits: {max_sim_time_s: 300}
