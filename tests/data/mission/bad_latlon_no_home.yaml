version: 1
waypoints:
  - {lat: 34.2, lon: -118.1, alt: 10}
