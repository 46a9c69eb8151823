version: 1
name: off-map
defaults: {speed: 5.0, acceptance_radius: 2.0}
waypoints:
  - {id: takeoff, action: takeoff, z: 12}
  - {id: east, x: 150, y: 0, z: 12}
  - {id: beyond, x: 150, y: 375, z: 12}
  - {id: land, action: land, x: 0, y: 0}
