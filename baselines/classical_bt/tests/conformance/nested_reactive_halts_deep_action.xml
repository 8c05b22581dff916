<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <ReactiveFallback><ReactiveSequence><TestCondition name="Danger" outcomes="F,F,S,S,F"/><TestAction name="Evade" outcomes="R,R,S"/></ReactiveSequence><Sequence><TestAction name="Plan" outcomes="S"/><TestAction name="Move" outcomes="R"/></Sequence></ReactiveFallback>
  </BehaviorTree>
</root>
