test:
  count: 1
  count: 2
