<?xml version="1.0"?>
<!-- A tree that can succeed and fail: fallback between a failing and a succeeding check. -->
<root BTCPP_format="4" main_tree_to_execute="Ok">
  <BehaviorTree ID="Ok">
    <Fallback>
      <AlwaysFailure/>
      <AlwaysSuccess/>
    </Fallback>
  </BehaviorTree>
</root>
