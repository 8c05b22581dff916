<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Repeat num_cycles="3"><TestAction name="A" outcomes="S,R,S,S,F,S"/></Repeat>
  </BehaviorTree>
</root>
