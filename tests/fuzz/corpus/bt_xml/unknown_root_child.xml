<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <AlwaysSuccess/>
  </BehaviorTree>
  <Behaviortree ID="Typo">
    <AlwaysSuccess/>
  </Behaviortree>
</root>
