# An imported DEM as orbital stereo DTMs come: dems/hirise-like-nodata.tif, 96 x 90 px of 5 m
# in UTM zone 11N, about half of it nodata (a tilted strip with ragged edges and interior holes,
# as a HiRISE DTM's image-pair overlap; make_nodata_dem.py writes it). Nodata is unknown
# ground: unsafe in the truth hazard map, and the autonomy's prior map keeps landing sites off
# it. The plan stays inside the measured strip and ends beside a nodata hole.
name: dem-nodata
description: loop over an imported UTM DEM with ~50 % nodata, landing beside a nodata hole
seed: 31
terrain:
  resolution_m: 0.5
  dem: dems/hirise-like-nodata.tif
vehicle:
  preset: ../../vehicle/data/msh_hexacopter.yaml
  overrides:
    # Depth from structure-from-motion, as the paper's LSD gets it: triangulating over the
    # baseline flown between frames (~2 m) instead of a stereo pair's ~0.1 m, so sigma_z =
    # z^2 sigma_d / (f B) with f ~ 500 px, sigma_d ~ 0.2 px, B ~ 2 m gives k ~ 2e-4 1/m.
    camera: {range_sigma_per_m: 0.0002}
mission: plans/dem-nodata.yaml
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
limits: {max_sim_time_s: 400}
