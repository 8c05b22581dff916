<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence><IfThenElse><TestCondition name="C" outcomes="S,F,S,F"/><TestAction name="T" outcomes="K,R,K"/><TestAction name="E" outcomes="K,R,S"/></IfThenElse><TestAction name="N" outcomes="S"/></Sequence>
  </BehaviorTree>
</root>
