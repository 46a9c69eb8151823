<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <RetryUntilSuccessful
        num_attempts="three">
      <AlwaysSuccess/>
    </RetryUntilSuccessful>
  </BehaviorTree>
</root>
