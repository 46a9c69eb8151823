<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <AlwaysSuccess/>
      <ForceSuccess/>
    </Sequence>
  </BehaviorTree>
</root>
