version: 1
waypoints:
  - x: 1
    y: 2
    z: 3
    speed: -1
