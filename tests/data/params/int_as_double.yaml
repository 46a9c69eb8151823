test:
  count: 2.5
