# scenarios/data/arroyo.yaml over rockier ground (rock abundance 0.10) with Landing Site
# Detection off: the Land state finds no site, EmergencyLand descends where it is, and the
# vehicle touches down gently beside rocks the truth hazard map flags (an unsafe landing, no
# physical limit crossed). With two rotors cut in flight the same trial is a physical crash.
name: arroyo-blind-landing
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
    rock_abundance: 0.1
vehicle:
  preset: ../../../vehicle/data/msh_hexacopter.yaml
  overrides:
    # Depth from structure-from-motion, as the paper's LSD gets it: triangulating over the
    # baseline flown between frames (~2 m) instead of a stereo pair's ~0.1 m, so sigma_z =
    # z^2 sigma_d / (f B) with f ~ 500 px, sigma_d ~ 0.2 px, B ~ 2 m gives k ~ 2e-4 1/m.
    camera: {range_sigma_per_m: 0.0002}
mission: ../../../scenarios/data/plans/arroyo.yaml
autonomy:
  config: ../../../autonomy/data/autonomy.yaml
  params:
    autonomy.lsd.enabled: false
    # Battery limits for the MSH hexacopter's 12s8p pack of 18650 VTC6-class cells
    # (vehicle/data/msh_hexacopter.yaml): under-voltage at 3.2 V/cell under load (cut-off is
    # 2.5 V/cell), over-current at 20 A/cell continuous (Sony US18650VTC6 datasheet) x 8p.
    healthguard.battery.voltage.trip: 38.4
    healthguard.battery.voltage.clear: 39.6
    healthguard.battery.current.trip: 160
    healthguard.battery.current.clear: 140
    # Rotor speed is judged against the preset's motor lag (motor_time_constant 0.1 s).
    healthguard.actuator.time_constant: 0.1
