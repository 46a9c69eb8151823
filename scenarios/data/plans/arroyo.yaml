# The paper's Arroyo Seco field test: a 10 x 10 m square at 10 m altitude.
version: 1
name: arroyo-square
defaults: {speed: 2.0, acceptance_radius: 0.5}
waypoints:
  - {id: takeoff, action: takeoff, z: 10}
  - {id: c1, x: 10, y: 0, z: 10}
  - {id: c2, x: 10, y: 10, z: 10}
  - {id: c3, x: 0, y: 10, z: 10}
  - {id: c4, x: 0, y: 0, z: 10}
  - {id: land, action: land, x: 0, y: 0}
