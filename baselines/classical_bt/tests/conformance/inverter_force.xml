<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence><Inverter><TestAction name="A" outcomes="R,F,S"/></Inverter><ForceSuccess><TestAction name="B" outcomes="F,R,S"/></ForceSuccess><ForceFailure><TestAction name="C" outcomes="S,R"/></ForceFailure></Sequence>
  </BehaviorTree>
</root>
