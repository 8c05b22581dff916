<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence><Repeat num_cycles="3"><TestAction name="A" outcomes="S,K,S,R,S,K"/></Repeat><RetryUntilSuccessful num_attempts="3"><TestAction name="B" outcomes="F,K,F,F,R,K,S"/></RetryUntilSuccessful><KeepRunningUntilFailure><TestAction name="C" outcomes="K,S,K,F"/></KeepRunningUntilFailure></Sequence>
  </BehaviorTree>
</root>
