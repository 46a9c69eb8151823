# Seeded fault: Work's tree can never end (unbounded Repeat, no Timeout above it).
states:
  Start:
    initial: true
    tree: trees/ok.xml
    transitions: {Success: Work, Failure: End}
  Work:
    tree: trees/never.xml
    transitions: {Success: End, Failure: End}
  End:
    final: true
    tree: trees/ok.xml
