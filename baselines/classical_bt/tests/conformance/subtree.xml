<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence>
      <TestCondition name="Ok" outcomes="S,S,S,F,S"/>
      <SubTree ID="Work"/>
    </ReactiveSequence>
  </BehaviorTree>
  <BehaviorTree ID="Work">
    <Sequence>
      <TestAction name="W1" outcomes="R,S"/>
      <TestAction name="W2" outcomes="R,R,S"/>
    </Sequence>
  </BehaviorTree>
</root>
