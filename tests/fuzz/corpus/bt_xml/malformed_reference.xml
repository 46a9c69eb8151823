<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <IsPositive value="{two words}"/>
    </Sequence>
  </BehaviorTree>
</root>
