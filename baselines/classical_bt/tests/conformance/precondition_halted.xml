<root BTCPP_format="4" trace_entries="n">
  <BehaviorTree ID="Main">
    <Sequence>
      <RunOnce><Script code="n := 0"/></RunOnce>
      <ReactiveSequence>
        <Script code="n += 1"/>
        <TestCondition name="Gate" outcomes="S,S,F,S"/>
        <Precondition if="n &lt; 3">
          <TestAction name="A" outcomes="R,R,R,S"/>
        </Precondition>
      </ReactiveSequence>
    </Sequence>
  </BehaviorTree>
</root>
