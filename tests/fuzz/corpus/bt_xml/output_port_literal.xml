<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <SetInt value="1" out="5"/>
  </BehaviorTree>
</root>
