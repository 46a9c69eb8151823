<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <Condition ID="SetInt" out="{x}"/>
    </Sequence>
  </BehaviorTree>
</root>
