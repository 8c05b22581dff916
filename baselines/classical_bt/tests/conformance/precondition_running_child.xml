<root BTCPP_format="4" trace_entries="go">
  <BehaviorTree ID="Main">
    <Sequence>
      <RunOnce><Script code="go := 1"/></RunOnce>
      <Precondition if="go == 1">
        <TestAction name="A" outcomes="R,R,S,R,S"/>
      </Precondition>
      <Script code="go = 0"/>
    </Sequence>
  </BehaviorTree>
</root>
