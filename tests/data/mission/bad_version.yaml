version: 2
waypoints:
  - {x: 1, y: 2, z: 3}
