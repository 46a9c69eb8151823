<?xml version="1.0"?>
<!-- not a BT.CPP document -->
<tree BTCPP_format="4">
  <BehaviorTree ID="Main">
    <AlwaysSuccess/>
  </BehaviorTree>
</tree>
