<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <ReactiveSequence><TestAction name="A" outcomes="S,S,R,S"/><TestAction name="B" outcomes="R,R,S,R,F"/></ReactiveSequence>
  </BehaviorTree>
</root>
