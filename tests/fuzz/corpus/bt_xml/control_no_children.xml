<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Fallback>
      <AlwaysSuccess/>
      <ReactiveSequence/>
    </Fallback>
  </BehaviorTree>
</root>
