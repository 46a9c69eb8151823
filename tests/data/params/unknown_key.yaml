test:
  count: 7
  colour: red
