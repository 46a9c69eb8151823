<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <AlwaysSuccess/>
      <Timeout>
        <AlwaysSuccess/>
      </Timeout>
    </Sequence>
  </BehaviorTree>
</root>
