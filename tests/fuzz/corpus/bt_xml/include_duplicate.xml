<root BTCPP_format="4" main_tree_to_execute="EmergencyDescend">
  <include path="groot2_included.xml"/>
  <BehaviorTree ID="EmergencyDescend">
    <AlwaysSuccess/>
  </BehaviorTree>
</root>
