<root BTCPP_format="4" trace_entries="n">
  <BehaviorTree ID="Main">
    <Sequence>
      <RunOnce><Script code="n := 0"/></RunOnce>
      <Script code="n += 1"/>
      <TestAction name="Fails" outcomes="F" _successIf="n &gt; 4"/>
    </Sequence>
  </BehaviorTree>
</root>
