test:
  flag: true
  gain: fast
