<?xml version="1.0"?>
<!-- EmergencyLand: rapid descent. If the Landing Site Manager holds a fallback site within
     15 m (the paper's "continuously detect and maintain fallback landing sites") and the
     position estimate can still be flown on, fly there at the current altitude first and
     descend onto it; otherwise descend rapidly to 8 m (the depth camera resolves 10 cm rocks
     only below ~12 m: the frames of the descent's last metres count, docs/lsd.md) and take a
     site within 10 m; no hover there (a vehicle short of thrust, e.g. cells lost, must not
     linger); otherwise go on descending at the current position
     (OFFBOARD velocity control); if OFFBOARD is not available, PX4's AUTO.LAND. Then disarm.
     15 m at 5 m/s costs ~3 s: small against the descent itself. -->
<root BTCPP_format="4" main_tree_to_execute="EmergencyLand">
  <BehaviorTree ID="EmergencyLand">
    <Sequence>
      <Fallback>
        <Sequence name="NearbyFallbackSite">
          <PositionTrusted/>
          <SelectLandingSite strategy="closest" max_distance="15" site_id="{site_id}" site_position="{site_position}"/>
          <FlyToPosition position="{site_position}" keep_altitude="true" speed="5"/>
          <EmergencyDescend/>
        </Sequence>
        <Sequence name="LookLower">
          <PositionTrusted/>
          <EmergencyDescend to_agl="8"/>
          <SelectLandingSite strategy="closest" max_distance="10" site_id="{site_id}" site_position="{site_position}"/>
          <FlyToPosition position="{site_position}" keep_altitude="true" speed="3"/>
          <EmergencyDescend/>
        </Sequence>
        <EmergencyDescend/>
        <Sequence>
          <Land/>
          <WaitLanded/>
        </Sequence>
      </Fallback>
      <Disarm/>
    </Sequence>
  </BehaviorTree>
</root>
