<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <ParallelAll max_failures="2"><TestAction name="A" outcomes="R,F,S"/><TestAction name="B" outcomes="S,F"/><TestAction name="C" outcomes="R,R,F,R,S"/></ParallelAll>
  </BehaviorTree>
</root>
