<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <Action name="no_id"/>
    </Sequence>
  </BehaviorTree>
</root>
