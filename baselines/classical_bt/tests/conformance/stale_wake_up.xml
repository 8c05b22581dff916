<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Repeat num_cycles="1"><ReactiveSequence><TestAction name="L0" outcomes="S,F,K,R,F"/><Parallel success_count="3" failure_count="-1"><TestAction name="L1" outcomes="R,K,R,F"/><SequenceWithMemory><TestCondition name="L2" outcomes="K,K,K"/><TestCondition name="L3" outcomes="S,F,S,F,F"/><TestAction name="L4" outcomes="S,K"/></SequenceWithMemory><IfThenElse><TestCondition name="L5" outcomes="F"/><TestAction name="L6" outcomes="S,R,R,K,S"/></IfThenElse></Parallel></ReactiveSequence></Repeat>
  </BehaviorTree>
</root>
