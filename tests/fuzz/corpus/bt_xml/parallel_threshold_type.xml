<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Parallel success_count="1.5">
      <AlwaysSuccess/>
    </Parallel>
  </BehaviorTree>
</root>
