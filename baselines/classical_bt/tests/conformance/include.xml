<root BTCPP_format="4" main_tree_to_execute="Main">
  <include path="included/work.xml"/>
  <BehaviorTree ID="Main">
    <ReactiveSequence>
      <TestCondition name="Ok" outcomes="S,S,S,F,S"/>
      <SubTree ID="Work"/>
    </ReactiveSequence>
  </BehaviorTree>
</root>
