version: 1
waypoints:
  - {x: 1, lat: 2, z: 3}
