<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Parallel success_count="1" failure_count="1"><Sequence><TestAction name="A" outcomes="R,R,S"/><TestAction name="B" outcomes="R"/></Sequence><Fallback><TestAction name="C" outcomes="F"/><TestAction name="D" outcomes="R,R,R,S"/></Fallback></Parallel>
  </BehaviorTree>
</root>
