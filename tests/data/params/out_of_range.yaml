test:
  count: 3
  gain: 12.5
