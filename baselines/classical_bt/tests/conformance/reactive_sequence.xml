<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <ReactiveSequence><TestCondition name="C" outcomes="S,S,F"/><TestAction name="A" outcomes="R"/></ReactiveSequence>
  </BehaviorTree>
</root>
