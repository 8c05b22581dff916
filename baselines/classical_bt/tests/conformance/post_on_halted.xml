<root BTCPP_format="4" trace_entries="halts last">
  <BehaviorTree ID="Main">
    <Sequence>
      <RunOnce><Script code="halts := 0; last := 'none'"/></RunOnce>
      <ReactiveFallback>
        <TestCondition name="Stop" outcomes="F,F,S,F,F,F,S"/>
        <TestAction name="Work" outcomes="R" _onHalted="halts += 1; last = 'halted ' .. halts" _onSuccess="last = 'success'"/>
      </ReactiveFallback>
    </Sequence>
  </BehaviorTree>
</root>
