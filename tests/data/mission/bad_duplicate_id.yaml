version: 1
waypoints:
  - {id: a, x: 1, y: 2, z: 3}
  - {id: a, x: 4, y: 2, z: 3}
