<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <ReactiveSequence><TestCondition name="C" outcomes="S,S,F,S"/><SequenceWithMemory><TestAction name="A" outcomes="S"/><TestAction name="B" outcomes="S,R,S"/><TestAction name="D" outcomes="R,S"/></SequenceWithMemory></ReactiveSequence>
  </BehaviorTree>
</root>
