version: 1
home: {lat: 95, lon: 0, alt: 0}
waypoints:
  - {x: 1, y: 2, z: 3}
