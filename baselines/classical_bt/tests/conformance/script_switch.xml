<root BTCPP_format="4" trace_entries="mode">
  <BehaviorTree ID="Main">
    <Sequence>
      <RunOnce><Script code="mode := 1"/></RunOnce>
      <Switch3 variable="{mode}" case_1="1" case_2="2" case_3="3">
        <TestAction name="One" outcomes="S"/>
        <TestAction name="Two" outcomes="R,S"/>
        <TestAction name="Three" outcomes="F,S"/>
        <TestAction name="Other" outcomes="S"/>
      </Switch3>
      <Script code="mode = mode == 4 ? 1 : mode + 1"/>
    </Sequence>
  </BehaviorTree>
</root>
