<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <ReactiveSequence><Fallback><TestCondition name="W" outcomes="S,F,S,S,F,S,S"/><SetBlackboard value="1" output_key="x"/></Fallback><WaitValueUpdate entry="x"><TestAction name="A" outcomes="S,R,S,F"/></WaitValueUpdate></ReactiveSequence>
  </BehaviorTree>
</root>
