<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence><TestAction name="A" outcomes="S"/><TestAction name="B" outcomes="R,R,S"/><TestAction name="C" outcomes="F,S"/></Sequence>
  </BehaviorTree>
</root>
