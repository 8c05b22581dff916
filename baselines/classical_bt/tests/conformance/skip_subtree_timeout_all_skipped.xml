<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Fallback><Timeout msec="100000"><TestAction name="A" outcomes="K,R,K,S"/></Timeout><SubTree ID="Skips"/><TestAction name="Z" outcomes="F,S"/></Fallback>
  </BehaviorTree>
  <BehaviorTree ID="Skips">
    <Sequence><TestCondition name="S1" outcomes="K"/><RunOnce><TestCondition name="S2" outcomes="S"/></RunOnce></Sequence>
  </BehaviorTree>
</root>
