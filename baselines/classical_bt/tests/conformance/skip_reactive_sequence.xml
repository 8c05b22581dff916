<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <ReactiveSequence><TestCondition name="A" outcomes="K,S,K,K,S"/><TestAction name="B" outcomes="R,K,R,K,S"/><TestAction name="C" outcomes="K,R,F,K"/></ReactiveSequence>
  </BehaviorTree>
</root>
