version: 1
waypoints:
  - x: 1
    y: 2
    z: 3
    tasks:
      - type: science
        duration_s: 3
        when: {key: k, op: "<", value: "abc"}
