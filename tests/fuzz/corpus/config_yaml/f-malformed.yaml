states:
  Start: {initial: true, tree: trees/ok.xml, transitions: {Success: End}
  End: {final: true}
