<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <KeepRunningUntilFailure><TestAction name="A" outcomes="S,R,S,F,S"/></KeepRunningUntilFailure>
  </BehaviorTree>
</root>
