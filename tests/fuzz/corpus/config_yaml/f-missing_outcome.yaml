# Seeded fault: Work has no transition for its BT's Failure.
states:
  Start:
    initial: true
    tree: trees/ok.xml
    transitions: {Success: Work, Failure: End}
  Work:
    tree: trees/ok.xml
    transitions: {Success: End, BatteryLow: End}
  End:
    final: true
    tree: trees/ok.xml
