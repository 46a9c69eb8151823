# Terrain-relative flight over rising ground: a generated plane sloping 8 deg up to the east
# (a 14 % grade, 28 m of rise over the 200 m leg out, and down again on the way back),
# smooth and nearly rock-free, so the height
# above ground the vehicle holds is set by the terrain hold alone. The plan holds 12 m above
# the ground (altitude_reference: terrain). tests/scenarios/terrain_flight_test.cpp.
name: slope-terrain
description: 200 m uphill and back at 12 m above the ground
seed: 11
terrain:
  resolution_m: 0.5
  generate:
    size_m: 320
    center: [100, 0]
    fbm_amplitude: 0.3
    fbm_wavelength: 40
    slope_deg: 8
    slope_azimuth_deg: 270
    crater_density: 0
    rock_abundance: 0.005
vehicle:
  preset: ../../../vehicle/data/msh_hexacopter.yaml
  overrides:
    camera: {range_sigma_per_m: 0.0002}
mission: plans/slope-terrain.yaml
autonomy:
  config: ../../../autonomy/data/autonomy.yaml
  params:
    healthguard.battery.voltage.trip: 38.4
    healthguard.battery.voltage.clear: 39.6
    healthguard.battery.current.trip: 160
    healthguard.battery.current.clear: 140
    healthguard.actuator.time_constant: 0.1
environment: {wind_mps: 1, gust_mps: 0.5}
limits: {max_sim_time_s: 400}
