<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence><Parallel><TestAction name="A" outcomes="K,R,S,K"/><TestAction name="B" outcomes="K,K,R,S,K"/></Parallel><Parallel success_count="1" failure_count="2"><TestAction name="C" outcomes="K,R,K,F"/><TestAction name="D" outcomes="K,K,F,R,S"/><TestAction name="E" outcomes="R,K"/></Parallel></Sequence>
  </BehaviorTree>
</root>
