<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence><TestCondition name="C" outcomes="S,F"/><TestAction name="A" outcomes="R,R,R,S"/></Sequence>
  </BehaviorTree>
</root>
