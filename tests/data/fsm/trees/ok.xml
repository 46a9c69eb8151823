<?xml version="1.0"?>
<!-- A tree that can succeed and fail: one condition node. -->
<root BTCPP_format="4" main_tree_to_execute="Ok">
  <BehaviorTree ID="Ok">
    <IsLanded/>
  </BehaviorTree>
</root>
