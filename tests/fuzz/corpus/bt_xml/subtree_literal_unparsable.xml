<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <SubTree ID="Check" value="lots"/>
  </BehaviorTree>
  <BehaviorTree ID="Check">
    <IsPositive value="{value}"/>
  </BehaviorTree>
</root>
