<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <ReactiveSequence><TestCondition name="C" outcomes="S,F,S"/><RetryUntilSuccessful num_attempts="2"><TestAction name="A" outcomes="F,R,F,R,F,S"/></RetryUntilSuccessful></ReactiveSequence>
  </BehaviorTree>
</root>
