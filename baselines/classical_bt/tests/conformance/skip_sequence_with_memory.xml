<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <SequenceWithMemory><TestAction name="A" outcomes="K,S"/><TestAction name="B" outcomes="S,K,F,K"/><TestAction name="C" outcomes="R,K,K,S"/></SequenceWithMemory>
  </BehaviorTree>
</root>
