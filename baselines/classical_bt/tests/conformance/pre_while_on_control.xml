<root BTCPP_format="4" trace_entries="n">
  <BehaviorTree ID="Main">
    <Sequence>
      <RunOnce><Script code="n := 0"/></RunOnce>
      <ReactiveSequence>
        <Script code="n += 1"/>
        <Sequence _while="n != 3">
          <TestAction name="A" outcomes="S,R,S"/>
          <TestAction name="B" outcomes="R,R,S"/>
        </Sequence>
      </ReactiveSequence>
      <TestAction name="After" outcomes="S"/>
    </Sequence>
  </BehaviorTree>
</root>
