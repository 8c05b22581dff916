<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Fallback><TestAction name="A" outcomes="F"/><TestAction name="B" outcomes="R,F,R,S"/><TestAction name="C" outcomes="S,F"/></Fallback>
  </BehaviorTree>
</root>
