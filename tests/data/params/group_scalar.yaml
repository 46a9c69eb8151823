test: 5
