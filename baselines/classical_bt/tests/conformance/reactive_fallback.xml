<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <ReactiveFallback><TestCondition name="C" outcomes="F,F,S,F"/><TestAction name="A" outcomes="R,R,R,R,S"/></ReactiveFallback>
  </BehaviorTree>
</root>
