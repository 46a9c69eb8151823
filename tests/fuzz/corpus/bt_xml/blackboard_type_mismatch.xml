<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <SetInt out="{x}"/>
      <SetText out="{x}"/>
    </Sequence>
  </BehaviorTree>
</root>
