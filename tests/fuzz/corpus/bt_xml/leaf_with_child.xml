<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <AlwaysSuccess>
        <AlwaysFailure/>
      </AlwaysSuccess>
    </Sequence>
  </BehaviorTree>
</root>
