<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <BehaviorTree ID="EmergencyDescend">
    <Sequence>
      <Act name="RapidDescent"/>
      <SetInt value="1" out="{landed}"/>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="Act"/>
  </TreeNodesModel>
</root>
