# Seeded fault: 'BateryLow' is misspelt; 'Custom' is declared and fine.
events: [Custom]
states:
  Start:
    initial: true
    tree: trees/ok.xml
    transitions: {Success: End, Failure: End, BateryLow: End, Custom: End}
  End:
    final: true
    tree: trees/ok.xml
