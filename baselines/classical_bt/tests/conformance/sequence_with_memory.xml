<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <SequenceWithMemory><TestAction name="A" outcomes="S"/><TestAction name="B" outcomes="F,R,S"/><TestAction name="C" outcomes="R,F,S"/></SequenceWithMemory>
  </BehaviorTree>
</root>
