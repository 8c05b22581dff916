<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <IfThenElse><TestCondition name="C" outcomes="S,F,F,S"/><TestAction name="T" outcomes="R,S,F"/><TestAction name="E" outcomes="R,F,S"/></IfThenElse>
  </BehaviorTree>
</root>
