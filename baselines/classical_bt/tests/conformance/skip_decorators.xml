<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence><Inverter><TestAction name="A" outcomes="K,S,R,K"/></Inverter><ForceSuccess><TestAction name="B" outcomes="K,F,R,K"/></ForceSuccess><ForceFailure><TestAction name="C" outcomes="K,K,S"/></ForceFailure><TestAction name="D" outcomes="S"/></Sequence>
  </BehaviorTree>
</root>
