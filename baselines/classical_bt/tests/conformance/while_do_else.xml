<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <WhileDoElse><TestCondition name="C" outcomes="S,S,F,F,S,F"/><TestAction name="D" outcomes="R,R,R,S"/><TestAction name="E" outcomes="R,R,S,F"/></WhileDoElse>
  </BehaviorTree>
</root>
