<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Parallel><TestAction name="A" outcomes="R,S"/><TestAction name="B" outcomes="S"/><TestAction name="C" outcomes="R,R,F,R,S"/></Parallel>
  </BehaviorTree>
</root>
