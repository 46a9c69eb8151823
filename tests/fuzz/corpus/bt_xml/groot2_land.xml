<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="Land">
  <include path="groot2_included.xml"/>
  <BehaviorTree ID="Land">
    <ReactiveSequence name="land_root">
      <Condition ID="Cond" name="BatteryOk"/>
      <Fallback>
        <Sequence>
          <Action ID="Act" name="GoToSite"/>
          <Timeout msec="30000">
            <Act name="Descend"/>
          </Timeout>
        </Sequence>
        <SubTree ID="EmergencyDescend" _autoremap="true"/>
      </Fallback>
      <Decorator ID="ForceSuccess">
        <AlwaysSuccess/>
      </Decorator>
      <Control ID="Sequence">
        <SetInt value="3" out="{landed}"/>
      </Control>
    </ReactiveSequence>
  </BehaviorTree>

  <!-- Description of Node Models (used by Groot) -->
  <TreeNodesModel>
    <Action ID="Act" editable="true"/>
    <Condition ID="Cond" editable="true"/>
    <Action ID="SetInt" editable="true">
      <input_port name="value" type="int"/>
      <output_port name="out" type="int"/>
    </Action>
  </TreeNodesModel>
</root>
