# Seeded fault: Loiter and Hover only lead to each other; no final state from there.
states:
  Start:
    initial: true
    tree: trees/ok.xml
    transitions: {Success: Loiter, Failure: End}
  Loiter:
    tree: trees/ok.xml
    transitions: {Success: Hover, Failure: Hover}
  Hover:
    tree: trees/ok.xml
    transitions: {Success: Loiter, Failure: Loiter}
  End:
    final: true
    tree: trees/ok.xml
