# Seeded fault: Orphan has no transition into it.
states:
  Start:
    initial: true
    tree: trees/ok.xml
    transitions: {Success: End, Failure: End}
  Orphan:
    tree: trees/ok.xml
    transitions: {Success: End, Failure: End}
  End:
    final: true
    tree: trees/ok.xml
