<root BTCPP_format="4" trace_entries="n">
  <BehaviorTree ID="Main">
    <Sequence>
      <RunOnce><Script code="n := 0"/></RunOnce>
      <Script code="n += 1"/>
      <TestAction name="Odd" outcomes="S" _skipIf="n == 2 || n == 4 || n &gt;= 6"/>
      <TestAction name="Always" outcomes="S,R,S"/>
    </Sequence>
  </BehaviorTree>
</root>
