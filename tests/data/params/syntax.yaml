test:
  count: [1
