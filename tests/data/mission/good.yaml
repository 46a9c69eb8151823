# A small science mission in our format (local ENU around home, plus one lat/lon waypoint).
version: 1
name: arroyo-demo
datum: wgs84
home: {lat: 34.2000, lon: -118.1700, alt: 300.0}
defaults: {speed: 4.0, acceptance_radius: 1.0}
waypoints:
  - id: takeoff
    action: takeoff
    z: 10
  - id: wp1
    x: 40
    y: 0
    z: 10
    speed: 5.0
    heading_deg: 90
    tasks:
      - type: science
        id: outcrop
        name: rock_outcrop
        duration_s: 12
        heading_deg: 45
  - id: wp2
    lat: 34.2003
    lon: -118.1700
    alt: 12
    acceptance_radius: 2.0
    tasks:
      - type: landing_site_search
        id: search1
        pattern: lawnmower
        radius: 10
        altitude: 8
        spacing: 5
        when: {key: operator.search_approved, op: "==", value: true}
  - id: land
    action: land
    x: 0
    y: 0
