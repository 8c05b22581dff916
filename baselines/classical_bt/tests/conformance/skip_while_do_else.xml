<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence><WhileDoElse><TestCondition name="C" outcomes="S,S,F,F,S"/><TestAction name="D" outcomes="K,R,K,S"/><TestAction name="E" outcomes="R,K,F"/></WhileDoElse><TestAction name="N" outcomes="S"/></Sequence>
  </BehaviorTree>
</root>
