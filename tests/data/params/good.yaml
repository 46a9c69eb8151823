# Overrides for the ParameterServer test: nested maps and a dotted key.
healthguard:
  battery:
    soc_low:
      trip: 0.25
      clear: 0.3
  link.heartbeat_age.trip: 2.5
test:
  flag: false
  count: 7
  label: "jezero"
  gains: [0.5, 1.5, 2]
