<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <SubTree ID="Missing" target="{goal}"/>
    </Sequence>
  </BehaviorTree>
</root>
