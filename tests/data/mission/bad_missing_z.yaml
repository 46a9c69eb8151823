version: 1
waypoints:
  - {x: 1, y: 2}
