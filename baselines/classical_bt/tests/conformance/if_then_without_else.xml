<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <IfThenElse><TestCondition name="C" outcomes="F,S"/><TestAction name="T" outcomes="R,S"/></IfThenElse>
  </BehaviorTree>
</root>
