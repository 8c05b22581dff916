<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence><Sequence><TestAction name="A" outcomes="K,S,K"/><TestCondition name="B" outcomes="K,K,F,K"/></Sequence><TestAction name="C" outcomes="R,K,S"/><TestAction name="D" outcomes="R,K"/></Sequence>
  </BehaviorTree>
</root>
