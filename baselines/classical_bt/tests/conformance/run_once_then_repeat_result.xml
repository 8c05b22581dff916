<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence><RunOnce then_skip="false"><TestAction name="A" outcomes="R,S,F"/></RunOnce><TestAction name="B" outcomes="R,S,F"/></Sequence>
  </BehaviorTree>
</root>
