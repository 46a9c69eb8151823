# A 1.2 km out-and-back survey: the upper end of the paper's second campaign.
version: 1
name: long-range
defaults: {speed: 6.0, acceptance_radius: 2.0}
waypoints:
  - {id: takeoff, action: takeoff, z: 25}
  - {id: wp1, x: 150, y: 0, z: 25}
  - {id: wp2, x: 300, y: 60, z: 25}
  - id: wp3
    x: 420
    y: 160
    z: 25
    tasks:
      - {type: science, id: crater_rim, duration_s: 20, name: crater rim}
  - {id: wp4, x: 330, y: 260, z: 25}
  - {id: wp5, x: 180, y: 230, z: 25}
  - id: wp6
    x: 60
    y: 120
    z: 25
    tasks:
      - {type: landing_site_search, pattern: spiral, radius: 20, altitude: 8, spacing: 6}
  - {id: land, action: land, x: 20, y: 20}
