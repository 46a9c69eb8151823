<?xml version="1.0"?>
<!-- Seeded fault: an unbounded Repeat of a child that always succeeds, with no Timeout above
     it: the tree can never return Success or Failure. -->
<root BTCPP_format="4" main_tree_to_execute="Never">
  <BehaviorTree ID="Never">
    <Sequence>
      <AlwaysSuccess/>
      <Repeat num_cycles="-1">
        <AlwaysSuccess name="spin"/>
      </Repeat>
    </Sequence>
  </BehaviorTree>
</root>
