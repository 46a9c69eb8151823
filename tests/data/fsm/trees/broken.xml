<?xml version="1.0"?>
<root BTCPP_format="4" main_tree_to_execute="Broken">
  <BehaviorTree ID="Broken">
    <NoSuchNode/>
  </BehaviorTree>
</root>
