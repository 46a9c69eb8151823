# A 1.2 km mission, the longest of the paper's second campaign: battery margins matter.
name: long-range
description: 1.2 km out-and-back survey with science and a landing-site search
seed: 12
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
  overrides:
    # Depth from structure-from-motion, as the paper's LSD gets it: triangulating over the
    # baseline flown between frames (~2 m) instead of a stereo pair's ~0.1 m, so sigma_z =
    # z^2 sigma_d / (f B) with f ~ 500 px, sigma_d ~ 0.2 px, B ~ 2 m gives k ~ 2e-4 1/m.
    camera: {range_sigma_per_m: 0.0002}
mission: plans/long-range.yaml
autonomy:
  config: ../../autonomy/data/autonomy.yaml
  params:
    # Battery limits for the MSH hexacopter's 12s8p pack of 18650 VTC6-class cells
    # (vehicle/data/msh_hexacopter.yaml): under-voltage at 3.2 V/cell under load (cut-off is
    # 2.5 V/cell), over-current at 20 A/cell continuous (Sony US18650VTC6 datasheet) x 8p.
    healthguard.battery.voltage.trip: 38.4
    healthguard.battery.voltage.clear: 39.6
    healthguard.battery.current.trip: 160
    healthguard.battery.current.clear: 140
    # Rotor speed is judged against the preset's motor lag (motor_time_constant 0.1 s).
    healthguard.actuator.time_constant: 0.1
environment: {wind_mps: 3, gust_mps: 1.5}
limits: {max_sim_time_s: 1800}
