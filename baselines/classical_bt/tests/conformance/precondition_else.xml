<root BTCPP_format="4" trace_entries="flag">
  <BehaviorTree ID="Main">
    <Sequence>
      <RunOnce><Script code="flag := true"/></RunOnce>
      <Script code="flag = !flag"/>
      <Precondition if="flag" else="SKIPPED">
        <TestAction name="A" outcomes="S"/>
      </Precondition>
      <Precondition if="flag == 0" else="SUCCESS">
        <TestAction name="B" outcomes="F,S"/>
      </Precondition>
    </Sequence>
  </BehaviorTree>
</root>
