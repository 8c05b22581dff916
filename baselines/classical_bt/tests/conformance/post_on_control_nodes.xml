<root BTCPP_format="4" trace_entries="seq fb">
  <BehaviorTree ID="Main">
    <Sequence>
      <RunOnce><Script code="seq := ''; fb := 0"/></RunOnce>
      <Fallback _post="fb += 1">
        <Sequence _onSuccess="seq = seq .. 'S'" _onFailure="seq = seq .. 'F'">
          <TestAction name="A" outcomes="R,S,F,S"/>
          <TestCondition name="C" outcomes="S,F"/>
        </Sequence>
        <TestCondition name="D" outcomes="S"/>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>
