# Seeded fault: the final state End has a transition out.
states:
  Start:
    initial: true
    tree: trees/ok.xml
    transitions: {Success: End, Failure: End}
  End:
    final: true
    tree: trees/ok.xml
    transitions: {BatteryLow: Start}
