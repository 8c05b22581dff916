<root BTCPP_format="4" trace_entries="a b">
  <BehaviorTree ID="Main">
    <Sequence>
      <RunOnce><Script code="a := 0; b := 3.5"/></RunOnce>
      <ReactiveSequence>
        <Script code="a += 1"/>
        <ScriptCondition code="a &lt; b"/>
        <TestAction name="Long" outcomes="R"/>
      </ReactiveSequence>
    </Sequence>
  </BehaviorTree>
</root>
