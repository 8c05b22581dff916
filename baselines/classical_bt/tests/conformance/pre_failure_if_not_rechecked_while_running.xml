<root BTCPP_format="4" trace_entries="n">
  <BehaviorTree ID="Main">
    <Sequence>
      <RunOnce><Script code="n := 0"/></RunOnce>
      <ReactiveSequence>
        <Script code="n += 1"/>
        <TestAction name="Slow" outcomes="R,R,R,S" _failureIf="n &gt; 1"/>
      </ReactiveSequence>
    </Sequence>
  </BehaviorTree>
</root>
