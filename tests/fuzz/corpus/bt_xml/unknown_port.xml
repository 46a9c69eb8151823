<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <Repeat num_cycles="2" num_cylces="3">
        <AlwaysSuccess/>
      </Repeat>
    </Sequence>
  </BehaviorTree>
</root>
