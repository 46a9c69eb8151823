# Over the imported DEM with nodata (dems/hirise-like-nodata.tif): a loop inside the measured
# strip that ends heading east towards the 30 m nodata hole 20 m east of home, so the landing
# search sees filled (invented) ground there. Home is the DEM centre.
version: 1
name: dem-nodata-loop
defaults: {speed: 2.0, acceptance_radius: 0.5}
waypoints:
  - {id: takeoff, action: takeoff, z: 10}
  - {id: north, x: 0, y: 40, z: 10}
  - {id: northwest, x: -30, y: 40, z: 10}
  - {id: west, x: -30, y: -5, z: 10}
  - {id: land, action: land, x: 8, y: -5}
