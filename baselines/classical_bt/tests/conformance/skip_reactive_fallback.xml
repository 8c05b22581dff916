<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <ReactiveFallback><TestCondition name="A" outcomes="K,F,K,K,S"/><TestAction name="B" outcomes="R,K,R,K,F"/><TestAction name="C" outcomes="K,R,S,K"/></ReactiveFallback>
  </BehaviorTree>
</root>
