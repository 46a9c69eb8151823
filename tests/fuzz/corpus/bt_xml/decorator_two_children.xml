<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <Inverter>
        <AlwaysSuccess/>
        <AlwaysFailure/>
      </Inverter>
    </Sequence>
  </BehaviorTree>
</root>
