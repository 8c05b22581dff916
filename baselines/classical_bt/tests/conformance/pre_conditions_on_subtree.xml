<root BTCPP_format="4" main_tree_to_execute="Main" trace_entries="n visits">
  <BehaviorTree ID="Main">
    <Sequence>
      <RunOnce><Script code="n := 0; visits := 0"/></RunOnce>
      <Script code="n += 1"/>
      <SubTree ID="Inner" _skipIf="n == 2" _failureIf="n == 4" _onSuccess="visits += 1"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Inner">
    <TestAction name="In" outcomes="S,R,S"/>
  </BehaviorTree>
</root>
