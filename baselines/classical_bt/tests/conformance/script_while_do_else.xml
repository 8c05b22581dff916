<root BTCPP_format="4" trace_entries="i rounds">
  <BehaviorTree ID="Main">
    <Sequence>
      <RunOnce><Script code="i := 0; rounds := 0"/></RunOnce>
      <WhileDoElse>
        <ScriptCondition code="i &lt; 3"/>
        <Sequence>
          <Script code="i += 1"/>
          <TestAction name="Do" outcomes="R,S"/>
        </Sequence>
        <Script code="i = 0; rounds += 1"/>
      </WhileDoElse>
    </Sequence>
  </BehaviorTree>
</root>
