version: 1
waypoints:
  - x: 1
    y: 2
    z: 3
    tasks:
      - {type: landing_site_search, pattern: lawnmower, radius: 10, altitude: 5, spacing: 0}
