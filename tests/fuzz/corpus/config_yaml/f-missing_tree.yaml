# Seeded faults: Start's tree file does not exist; Mid names no tree; Bad's tree does not load.
states:
  Start:
    initial: true
    tree: trees/does_not_exist.xml
    transitions: {Success: Mid, Failure: End}
  Mid:
    transitions: {Success: Bad, Failure: End}
  Bad:
    tree: trees/broken.xml
    transitions: {Success: End, Failure: End}
  End:
    final: true
    tree: trees/ok.xml
