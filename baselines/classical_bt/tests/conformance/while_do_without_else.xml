<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <WhileDoElse><TestCondition name="C" outcomes="S,S,F,S"/><TestAction name="D" outcomes="R"/></WhileDoElse>
  </BehaviorTree>
</root>
