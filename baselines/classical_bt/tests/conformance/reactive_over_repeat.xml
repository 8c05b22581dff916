<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <ReactiveFallback><TestCondition name="Stop" outcomes="F,F,F,S,F"/><Repeat num_cycles="3"><TestAction name="A" outcomes="S,R,S"/></Repeat></ReactiveFallback>
  </BehaviorTree>
</root>
