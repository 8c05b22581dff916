<root BTCPP_format="4" trace_entries="count cycles">
  <BehaviorTree ID="Main">
    <Sequence>
      <RunOnce><Script code="count := 0; cycles := 0"/></RunOnce>
      <Repeat num_cycles="3">
        <Sequence>
          <Script code="count += 1"/>
          <TestAction name="Work" outcomes="S,R,S,F,S"/>
        </Sequence>
      </Repeat>
      <Script code="cycles += 1"/>
    </Sequence>
  </BehaviorTree>
</root>
