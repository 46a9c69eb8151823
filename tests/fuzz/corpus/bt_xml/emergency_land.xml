<?xml version="1.0"?>
<!-- EmergencyLand: rapid descent. If the Landing Site Manager holds a fallback site within
     15 m (the paper's "continuously detect and maintain fallback landing sites") and the
     position estimate can still be flown on, fly there at the current altitude first and
     descend onto it; otherwise descend rapidly to 8 m (the depth camera resolves 10 cm rocks
     only below ~12 m: the frames of the descent's last metres count, docs/lsd.md) and take a
     site within 10 m; no hover there (a vehicle short of thrust, e.g. cells lost, must not
     linger); otherwise go on descending at the current position
     (OFFBOARD velocity control); if OFFBOARD is not available, PX4's AUTO.LAND. Then disarm.
     15 m at 5 m/s costs ~3 s: small against the descent itself. The descent to 8 m glides
     ahead at 1.5 m/s (about 15 m over the 10 s from cruise height): the camera, tilted 45 deg
     forward, sees ground 0.4-2.5 heights ahead, so a vertical descent only ever looks at the
     same patch ahead, while the glide brings new ground into the near, rock-resolving part
     of the view in every frame of the descent's last metres; it adds no time and no thrust.
     Still no site: the descent goes on (DescendLooking) gliding at 1 m/s down to 3 m and
     diverts to the first site that shows up within 10 m; these are the lowest frames, which
     resolve rocks best. The vehicle never stops to look: the vertical rate is the one of the
     plain descent, so a vehicle short of thrust is on the ground as soon as before. -->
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
          <EmergencyDescend to_agl="8" forward_speed="1.5"/>
          <SelectLandingSite strategy="closest" max_distance="10" site_id="{site_id}" site_position="{site_position}"/>
          <FlyToPosition position="{site_position}" keep_altitude="true" speed="3"/>
          <EmergencyDescend/>
        </Sequence>
        <Sequence name="DescendLooking">
          <PositionTrusted/>
          <ReactiveFallback>
            <SelectLandingSite strategy="closest" max_distance="10" site_id="{site_id}" site_position="{site_position}"/>
            <ForceFailure>
              <EmergencyDescend to_agl="3" forward_speed="1"/>
            </ForceFailure>
          </ReactiveFallback>
          <FlyToPosition position="{site_position}" keep_altitude="true" speed="2"/>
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
