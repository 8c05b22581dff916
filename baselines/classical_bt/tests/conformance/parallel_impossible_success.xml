<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Parallel success_count="3" failure_count="3"><TestAction name="A" outcomes="R,S"/><TestAction name="B" outcomes="F"/><TestAction name="C" outcomes="R"/></Parallel>
  </BehaviorTree>
</root>
