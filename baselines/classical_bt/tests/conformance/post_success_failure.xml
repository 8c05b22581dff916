<root BTCPP_format="4" trace_entries="ok bad total">
  <BehaviorTree ID="Main">
    <Sequence>
      <RunOnce><Script code="ok := 0; bad := 0; total := 0"/></RunOnce>
      <ForceSuccess>
        <TestAction name="A" outcomes="S,F,R,S,R,F" _onSuccess="ok += 1" _onFailure="bad += 1" _post="total = total + 10"/>
      </ForceSuccess>
    </Sequence>
  </BehaviorTree>
</root>
