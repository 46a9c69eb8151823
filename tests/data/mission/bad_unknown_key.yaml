version: 1
waypoints:
  - {x: 1, y: 2, z: 3, sped: 4}
