<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Parallel success_count="2" failure_count="2"><TestAction name="A" outcomes="R,R,S"/><TestAction name="B" outcomes="F,R,F"/><TestAction name="C" outcomes="R,S"/><TestAction name="D" outcomes="R"/></Parallel>
  </BehaviorTree>
</root>
