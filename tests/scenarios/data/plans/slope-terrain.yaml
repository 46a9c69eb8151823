version: 1
name: slope-terrain
defaults: {speed: 5.0, acceptance_radius: 2.0, altitude_reference: terrain}
waypoints:
  - {id: takeoff, action: takeoff, z: 12}
  - {id: uphill, x: 200, y: 0, z: 12}
  - {id: back, x: 10, y: 0, z: 12}
  - {id: land, action: land, x: 10, y: 0}
