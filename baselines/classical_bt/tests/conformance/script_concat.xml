<root BTCPP_format="4" trace_entries="log n label">
  <BehaviorTree ID="Main">
    <Sequence>
      <RunOnce><Script code="log := ''; n := 0"/></RunOnce>
      <Script code="n += 1; log = log .. n .. ';'; label := 'step ' .. (n * 0.5) .. &quot;/&quot; .. 'end'"/>
      <TestAction name="A" outcomes="S,R,S"/>
    </Sequence>
  </BehaviorTree>
</root>
