<root BTCPP_format="4" trace_entries="n halted done">
  <BehaviorTree ID="Main">
    <Sequence>
      <RunOnce><Script code="n := 0; halted := 0; done := 0"/></RunOnce>
      <ReactiveSequence>
        <Script code="n += 1"/>
        <TestAction name="Run" outcomes="R" _while="n &lt; 3 || n &gt; 6" _onHalted="halted += 1" _post="done += 1"/>
      </ReactiveSequence>
    </Sequence>
  </BehaviorTree>
</root>
