<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <RetryUntilSuccessful num_attempts="3"><TestAction name="A" outcomes="F,F,R,F,S"/></RetryUntilSuccessful>
  </BehaviorTree>
</root>
