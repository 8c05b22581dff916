<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Fallback><Fallback><TestCondition name="A" outcomes="K,F,K"/><TestAction name="B" outcomes="K,K,S,K"/></Fallback><TestAction name="C" outcomes="R,K,F"/><TestAction name="D" outcomes="K,F,R,S"/></Fallback>
  </BehaviorTree>
</root>
