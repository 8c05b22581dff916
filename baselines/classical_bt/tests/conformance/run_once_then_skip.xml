<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence><RunOnce><TestAction name="A" outcomes="K,R,S,F"/></RunOnce><RunOnce then_skip="true"><TestAction name="B" outcomes="F,S"/></RunOnce><TestAction name="C" outcomes="S,F,S"/></Sequence>
  </BehaviorTree>
</root>
