<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <ParallelAll max_failures="1"><TestAction name="A" outcomes="K,R,S,K,F"/><TestAction name="B" outcomes="K,K,R,F,K"/><TestAction name="C" outcomes="K,S,K,R,S"/></ParallelAll>
  </BehaviorTree>
</root>
