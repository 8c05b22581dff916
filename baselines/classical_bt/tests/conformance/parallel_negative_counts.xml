<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Parallel success_count="1" failure_count="-1"><TestAction name="A" outcomes="F,R,F"/><TestAction name="B" outcomes="R,F"/><TestAction name="C" outcomes="R,R,S"/></Parallel>
  </BehaviorTree>
</root>
