# A clean configuration: verifies with no findings.
states:
  Start:
    initial: true
    tree: trees/ok.xml
    transitions: {Success: Work, Failure: End}
  Work:
    tree: trees/ok.xml
    transitions: {Success: End, Failure: End, BatteryLow: End}
  End:
    final: true
    tree: trees/ok.xml
