# The default mission: a ~1 km loop over generated Jezero-like terrain with a science stop and
# a landing-site search, then landing at the best site near the last waypoint.
version: 1
name: jezero-loop
defaults: {speed: 5.0, acceptance_radius: 2.0}
waypoints:
  - {id: takeoff, action: takeoff, z: 20}
  - {id: wp1, x: 120, y: 40, z: 20}
  - id: wp2
    x: 220
    y: 150
    z: 20
    tasks:
      - {type: science, id: delta_outcrop, duration_s: 15, heading_deg: 45, name: delta outcrop}
  - {id: wp3, x: 140, y: 260, z: 20}
  - {id: wp4, x: -20, y: 230, z: 20}
  - id: wp5
    x: -120
    y: 120
    z: 20
    tasks:
      - {type: landing_site_search, pattern: lawnmower, radius: 15, altitude: 8, spacing: 6}
  - {id: wp6, x: -60, y: 10, z: 20}
  - {id: land, action: land, x: -20, y: 0}
