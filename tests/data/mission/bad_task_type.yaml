version: 1
waypoints:
  - x: 1
    y: 2
    z: 3
    tasks:
      - {type: dance, duration_s: 3}
